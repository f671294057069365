#include "app/studio/coding_result.h"

#include <algorithm>
#include <cmath>
#include <atomic>
#include <map>

#include "app/studio/region_colors.h"
#include "codec/core/parallel.h"
#include "codec/deform/deformation.h"
#include "codec/geometry/bvh.h"

namespace edmc::studio {

int CodingResult::pframe_count() const {
  return int(std::count_if(frames.begin(), frames.end(),
                           [](const EncodedFrame& f) { return f.info.type == format::FrameType::kPredicted; }));
}

GofOverlay MakeGofOverlay(const GofModel& model, size_t vertex_count) {
  GofOverlay o;
  const size_t bound = std::min(vertex_count, model.binding.vertex_count());
  o.dominant.assign(vertex_count, -1);
  o.tints.assign(vertex_count * 3, 0.5f);
  for (size_t v = 0; v < bound; ++v) {
    const int node = int(model.binding.DominantNode(v));
    o.dominant[v] = node;
    const RegionColor c = RegionColorOf(node);
    o.tints[3 * v] = c.r, o.tints[3 * v + 1] = c.g, o.tints[3 * v + 2] = c.b;
  }
  o.regions = ControlRegions(model.binding, model.node_vertices.size());
  return o;
}

float RobustMax(const std::vector<float>& values) {
  std::vector<float> finite;
  finite.reserve(values.size());
  for (float v : values)
    if (std::isfinite(v)) finite.push_back(v);
  if (finite.empty()) return 0;
  const size_t k = std::min(finite.size() - 1, size_t(0.98 * double(finite.size())));
  std::nth_element(finite.begin(), finite.begin() + std::ptrdiff_t(k), finite.end());
  return finite[k];
}

namespace {

// RMS of the error over each node's region (the regions overlap: a vertex counts for each node
// that moves it, as the highlight shows it).
std::vector<float> RegionRms(const GofOverlay& o, const std::vector<float>& error) {
  std::vector<float> rms(o.regions.size(), 0.0f);
  for (size_t j = 0; j < o.regions.size(); ++j) {
    double sq = 0;
    size_t n = 0;
    for (uint32_t v : o.regions[j])
      if (v < error.size() && std::isfinite(error[v])) sq += double(error[v]) * error[v], ++n;
    rms[j] = n ? float(std::sqrt(sq / double(n))) : 0.0f;
  }
  return rms;
}

}  // namespace

namespace {

// The side of the source surface a decoded vertex lies on (the closest source triangle's
// normal), times its distance.
std::vector<float> SignedErrors(const Mesh& decoded, const std::vector<float>& error, const Mesh& source,
                                const TriangleBvh& source_bvh) {
  std::vector<float> out(decoded.vertex_count());
  for (size_t v = 0; v < out.size(); ++v) {
    const Vec3& p = decoded.positions[v];
    const ClosestHit h = source_bvh.Closest(p);
    float sign = 1;
    if (h.found()) {
      const Face& face = source.faces[h.face];
      const Vec3 n = (source.positions[face[1]] - source.positions[face[0]])
                         .cross(source.positions[face[2]] - source.positions[face[0]]);
      sign = n.dot(p - h.point) < 0 ? -1.0f : 1.0f;
    }
    out[v] = sign * error[v];
  }
  return out;
}

// Every heatmap of frame t (see ComputeHeatmaps); one BVH of each surface.
void FrameHeatmaps(const Mesh& source, size_t t, CodingResult* r) {
  EncodedFrame& f = r->frames[t];
  if (source.faces.empty() || f.mesh.empty()) return;
  const TriangleBvh source_bvh(source);
  // One thread per frame already (the caller's chunks): the inner queries stay on it.
  if (f.vertex_error.size() != f.mesh.vertex_count()) f.vertex_error = VertexDistances(f.mesh, source_bvh, 1);
  r->signed_error[t] = SignedErrors(f.mesh, f.vertex_error, source, source_bvh);
  if (!f.predicted.empty() && f.predicted.size() == f.mesh.vertex_count()) {
    Mesh before = f.mesh;
    before.positions = f.predicted;
    r->predicted_error[t] = VertexDistances(before, source_bvh, 1);
  }
  if (!f.mesh.faces.empty()) r->source_error[t] = VertexDistances(source, TriangleBvh(f.mesh), 1);
}

}  // namespace

bool ComputeHeatmaps(const std::vector<Mesh>& source, CodingResult* r, Progress* progress) {
  const size_t n = r->frames.size();
  r->signed_error.assign(n, {});
  r->predicted_error.assign(n, {});
  r->source_error.assign(n, {});
  const size_t frames = std::min(n, source.size());
  std::atomic<int> done{0};
  std::atomic<bool> stop{false};
  if (progress) progress->SetDetail(kHeatmapPass, 0, 0);
  Report(progress, Stage::kEvaluating, 0, int(frames));
  // Frames are independent: one per task (core/parallel.h).
  ForEachChunk(frames, 1, [&](size_t, size_t begin, size_t end) {
    for (size_t t = begin; t < end && !stop.load(); ++t) {
      if (IsCancelled(progress)) {
        stop.store(true);
        return;
      }
      FrameHeatmaps(source[t], t, r);
      const int d = ++done;
      if (progress) progress->done.store(d);
    }
  });
  if (progress) progress->SetDetail(0, 0, 0);
  return !stop.load();
}

WorstPoint WorstPointOf(const CodingResult& r, size_t t, const Mesh* source) {
  WorstPoint w;
  const EncodedFrame& f = r.frames[t];
  for (size_t v = 0; v < f.vertex_error.size() && v < f.mesh.vertex_count(); ++v)
    if (std::isfinite(f.vertex_error[v]) && f.vertex_error[v] > w.distance)
      w = {true, false, uint32_t(v), f.vertex_error[v], f.mesh.positions[v]};
  if (t < r.source_error.size() && source)
    for (size_t v = 0; v < r.source_error[t].size() && v < source->vertex_count(); ++v)
      if (std::isfinite(r.source_error[t][v]) && r.source_error[t][v] > w.distance)
        w = {true, true, uint32_t(v), r.source_error[t][v], source->positions[v]};
  return w;
}

void PrepareDerivedData(CodingResult* r, const std::vector<Mesh>* source) {
  std::map<const GofModel*, std::shared_ptr<const GofOverlay>> made;
  r->overlay.assign(r->frames.size(), nullptr);
  r->frame_error_scale.assign(r->frames.size(), 0.0f);
  for (size_t t = 0; t < r->frames.size(); ++t) {
    const EncodedFrame& f = r->frames[t];
    if (f.model) {
      auto& slot = made[f.model.get()];
      if (!slot) slot = std::make_shared<GofOverlay>(MakeGofOverlay(*f.model, f.mesh.vertex_count()));
      r->overlay[t] = slot;
    }
    std::vector<float> both = f.vertex_error;
    if (t < r->predicted_error.size()) both.insert(both.end(), r->predicted_error[t].begin(), r->predicted_error[t].end());
    if (t < r->source_error.size()) both.insert(both.end(), r->source_error[t].begin(), r->source_error[t].end());
    r->frame_error_scale[t] = RobustMax(both);
  }
  r->region_rms.assign(r->frames.size(), {});
  for (size_t t = 0; t < r->frames.size(); ++t)
    if (r->overlay[t] && r->frames[t].vertex_error.size() == r->frames[t].mesh.vertex_count())
      r->region_rms[t] = RegionRms(*r->overlay[t], r->frames[t].vertex_error);
  std::vector<float> all;
  for (const EncodedFrame& f : r->frames) all.insert(all.end(), f.vertex_error.begin(), f.vertex_error.end());
  for (const std::vector<float>& e : r->predicted_error) all.insert(all.end(), e.begin(), e.end());
  for (const std::vector<float>& e : r->source_error) all.insert(all.end(), e.begin(), e.end());
  r->sequence_error_scale = RobustMax(all);
  r->worst.assign(r->frames.size(), WorstPoint{});
  for (size_t t = 0; t < r->frames.size(); ++t)
    r->worst[t] = WorstPointOf(*r, t, source && t < source->size() ? &(*source)[t] : nullptr);
}

}  // namespace edmc::studio
