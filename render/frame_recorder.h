// Records the PNG frame sequence of a run: renders snapshots offscreen (OSMesa) and writes
// frame_000001.png, ... off the simulation thread (a render thread draws copies of the snapshots
// in order, a writer thread encodes them). Only constructed when frames are requested, so runs
// without --frames make no GL context.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/overlay.h"
#include "engine/snapshot.h"
#include "render/render_spec.h"

namespace swarm3d::render {

class FrameRecorder {
 public:
  /// Creates the GL context and the frames folder; throws std::runtime_error with a clear
  /// message when either cannot be made.
  FrameRecorder(const RenderSpec& spec, const std::string& frames_dir,
                const std::string& scenario_name);
  ~FrameRecorder();
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  /// Queues a copy of the snapshot and the algorithm's overlay to be drawn and written (blocks
  /// while two are waiting); throws the render thread's first error.
  void Capture(const engine::Snapshot& snapshot, const engine::Overlay& overlay);
  /// Waits for every queued frame to be written; throws on a write error. Returns frames written.
  int Finish();
  /// One caption per frame captured, in order: "round 40  ·  t = 12.0 s".
  const std::vector<std::string>& Captions() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm3d::render
