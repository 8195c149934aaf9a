#include "render/frame_recorder.h"

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "render/camera.h"
#include "render/osmesa_context.h"
#include "render/overlay.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"

namespace swarm3d::render {

namespace {

std::string InfoLine(const engine::Snapshot& snapshot) {
  size_t live = 0;
  for (const auto& v : snapshot.vehicles) live += v.alive ? 1 : 0;
  char text[160];
  std::snprintf(text, sizeof(text), "round %llu  \u00b7  t = %.2f s  \u00b7  %zu vehicles",
                static_cast<unsigned long long>(snapshot.round), snapshot.time_s, live);
  std::string line = text;
  if (live != snapshot.vehicles.size()) {
    line += " (" + std::to_string(snapshot.vehicles.size() - live) + " failed)";
  }
  return line;
}

// frames of an earlier run in the same folder would splice into this run's video
void RemoveOldFrames(const std::filesystem::path& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.rfind("frame_", 0) == 0 &&
        entry.path().extension() == ".png") {
      std::filesystem::remove(entry.path());
    }
  }
}

}  // namespace

namespace {

// What draws the frames, on the render thread that owns the GL context: the scene, the text, the
// camera and trails, and the PNG writer queue.
struct Painter {
  Painter(const RenderSpec& render_spec, const std::string& dir, const std::string& name)
      : spec(render_spec),
        frames_dir(dir),
        scenario_name(name),
        context(render_spec.width, render_spec.height),
        renderer(context),
        title_font(kDefaultFontPath, std::max(11, render_spec.height * 32 / 1000)),
        body_font(kDefaultFontPath, std::max(10, render_spec.height * 24 / 1000)) {}

  RenderSpec spec;
  std::filesystem::path frames_dir;
  std::string scenario_name;
  OsmesaContext context;
  SceneRenderer renderer;
  TextOverlay title_font;
  TextOverlay body_font;
  TrailHistory trails;
  CameraRig camera_rig{spec};
  PngWriterQueue writer{4};
  int frames = 0;
  // the frame drawn last, still rasterizing on llvmpipe's threads, and its text
  bool pending = false;
  std::vector<std::string> pending_lines;
  std::vector<LegendEntry> pending_legend;

  /// Reads back the pending frame, draws its text and queues it for the writer thread.
  void QueuePending() {
    if (!pending) return;
    pending = false;
    Image image = writer.TakeSpare();
    image.width = context.Width();
    image.height = context.Height();
    context.ReadRgb(image.rgb);
    DrawHud(image, title_font, body_font, scenario_name, pending_lines, pending_legend);
    // encoding happens on the writer thread
    ++frames;
    writer.Push((frames_dir / FrameFileName(frames)).string(), std::move(image));
  }

  void Paint(const engine::Snapshot& snapshot, const engine::Overlay& overlay) {
    // the previous frame rasterized while this one was queued; collect it before drawing over it
    QueuePending();
    trails.Record(snapshot, spec.trail_length);
    // draw and hand the frame to llvmpipe's threads; it is read back at the next call
    const Camera camera = camera_rig.Next(snapshot, overlay);
    renderer.Draw(snapshot, overlay, camera, spec, &trails);
    context.Gl().Flush();
    pending_lines.assign(1, InfoLine(snapshot));
    if (!overlay.headline.empty()) pending_lines.push_back(overlay.headline);
    pending_legend = Legend(snapshot, overlay, spec);
    pending = true;
  }

  int Finish() {
    QueuePending();
    return writer.Finish();
  }
};

}  // namespace

// The render thread and the bounded queue of snapshots it draws, in order. The simulation only
// copies a snapshot and its overlay; drawing, reading back and the text run beside it, and PNG
// encoding on the writer's thread beside that. The frames are the same bytes as drawn inline:
// one thread draws them all, in capture order.
struct FrameRecorder::Impl {
  struct Job {
    engine::Snapshot snapshot;
    engine::Overlay overlay;
  };
  static constexpr size_t kCapacity = 2;  // frames waiting to be drawn before Capture blocks

  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Job> jobs;
  bool ready = false;    // the painter exists (or failed to)
  bool closing = false;  // no more jobs: draw what is queued, then finish
  bool discard = false;  // destroyed without Finish: drop what is queued
  bool done = false;
  int written = 0;
  std::exception_ptr error;
  bool finished = false;
  std::vector<std::string> captions;
  std::thread thread;

  void Run(const RenderSpec& spec, const std::string& dir, const std::string& name) {
    try {
      Painter painter(spec, dir, name);
      {
        std::lock_guard<std::mutex> lock(mutex);
        ready = true;
      }
      changed.notify_all();
      for (;;) {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return !jobs.empty() || closing; });
        if (discard) break;
        if (jobs.empty()) break;  // closing, all drawn
        Job job = std::move(jobs.front());
        lock.unlock();
        painter.Paint(job.snapshot, job.overlay);
        lock.lock();
        jobs.pop_front();
        lock.unlock();
        changed.notify_all();
      }
      const int count = discard ? 0 : painter.Finish();
      std::lock_guard<std::mutex> lock(mutex);
      written = count;
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      error = std::current_exception();
      jobs.clear();
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      ready = true;
      done = true;
    }
    changed.notify_all();
  }

  void Stop(bool drop) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      closing = true;
      discard = drop;
    }
    changed.notify_all();
    if (thread.joinable()) thread.join();
  }
};

FrameRecorder::FrameRecorder(const RenderSpec& spec, const std::string& frames_dir,
                             const std::string& scenario_name) {
  std::error_code error;
  std::filesystem::create_directories(frames_dir, error);
  if (error || !std::filesystem::is_directory(frames_dir)) {
    throw std::runtime_error("render: cannot create the frames folder " + frames_dir + ": " +
                             error.message());
  }
  RemoveOldFrames(frames_dir);
  impl_ = std::make_unique<Impl>();
  Impl& s = *impl_;
  s.thread = std::thread(
      [&s, spec, frames_dir, scenario_name] { s.Run(spec, frames_dir, scenario_name); });
  // a context or font that cannot be made is this constructor's error, as when drawn inline
  std::unique_lock<std::mutex> lock(s.mutex);
  s.changed.wait(lock, [&] { return s.ready; });
  if (s.error) {
    const std::exception_ptr failure = s.error;
    lock.unlock();
    s.Stop(true);
    std::rethrow_exception(failure);
  }
}

FrameRecorder::~FrameRecorder() {
  if (impl_) impl_->Stop(true);
}

void FrameRecorder::Capture(const engine::Snapshot& snapshot, const engine::Overlay& overlay) {
  Impl& s = *impl_;
  if (s.finished) throw std::logic_error("render: FrameRecorder::Capture after Finish");
  {
    std::unique_lock<std::mutex> lock(s.mutex);
    s.changed.wait(lock, [&] { return s.jobs.size() < Impl::kCapacity || s.done; });
    if (s.error) std::rethrow_exception(s.error);
    s.jobs.push_back({snapshot, overlay});
  }
  s.changed.notify_all();
  char caption[96];
  std::snprintf(caption, sizeof(caption), "round %llu  \u00b7  t = %.1f s",
                static_cast<unsigned long long>(snapshot.round), snapshot.time_s);
  s.captions.emplace_back(caption);
}

const std::vector<std::string>& FrameRecorder::Captions() const { return impl_->captions; }

int FrameRecorder::Finish() {
  Impl& s = *impl_;
  s.finished = true;
  s.Stop(false);
  if (s.error) std::rethrow_exception(s.error);
  return s.written;
}

}  // namespace swarm3d::render
