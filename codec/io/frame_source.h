// Frames of a sequence, produced on demand, so that an encoder or an evaluation holds only the
// frames at hand (memory O(GoF), not O(sequence)). Two sources: frames already in memory (the
// studio, tests) and frame files read when first needed, a window at a time and in parallel.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "codec/core/status.h"
#include "codec/geometry/mesh.h"
#include "codec/io/clean.h"
#include "codec/io/sequence.h"

namespace edmc {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual size_t size() const = 0;
  // Frame t (0 <= t < size()), validated and cleaned. The reference stays valid until the next
  // call of Get or Release on this source. Errors name the frame's file.
  virtual Expected<const Mesh*> Get(size_t t) = 0;
  // The caller needs no frame before t any more (a file source frees them).
  virtual void Release(size_t /*t*/) {}
};

// Frames the caller holds; borrowed, never copied.
class MemoryFrames : public FrameSource {
 public:
  explicit MemoryFrames(const std::vector<Mesh>& frames) : frames_(frames) {}
  size_t size() const override { return frames_.size(); }
  Expected<const Mesh*> Get(size_t t) override { return &frames_[t]; }

 private:
  const std::vector<Mesh>& frames_;
};

// Frame files (ListSequenceFrames), read through ReadMesh when first asked for: a miss at frame
// t reads frames [t, t + window) at once, on the threads of the caller's scope, and Release(t)
// drops every frame before t. At most `window` frames (plus the one asked for) are held.
class FileFrames : public FrameSource {
 public:
  FileFrames(std::vector<std::string> paths, size_t window);
  size_t size() const override { return paths_.size(); }
  Expected<const Mesh*> Get(size_t t) override;
  void Release(size_t t) override;
  const std::vector<std::string>& paths() const { return paths_; }
  const MeshCleanReport& cleaning() const { return cleaning_; }  // summed over frames read

 private:
  Status Fill(size_t first, size_t end);
  std::vector<std::string> paths_;
  size_t window_;
  std::map<size_t, Mesh> held_;
  MeshCleanReport cleaning_;
  std::vector<bool> counted_;  // frames whose cleaning is in cleaning_ already
};

// What an encoder must know before its first frame: the bounding box of every frame (every
// step relative to the diagonal follows from it) and the vertex counts (the bpvf denominator).
struct SequenceExtent {
  Aabb bbox;
  uint64_t vertices = 0;
  uint64_t min_vertices = 0;  // of the smallest frame (the most key nodes a GoF can have)
};
// Consecutive frames whose bounding-box diagonals differ by more than this factor are refused:
// a human does not grow 10x in 1/30 s; mixed units (m and mm) or a stray far-away vertex do.
inline constexpr double kMaxScaleJump = 10;
// One pass over the source (a file source reads each frame and, beyond its window, drops it).
// `progress(done, total)` may return false to cancel (kCancelled). kBadInput for a frame with
// a coordinate outside the input range (CheckCoordinateRange) or a scale jump (kMaxScaleJump).
Expected<SequenceExtent> MeasureExtent(FrameSource& source, const LoadProgress& progress = {});

}  // namespace edmc
