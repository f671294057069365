#include "app/studio/coding_result.h"

#include <algorithm>
#include <cmath>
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

void ComputeSignedErrors(const std::vector<Mesh>& source, CodingResult* r) {
  r->signed_error.assign(r->frames.size(), {});
  if (source.size() != r->frames.size()) return;
  // Frames are independent: one per task (core/parallel.h).
  ForEachChunk(r->frames.size(), 1, [&](size_t, size_t begin, size_t end) {
    for (size_t t = begin; t < end; ++t) {
      const EncodedFrame& f = r->frames[t];
      if (f.vertex_error.size() != f.mesh.vertex_count() || source[t].faces.empty()) continue;
      const TriangleBvh bvh(source[t]);
      std::vector<float>& out = r->signed_error[t];
      out.resize(f.mesh.vertex_count());
      for (size_t v = 0; v < out.size(); ++v) {
        const Vec3& p = f.mesh.positions[v];
        const ClosestHit h = bvh.Closest(p);
        float sign = 1;
        if (h.found()) {
          const Face& face = source[t].faces[h.face];
          const Vec3 n = (source[t].positions[face[1]] - source[t].positions[face[0]])
                             .cross(source[t].positions[face[2]] - source[t].positions[face[0]]);
          sign = n.dot(p - h.point) < 0 ? -1.0f : 1.0f;
        }
        out[v] = sign * f.vertex_error[v];
      }
    }
  });
}

void ComputePredictedErrors(const std::vector<Mesh>& source, CodingResult* r) {
  r->predicted_error.assign(r->frames.size(), {});
  if (source.size() != r->frames.size()) return;
  ForEachChunk(r->frames.size(), 1, [&](size_t, size_t begin, size_t end) {
    for (size_t t = begin; t < end; ++t) {
      const EncodedFrame& f = r->frames[t];
      if (f.predicted.size() != f.mesh.vertex_count() || f.predicted.empty() || source[t].faces.empty()) continue;
      Mesh before = f.mesh;
      before.positions = f.predicted;
      r->predicted_error[t] = VertexDistances(before, TriangleBvh(source[t]));
    }
  });
}

void PrepareDerivedData(CodingResult* r) {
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
    r->frame_error_scale[t] = RobustMax(both);
  }
  r->region_rms.assign(r->frames.size(), {});
  for (size_t t = 0; t < r->frames.size(); ++t)
    if (r->overlay[t] && r->frames[t].vertex_error.size() == r->frames[t].mesh.vertex_count())
      r->region_rms[t] = RegionRms(*r->overlay[t], r->frames[t].vertex_error);
  std::vector<float> all;
  for (const EncodedFrame& f : r->frames) all.insert(all.end(), f.vertex_error.begin(), f.vertex_error.end());
  for (const std::vector<float>& e : r->predicted_error) all.insert(all.end(), e.begin(), e.end());
  r->sequence_error_scale = RobustMax(all);
}

}  // namespace edmc::studio
