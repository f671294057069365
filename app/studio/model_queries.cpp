#include "app/studio/model_queries.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/studio/frame_queries.h"
#include "codec/deform/gof_model.h"
#include "render/picking.h"

namespace edmc::studio {

bool HeatLocked(const Model& model) {
  switch (model.view.heat_lock) {
    case HeatLock::kOn: return model.view.lock_fraction > 0;
    case HeatLock::kOff: return false;
    case HeatLock::kAuto: break;
  }
  // Auto: locked while comparing, and as soon as there are two measured runs to switch between
  // (switching A must not change what a colour means: 0.00275 / 0.00243 / 0.00215 on dancer).
  const long measured = std::count_if(model.runs.runs.begin(), model.runs.runs.end(), [](const Run& r) { return r.evaluated; });
  return (model.comparing() || measured >= 2) && model.view.lock_fraction > 0;
}

double LockedTop(const Model& model) { return model.view.lock_fraction * model.diag(); }

namespace {

float SequenceScale(const CodingResult* r) { return r ? r->sequence_error_scale : 0; }
float FrameScale(const CodingResult* r, int t) {
  return r && t >= 0 && t < int(r->frame_error_scale.size()) ? r->frame_error_scale[size_t(t)] : 0;
}

}  // namespace

HeatRange CurrentHeatRange(const Model& model) {
  HeatRange r;
  const CodingResult* a = model.result.get();
  const CodingResult* b = model.comparing() ? model.result_b.get() : nullptr;
  if (HeatLocked(model)) {
    r.max = float(LockedTop(model));
  } else {
    switch (model.view.heat_mode) {
      case HeatRangeMode::kSequence: r.max = std::max(SequenceScale(a), SequenceScale(b)); break;
      case HeatRangeMode::kFrame: r.max = std::max(FrameScale(a, model.frame()), FrameScale(b, model.frame())); break;
      case HeatRangeMode::kCustom:
        r.min = model.view.custom_min;
        r.max = model.view.custom_max;
        break;
    }
  }
  if (!(r.max > r.min)) r.max = r.min + float(1e-4 * model.diag());  // a flat (perfect) frame
  if (model.view.signed_error) r.min = -r.max;
  return r;
}

std::vector<float> NodeCentres(const Model& model, int side) {
  const EncodedFrame* f = model.coded_frame(side);
  std::vector<float> xyz;
  const std::vector<Vec3>* shown = ShownPositions(model, side);  // on the mesh as drawn
  if (!f || !f->model || !shown) return xyz;
  for (uint32_t v : f->model->node_vertices)
    if (v < shown->size()) xyz.insert(xyz.end(), {(*shown)[v].x(), (*shown)[v].y(), (*shown)[v].z()});
  return xyz;
}

float NodeRadius(const Model& model) {
  // A fixed share of the diagonal from the home distance; closer in, the spheres shrink with the
  // distance (down to a sixth), so a zoomed-in view is not filled by them.
  const double diag = model.diag();
  const double home = 0.5 * diag / std::max(1e-3, std::sin(0.5 * double(model.camera.fov_y())));
  const double near = diag > 0 ? std::clamp(double(model.camera.distance()) / home, 1.0 / 6, 1.0) : 1.0;
  return float(0.0055 * diag * near) * model.view.node_scale;
}

int PickNode(const Model& model, float x, float y, int width, int height, int side) {
  if (!model.view.show_nodes || width <= 0 || height <= 0) return -1;
  const std::vector<float> c = NodeCentres(model, side);
  if (c.empty()) return -1;
  const render::Ray ray = model.camera.PixelRay(x, y, width, height);
  // A little larger than drawn: small spheres are hard to hit with a mouse.
  return render::PickSphere(ray, c.data(), c.size() / 3, nullptr, 1.5f * NodeRadius(model)).index;
}

NodeInfo DescribeNode(const Model& model, int index, int side) {
  NodeInfo info;
  const EncodedFrame* f = model.coded_frame(side);
  if (!f || !f->model || index < 0 || index >= int(f->model->node_vertices.size())) return info;
  info.index = index;
  info.vertex = f->model->node_vertices[size_t(index)];
  if (const GofOverlay* o = model.overlay(side); o && index < int(o->regions.size()))
    info.region_vertices = o->regions[size_t(index)].size();
  if (index < int(f->transforms.size())) {
    const NodeTransform& t = f->transforms[size_t(index)];
    info.has_motion = true;
    const float angle = t.rotation.norm();
    info.angle_degrees = angle * 180.0f / std::numbers::pi_v<float>;
    if (angle > 0) info.axis = t.rotation / angle;
    info.translation = t.translation;
  }
  if (const std::vector<double> costs = NodeCosts(model, side); size_t(index) < costs.size()) {
    info.cost = costs[size_t(index)];
    info.cost_rank = 1 + int(std::count_if(costs.begin(), costs.end(), [&](double c) { return c < info.cost; }));
  }
  return info;
}

std::vector<uint8_t> RegionMask(const Model& model, int node, int side) {
  const EncodedFrame* f = model.coded_frame(side);
  const GofOverlay* o = model.overlay(side);
  if (!f || !o || node < 0 || node >= int(o->regions.size())) return {};
  std::vector<uint8_t> mask(f->mesh.vertex_count(), 0);
  for (uint32_t v : o->regions[size_t(node)])
    if (v < mask.size()) mask[v] = 1;
  return mask;
}

void GofRange(const CodingResult& r, int t, int* first, int* end) {
  *first = *end = t;
  if (t < 0 || t >= r.frame_count()) return;
  const uint32_t gof = r.frames[size_t(t)].info.gof;
  while (*first > 0 && r.frames[size_t(*first - 1)].info.gof == gof) --*first;
  while (*end < r.frame_count() && r.frames[size_t(*end)].info.gof == gof) ++*end;
}

std::vector<RegionError> RegionErrors(const Model& model, int side) {
  const CodingResult* r = model.result_of(side);
  const GofOverlay* o = model.overlay(side);
  const int t = model.frame();
  if (!r || !o || t >= int(r->region_rms.size()) || r->region_rms[size_t(t)].empty()) return {};
  int first = 0, end = 0;
  GofRange(*r, t, &first, &end);
  std::vector<RegionError> out(o->regions.size());
  for (size_t j = 0; j < out.size(); ++j) {
    RegionError& e = out[j];
    e.node = int(j);
    e.vertices = o->regions[j].size();
    e.rms = j < r->region_rms[size_t(t)].size() ? r->region_rms[size_t(t)][j] : 0;
    for (int k = first; k < end; ++k) {
      const std::vector<float>& row = r->region_rms[size_t(k)];
      if (j < row.size() && (e.worst_frame < 0 || row[j] > e.worst_rms)) e.worst_frame = k, e.worst_rms = row[j];
    }
  }
  return out;
}

int NextWorseRegion(const Model& model, int node, int side) {
  std::vector<RegionError> e = RegionErrors(model, side);
  if (e.empty()) return -1;
  std::stable_sort(e.begin(), e.end(), [](const RegionError& x, const RegionError& y) { return x.rms > y.rms; });
  for (size_t i = 0; i < e.size(); ++i)
    if (e[i].node == node) return e[(i + 1) % e.size()].node;
  return e[0].node;
}

double FrameErrorOf(const CodingResult& r, int t) {
  if (t < 0 || t >= r.frame_count()) return 0;
  if (r.evaluated && size_t(t) < r.frame_errors.size()) return r.frame_errors[size_t(t)].rms_sym;
  double s = 0;
  size_t n = 0;
  for (float e : r.frames[size_t(t)].vertex_error)
    if (std::isfinite(e)) s += e, ++n;
  return n ? s / double(n) : 0;
}

int WorstFrame(const CodingResult& r, int first, int end) {
  int worst = -1;
  double top = -1;
  for (int t = std::max(0, first); t < std::min(end, r.frame_count()); ++t)
    if (const double e = FrameErrorOf(r, t); e > top) top = e, worst = t;
  return worst;
}

WinnerTable ComputeWinnerTable(const Model& m) {
  WinnerTable t;
  const EncodedFrame* f = m.coded_frame(0);
  const EncodedFrame* fb = m.coded_frame(1);
  if (!m.comparing() || !m.ab.valid() || m.ab.frame != m.frame() || !f || !fb) return t;
  t.valid = true;
  // Body parts by the source frame's proportions (the same rule for both runs' vertices).
  const BodyPartRule rule = BodyPartRule::Of(m.source_frame() ? *m.source_frame() : f->mesh);
  t.parts = BodyPartsVersus(rule, f->mesh, f->vertex_error, fb->mesh, fb->vertex_error);
  if (const GofOverlay* o = m.overlay(0))
    t.regions = RegionsVersus(o->dominant, int(o->regions.size()), f->vertex_error, m.ab.b_to_a, fb->vertex_error);
  std::stable_sort(t.regions.begin(), t.regions.end(), [](const Versus& x, const Versus& y) {
    return std::abs(x.rms_a - x.rms_b) > std::abs(y.rms_a - y.rms_b);
  });
  for (const auto* list : {&t.parts, &t.regions})
    for (const Versus& v : *list) t.largest = std::max({t.largest, v.rms_a, v.rms_b});
  for (const Versus& v : t.regions) t.a_wins += v.winner() == 'A', t.b_wins += v.winner() == 'B';
  return t;
}

}  // namespace edmc::studio
