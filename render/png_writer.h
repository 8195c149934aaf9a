// RGB images and their PNG files (written with libdeflate, read with libpng), and a writer thread
// with a bounded queue so frames are encoded off the simulation thread.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace swarm3d::render {

/// An 8-bit RGB image, rows top-down, 3 bytes a pixel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, 0) {}
  uint8_t* Pixel(int x, int y) { return rgb.data() + (static_cast<size_t>(y) * width + x) * 3; }
  const uint8_t* Pixel(int x, int y) const {
    return rgb.data() + (static_cast<size_t>(y) * width + x) * 3;
  }
};

/// How frames are compressed. The default is what bench_render measured fastest on the coverage
/// demo's frames for about their libpng size (BM_EncodePng).
struct PngOptions {
  enum Filter { kNone = 0, kSub = 1, kUp = 2 };  ///< the PNG row filter used on every row
  int level = 1;                                 ///< libdeflate's level, 1 (fast) … 12
  int filter = kNone;
};

/// The PNG file of an RGB image: 8-bit RGB, one IDAT compressed by libdeflate.
std::vector<uint8_t> EncodePng(const Image& image, const PngOptions& options = {});
/// Writes image as an RGB PNG at path; throws std::runtime_error naming the file on failure
/// (and leaves no partial file).
void WritePng(const std::string& path, const Image& image, const PngOptions& options = {});
/// Reads a PNG (any format libpng reads) as RGB; throws std::runtime_error naming the file.
Image ReadPng(const std::string& path);
/// The file name of frame index (1-based): frame_000001.png.
std::string FrameFileName(int index);

/// Writes queued images on its own thread; Push blocks while capacity images are waiting.
class PngWriterQueue {
 public:
  explicit PngWriterQueue(size_t capacity = 4);
  /// Stops the thread after writing what is queued; never throws.
  ~PngWriterQueue();
  PngWriterQueue(const PngWriterQueue&) = delete;
  PngWriterQueue& operator=(const PngWriterQueue&) = delete;

  /// Queues image for path; throws the first write error seen so far, if any.
  void Push(std::string path, Image image);
  /// Waits until every queued image is written; throws the first write error. Returns files
  /// written.
  int Finish();
  /// An image already written, to reuse its pixel buffer (saves a fresh allocation and its page
  /// faults per frame); an empty image when none is spare.
  Image TakeSpare();

 private:
  struct Job {
    std::string path;
    Image image;
  };
  void Run();

  size_t capacity_;
  std::mutex mutex_;
  std::condition_variable has_job_;
  std::condition_variable has_room_;
  std::deque<Job> jobs_;
  std::vector<Image> spares_;  // written images, at most capacity_
  bool busy_ = false;
  bool closing_ = false;
  int written_ = 0;
  std::string error_;
  std::thread thread_;
};

}  // namespace swarm3d::render
