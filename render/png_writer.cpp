#include "render/png_writer.h"

#include <png.h>

#include <cstdio>
#include <stdexcept>
#include <utility>

namespace swarm3d::render {

void WritePng(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw std::runtime_error("png: cannot write " + path + ": the image is empty or malformed");
  }
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  // fast mode (zlib level 3, no filter): on a 1280x720 coverage frame, level 1 was 4 % faster
  // for 2 % more bytes, sub/up filters with run-length matching 10 % faster for 9 % more, and
  // level 6 with paeth 2.4x slower for 3 % fewer; zlib's own speed bounds the cost
  png.flags = PNG_IMAGE_FLAG_FAST;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw std::runtime_error("png: cannot write " + path + ": " + message);
  }
}

Image ReadPng(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    const std::string message = png.message;
    png_image_free(&png);
    throw std::runtime_error("png: cannot read " + path + ": " + message);
  }
  png.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw std::runtime_error("png: cannot decode " + path + ": " + message);
  }
  return image;
}

std::string FrameFileName(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%06d.png", index);
  return name;
}

PngWriterQueue::PngWriterQueue(size_t capacity)
    : capacity_(capacity == 0 ? 1 : capacity), thread_([this] { Run(); }) {}

PngWriterQueue::~PngWriterQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  has_job_.notify_all();
  thread_.join();
}

void PngWriterQueue::Push(std::string path, Image image) {
  std::unique_lock<std::mutex> lock(mutex_);
  has_room_.wait(lock, [this] { return jobs_.size() < capacity_ || !error_.empty(); });
  if (!error_.empty()) throw std::runtime_error(error_);
  jobs_.push_back({std::move(path), std::move(image)});
  lock.unlock();
  has_job_.notify_one();
}

int PngWriterQueue::Finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  has_room_.wait(lock, [this] { return (jobs_.empty() && !busy_) || !error_.empty(); });
  if (!error_.empty()) throw std::runtime_error(error_);
  return written_;
}

Image PngWriterQueue::TakeSpare() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (spares_.empty()) return {};
  Image image = std::move(spares_.back());
  spares_.pop_back();
  return image;
}

void PngWriterQueue::Run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    has_job_.wait(lock, [this] { return !jobs_.empty() || closing_; });
    if (jobs_.empty()) return;
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    busy_ = true;
    lock.unlock();
    has_room_.notify_all();

    // encode outside the lock; the first error is kept and later jobs are dropped
    std::string error;
    try {
      WritePng(job.path, job.image);
    } catch (const std::exception& e) {
      error = e.what();
    }

    lock.lock();
    busy_ = false;
    if (error.empty()) {
      ++written_;
      if (spares_.size() < capacity_) spares_.push_back(std::move(job.image));
    } else if (error_.empty()) {
      error_ = error;
      jobs_.clear();
    }
    has_room_.notify_all();
  }
}

}  // namespace swarm3d::render
