// A run at a glance: a contact sheet of 12 evenly spaced frames (the first and the last among
// them), each a quarter of the frame's size and captioned with its round and time, under a
// title line. Built from the PNG frames already written, so it costs nothing while the run goes.
#pragma once

#include <string>
#include <vector>

namespace swarm3d::render {

/// Frames on a sheet: 4 columns × 3 rows.
inline constexpr int kContactSheetCells = 12;

/// Which frames (1-based) a sheet of frame_count frames shows: all of them up to `cells`, else
/// `cells` evenly spaced from the first to the last.
std::vector<int> ContactSheetFrames(int frame_count, int cells = kContactSheetCells);

/// Writes out_png from the first `frames` of frames_dir/frame_NNNNNN.png: captions[i] is frame
/// i + 1's ("round 40 · t = 12.0 s"), title heads the sheet. Throws std::runtime_error naming the
/// file that cannot be read or written, or when captions are fewer than frames; writes nothing
/// when there are no frames.
void WriteContactSheet(const std::string& frames_dir, const std::vector<std::string>& captions,
                       int frames, const std::string& title, const std::string& out_png);

}  // namespace swarm3d::render
