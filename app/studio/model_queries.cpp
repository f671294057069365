#include "app/studio/model_queries.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "codec/deform/gof_model.h"
#include "render/picking.h"

namespace edmc::studio {

HeatRange CurrentHeatRange(const Model& model) {
  HeatRange r;
  const CodingResult* res = model.result.get();
  switch (model.view.heat_mode) {
    case HeatRangeMode::kSequence:
      r.max = res ? res->sequence_error_scale : 0;
      break;
    case HeatRangeMode::kFrame:
      if (res && model.frame() < int(res->frame_error_scale.size()))
        r.max = res->frame_error_scale[size_t(model.frame())];
      break;
    case HeatRangeMode::kCustom:
      r.min = model.view.custom_min;
      r.max = model.view.custom_max;
      break;
  }
  if (!(r.max > r.min)) r.max = r.min + float(1e-4 * model.diag());  // a flat (perfect) frame
  return r;
}

std::vector<float> NodeCentres(const Model& model) {
  const EncodedFrame* f = model.coded_frame();
  std::vector<float> xyz;
  if (!f || !f->model) return xyz;
  for (const Vec3& p : NodePositions(f->mesh, f->model->node_vertices)) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  return xyz;
}

float NodeRadius(const Model& model) { return float(0.0055 * model.diag()) * model.view.node_scale; }

int PickNode(const Model& model, float x, float y, int width, int height) {
  if (!model.view.show_nodes || width <= 0 || height <= 0) return -1;
  const std::vector<float> c = NodeCentres(model);
  if (c.empty()) return -1;
  const render::Ray ray = model.camera.PixelRay(x, y, width, height);
  // A little larger than drawn: small spheres are hard to hit with a mouse.
  return render::PickSphere(ray, c.data(), c.size() / 3, nullptr, 1.5f * NodeRadius(model)).index;
}

NodeInfo DescribeNode(const Model& model, int index) {
  NodeInfo info;
  const EncodedFrame* f = model.coded_frame();
  if (!f || !f->model || index < 0 || index >= int(f->model->node_vertices.size())) return info;
  info.index = index;
  info.vertex = f->model->node_vertices[size_t(index)];
  if (const GofOverlay* o = model.overlay(); o && index < int(o->regions.size()))
    info.region_vertices = o->regions[size_t(index)].size();
  if (index < int(f->transforms.size())) {
    const NodeTransform& t = f->transforms[size_t(index)];
    info.has_motion = true;
    const float angle = t.rotation.norm();
    info.angle_degrees = angle * 180.0f / std::numbers::pi_v<float>;
    if (angle > 0) info.axis = t.rotation / angle;
    info.translation = t.translation;
  }
  return info;
}

std::vector<uint8_t> RegionMask(const Model& model, int node) {
  const EncodedFrame* f = model.coded_frame();
  const GofOverlay* o = model.overlay();
  if (!f || !o || node < 0 || node >= int(o->regions.size())) return {};
  std::vector<uint8_t> mask(f->mesh.vertex_count(), 0);
  for (uint32_t v : o->regions[size_t(node)])
    if (v < mask.size()) mask[v] = 1;
  return mask;
}

}  // namespace edmc::studio
