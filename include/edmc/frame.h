// edmc public API: a frame of a sequence, as plain arrays, and a progress/cancel handle.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "edmc/export.h"
#include "edmc/status.h"

namespace edmc::api {

// A triangle mesh: x, y, z per vertex and three 0-based vertex indices per triangle. Frames of a
// sequence may differ in vertex count and connectivity.
struct Frame {
  std::vector<float> positions;
  std::vector<uint32_t> faces;
  size_t vertex_count() const { return positions.size() / 3; }
  size_t face_count() const { return faces.size() / 3; }
};

enum class FrameType : char { kIntra = 'I', kPredicted = 'P' };

// Facts of one coded frame (edmc info).
struct FrameFacts {
  uint32_t index = 0;            // position in the stream
  FrameType type = FrameType::kIntra;
  uint32_t gof = 0;              // the group of frames it belongs to
  uint64_t bits = 0;             // its share of the stream
  uint64_t residual_bits = 0;    // of them, the residual (P-frames); the rest is motion
  uint32_t source_vertices = 0;  // of the frame it was coded from
};

struct DecodedFrame {
  Frame mesh;
  FrameFacts facts;
};

// Reads a sequence as the CLI does: a folder of .obj/.ply frames (numeric order), a printf
// pattern (dir/frame_%04d.obj) or one mesh file; `first`/`end` pick positions [first, end) of
// the sorted list (end -1 = all). Each frame is validated and cleaned (degenerate and duplicate
// faces, unused vertices dropped), exactly as `edmc encode` reads it.
EDMC_API Result<std::vector<Frame>> ReadFrames(const std::string& input, int64_t first = 0, int64_t end = -1);
// Writes a frame as .obj (9 significant digits) or binary .ply, by extension, atomically; the
// same bytes `edmc decode` writes.
EDMC_API Status WriteFrame(const std::string& path, const Frame& frame, bool overwrite = false);

// Shared between the thread running a long call (encode, decode, evaluate) and any other: poll
// the stage and frame counts, or cancel (the call then returns ErrorCode::kCancelled soon).
class EDMC_API Progress {
 public:
  Progress();
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void Cancel();
  bool cancelled() const;
  std::string stage() const;  // "loading", "I-frame", "P-frame", "entropy", "decoding", "evaluating", ...
  int done() const;           // frames finished in this stage
  int total() const;          // frames in this stage

  struct Impl;  // opaque: the library's own (api/convert.h), reached through impl_ only

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace edmc::api
