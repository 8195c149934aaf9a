#include "render/png_writer.h"

#include <libdeflate.h>
#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace swarm3d::render {

namespace {

// big-endian 32-bit, as PNG wants its lengths and CRCs
void PutU32(std::vector<uint8_t>& out, uint32_t v) {
  out.insert(out.end(), {static_cast<uint8_t>(v >> 24), static_cast<uint8_t>(v >> 16),
                         static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v)});
}

// a chunk: length, type, data, CRC-32 of type and data
void PutChunk(std::vector<uint8_t>& out, const char type[4], const uint8_t* data, size_t size) {
  PutU32(out, static_cast<uint32_t>(size));
  const size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  PutU32(out, libdeflate_crc32(0, out.data() + type_at, size + 4));
}

// one compressor per thread and level, kept: allocating one costs more than a small frame
libdeflate_compressor* Compressor(int level) {
  struct Cache {
    int level = -1;
    libdeflate_compressor* compressor = nullptr;
    ~Cache() {
      if (compressor != nullptr) libdeflate_free_compressor(compressor);
    }
  };
  thread_local Cache cache;
  if (cache.level != level) {
    if (cache.compressor != nullptr) libdeflate_free_compressor(cache.compressor);
    cache.compressor = libdeflate_alloc_compressor(level);
    cache.level = level;
  }
  return cache.compressor;
}

}  // namespace

namespace {

// the scratch one thread's frames are encoded in: the filtered scanlines and the zlib stream,
// each ~2.8 MB at 1280×720. Kept from frame to frame, they are neither zeroed nor faulted in
// again (fresh ones cost a memset and the page faults of ~6 MB a frame: a tenth of a run with frames)
struct EncodeScratch {
  std::vector<uint8_t> raw;
  std::vector<uint8_t> zlib;
};

// encodes image into png (replacing its contents), with this thread's scratch
void EncodePngInto(const Image& image, const PngOptions& options, std::vector<uint8_t>& png) {
  thread_local EncodeScratch scratch;
  const size_t row_bytes = static_cast<size_t>(image.width) * 3;
  // each scanline behind its filter byte (PNG filter type 0 none, 1 sub, 2 up)
  std::vector<uint8_t>& raw = scratch.raw;
  raw.resize(static_cast<size_t>(image.height) * (row_bytes + 1));
  for (int y = 0; y < image.height; ++y) {
    const uint8_t* row = image.Pixel(0, y);
    uint8_t* out = raw.data() + static_cast<size_t>(y) * (row_bytes + 1);
    out[0] = static_cast<uint8_t>(options.filter);
    ++out;
    if (options.filter == PngOptions::kSub) {
      for (size_t i = 0; i < 3 && i < row_bytes; ++i) out[i] = row[i];
      for (size_t i = 3; i < row_bytes; ++i) out[i] = static_cast<uint8_t>(row[i] - row[i - 3]);
    } else if (options.filter == PngOptions::kUp && y > 0) {
      const uint8_t* above = image.Pixel(0, y - 1);
      for (size_t i = 0; i < row_bytes; ++i) out[i] = static_cast<uint8_t>(row[i] - above[i]);
    } else {
      std::memcpy(out, row, row_bytes);
    }
  }
  libdeflate_compressor* compressor = Compressor(options.level);
  if (compressor == nullptr) throw std::runtime_error("png: no libdeflate compressor");
  std::vector<uint8_t>& zlib = scratch.zlib;
  zlib.resize(libdeflate_zlib_compress_bound(compressor, raw.size()));
  const size_t zlib_size =
      libdeflate_zlib_compress(compressor, raw.data(), raw.size(), zlib.data(), zlib.size());
  if (zlib_size == 0) throw std::runtime_error("png: the frame does not compress into its bound");

  png.assign({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
  png.reserve(png.size() + zlib_size + 64);
  std::vector<uint8_t> header;
  PutU32(header, static_cast<uint32_t>(image.width));
  PutU32(header, static_cast<uint32_t>(image.height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // 8-bit RGB, deflate, adaptive, no interlace
  PutChunk(png, "IHDR", header.data(), header.size());
  PutChunk(png, "IDAT", zlib.data(), zlib_size);
  PutChunk(png, "IEND", nullptr, 0);
}

}  // namespace

std::vector<uint8_t> EncodePng(const Image& image, const PngOptions& options) {
  std::vector<uint8_t> png;
  EncodePngInto(image, options, png);
  return png;
}

void WritePng(const std::string& path, const Image& image, const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw std::runtime_error("png: cannot write " + path + ": the image is empty or malformed");
  }
  // the file's bytes, in a buffer this thread keeps for its next frame
  thread_local std::vector<uint8_t> png;
  EncodePngInto(image, options, png);
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    throw std::runtime_error("png: cannot write " + path + ": " + std::strerror(errno));
  }
  const bool written = std::fwrite(png.data(), 1, png.size(), file) == png.size();
  const int saved_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::remove(path.c_str());
    throw std::runtime_error("png: cannot write " + path + ": " +
                             std::strerror(written ? errno : saved_errno));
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
