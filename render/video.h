// Turns a run's PNG frame sequence into an MP4 with ffmpeg, when ffmpeg is installed.
#pragma once

#include <string>

namespace swarm3d::render {

/// The ffmpeg executable found on PATH, or "" when there is none.
std::string FindFfmpeg();

/// Encodes frames_dir/frame_%06d.png into out_mp4 (H.264, yuv420p) at fps frames per second.
/// Returns true on success; otherwise false with a clear message (ffmpeg missing, or its exit
/// status), never throwing, so a run never fails for want of a video. message is set either way.
bool EncodeVideo(const std::string& frames_dir, const std::string& out_mp4, double fps,
                 std::string& message);

}  // namespace swarm3d::render
