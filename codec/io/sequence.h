// A dynamic mesh sequence on disk: one mesh file per frame, found by folder, printf pattern or
// single file, ordered numerically, optionally sub-ranged with --frames A:B[:STEP].
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "codec/geometry/mesh.h"
#include "codec/io/clean.h"
#include "codec/core/status.h"

namespace edmc {

// Positions in the numerically sorted frame list, 0-based, half-open [first, end), every
// step-th. Like a Python slice without negative numbers; an end past the list is clamped.
struct FrameRange {
  int64_t first = 0;
  int64_t end = -1;  // -1 = to the end
  int64_t step = 1;
};

// "A:B[:STEP]", each part optional ("5:", ":10", "::2", ":" = all), or a single "N" (= N:N+1).
// kUsage on anything else: signs, spaces, non-digits, STEP 0, B <= A, more than 3 parts, overflow.
Expected<FrameRange> ParseFrameRange(std::string_view text);

// Natural order: digit runs compare as numbers ("frame2" < "frame10"); ties (equal numbers
// with different zero padding) fall back to plain byte order, so the order is total.
bool NaturalLess(std::string_view a, std::string_view b);

// Frame files for INPUT, in numeric order, then `range` applied:
//  - a folder: every .obj / .ply in it (case-insensitive, not recursive);
//  - a printf pattern ("dir/frame_%04d.obj"; one %d or %0Nd, also as %i / %u; "%%" is a
//    literal %): every file in that folder whose name is the pattern with a run of at least N
//    (or 1) digits in place of the conversion, any number (so %04d also finds frame_12345);
//  - one mesh file.
// kBadInput "<input>: ..." for a missing folder or file, no frames, or a range that selects
// none (starts past the last frame, or end <= first); kUsage for a malformed pattern or range
// (step < 1, first < 0).
Expected<std::vector<std::string>> ListSequenceFrames(const std::string& input, const FrameRange& range);

struct Sequence {
  std::vector<std::string> paths;
  std::vector<Mesh> frames;
  MeshCleanReport cleaning;  // summed over frames
};

// Lists and reads every frame (ReadMesh: validated and cleaned). progress(done, total) is
// called after each frame and may return false to cancel (-> kCancelled). Errors carry the path
// of the frame at fault.
using LoadProgress = std::function<bool(size_t done, size_t total)>;
Expected<Sequence> LoadSequence(const std::string& input, const FrameRange& range,
                                const LoadProgress& progress = {});

}  // namespace edmc
