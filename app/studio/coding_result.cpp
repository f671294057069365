#include "app/studio/coding_result.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "app/studio/region_colors.h"
#include "codec/deform/deformation.h"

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
    r->frame_error_scale[t] = RobustMax(f.vertex_error);
  }
  std::vector<float> all;
  for (const EncodedFrame& f : r->frames) all.insert(all.end(), f.vertex_error.begin(), f.vertex_error.end());
  r->sequence_error_scale = RobustMax(all);
}

}  // namespace edmc::studio
