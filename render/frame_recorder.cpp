#include "render/frame_recorder.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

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

struct FrameRecorder::Impl {
  Impl(const RenderSpec& render_spec, const std::string& dir, const std::string& name)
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
  bool finished = false;
  std::vector<std::string> captions;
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
  impl_ = std::make_unique<Impl>(spec, frames_dir, scenario_name);
}

FrameRecorder::~FrameRecorder() = default;

void FrameRecorder::Capture(const engine::Snapshot& snapshot, const engine::Overlay& overlay) {
  Impl& s = *impl_;
  if (s.finished) throw std::logic_error("render: FrameRecorder::Capture after Finish");
  // the previous frame rasterized while the simulation ran; collect it before drawing over it
  s.QueuePending();
  s.trails.Record(snapshot, s.spec.trail_length);

  // draw and hand the frame to llvmpipe's threads; it is read back at the next call
  const Camera camera = s.camera_rig.Next(snapshot, overlay);
  s.renderer.Draw(snapshot, overlay, camera, s.spec, &s.trails);
  s.context.Gl().Flush();
  s.pending_lines.assign(1, InfoLine(snapshot));
  if (!overlay.headline.empty()) s.pending_lines.push_back(overlay.headline);
  s.pending_legend = Legend(snapshot, overlay, s.spec);
  s.pending = true;
  char caption[96];
  std::snprintf(caption, sizeof(caption), "round %llu  \u00b7  t = %.1f s",
                static_cast<unsigned long long>(snapshot.round), snapshot.time_s);
  s.captions.emplace_back(caption);
}

const std::vector<std::string>& FrameRecorder::Captions() const { return impl_->captions; }

int FrameRecorder::Finish() {
  impl_->finished = true;
  impl_->QueuePending();
  return impl_->writer.Finish();
}

}  // namespace swarm3d::render
