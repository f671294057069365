#include "codec/io/frame_source.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "codec/core/parallel.h"
#include "codec/io/mesh_io.h"

namespace edmc {

FileFrames::FileFrames(std::vector<std::string> paths, size_t window)
    : paths_(std::move(paths)), window_(std::max<size_t>(window, 1)), counted_(paths_.size(), false) {}

Status FileFrames::Fill(size_t first, size_t end) {
  held_.erase(held_.begin(), held_.lower_bound(first));
  std::vector<std::optional<Expected<Mesh>>> read(end - first);
  std::vector<MeshCleanReport> reports(end - first);
  ForEachChunk(end - first, 1, [&](size_t i, size_t, size_t) {
    if (!held_.count(first + i)) read[i] = ReadMesh(paths_[first + i], &reports[i]);
  });
  for (size_t i = 0; i < read.size(); ++i) {  // in frame order: the first error is the earliest frame's
    if (!read[i]) continue;
    if (!read[i]->ok()) return read[i]->status();
    if (!counted_[first + i]) cleaning_.Add(reports[i]), counted_[first + i] = true;
    held_.emplace(first + i, std::move(*read[i]).value());
  }
  return Status::Ok();
}

Expected<const Mesh*> FileFrames::Get(size_t t) {
  if (t >= paths_.size()) return InternalError("frame " + std::to_string(t) + " is past the sequence");
  auto it = held_.find(t);
  if (it == held_.end()) {
    EDMC_RETURN_IF_ERROR(Fill(t, std::min(paths_.size(), t + window_)));
    it = held_.find(t);
  }
  return &it->second;
}

void FileFrames::Release(size_t t) { held_.erase(held_.begin(), held_.lower_bound(t)); }

namespace {

// kBadInput when frame t's diagonal is more than kMaxScaleJump times frame t-1's, or less.
Status CheckScale(size_t t, double previous, double diagonal) {
  if (t == 0 || !(previous > 0 && diagonal > 0)) return Status::Ok();  // empty frames are refused elsewhere
  if (!(diagonal > previous * kMaxScaleJump || previous > diagonal * kMaxScaleJump)) return Status::Ok();
  char why[200];
  std::snprintf(why, sizeof why,
                "frame %zu: bounding-box diagonal %.4g is %.3gx frame %zu's (%.4g): a scale jump of more than %gx "
                "between frames (mixed units?)",
                t, diagonal, diagonal / std::max(previous, 1e-30), t - 1, previous, kMaxScaleJump);
  return BadInput(why);
}

}  // namespace

Expected<SequenceExtent> MeasureExtent(FrameSource& source, const LoadProgress& progress) {
  SequenceExtent e;
  double previous = 0;
  for (size_t t = 0; t < source.size(); ++t) {
    EDMC_ASSIGN_OR_RETURN(const Mesh* m, source.Get(t));
    EDMC_RETURN_IF_ERROR(CheckCoordinateRange(*m, "frame " + std::to_string(t)));
    const Aabb box = BoundingBox(*m);
    EDMC_RETURN_IF_ERROR(CheckScale(t, previous, box.diagonal()));
    previous = box.diagonal();
    e.bbox.extend(box);
    e.vertices += m->vertex_count();
    e.min_vertices = t == 0 ? m->vertex_count() : std::min<uint64_t>(e.min_vertices, m->vertex_count());
    if (progress && !progress(t + 1, source.size())) return Cancelled();
  }
  return e;
}

}  // namespace edmc
