#include "app/studio/frame_queries.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/model_queries.h"

namespace edmc::studio {

bool HasPrediction(const EncodedFrame& f) {
  return !f.predicted.empty() && f.predicted.size() == f.mesh.vertex_count();
}

void ToggleBeforeResidual(ViewSettings& v) {
  const bool before = !(v.decoded_before_residual || v.error_before_residual);
  v.decoded_before_residual = v.error_before_residual = before;
}

bool ShowsBeforeResidual(const Model& model, int side, bool error_view) {
  const EncodedFrame* f = model.coded_frame(side);
  const bool asked = error_view ? model.view.error_before_residual : model.view.decoded_before_residual;
  if (!asked || !f || !HasPrediction(*f)) return false;
  if (error_view && model.view.signed_error) return false;  // the signed error exists after them only
  if (!error_view) return true;
  const CodingResult* r = model.result_of(side);
  const size_t t = size_t(model.frame());
  return r && t < r->predicted_error.size() && r->predicted_error[t].size() == f->mesh.vertex_count();
}

const std::vector<Vec3>* ShownPositions(const Model& model, int side) {
  const EncodedFrame* f = model.coded_frame(side);
  if (!f) return nullptr;
  return ShowsBeforeResidual(model, side, false) ? &f->predicted : &f->mesh.positions;
}

const std::vector<float>* ShownErrors(const Model& model, int side) {
  const EncodedFrame* f = model.coded_frame(side);
  if (!f) return nullptr;
  if (ShowsBeforeResidual(model, side, true)) return &model.result_of(side)->predicted_error[size_t(model.frame())];
  return f->vertex_error.size() == f->mesh.vertex_count() && !f->vertex_error.empty() ? &f->vertex_error : nullptr;
}

int KeyFrameOfGof(const CodingResult& r, int t) {
  int first = 0, end = 0;
  GofRange(r, t, &first, &end);
  if (first >= end) return -1;
  const uint32_t key = r.frames[size_t(first)].key_frame;
  return key == UINT32_MAX ? -1 : int(key);
}

bool IsKeyFrame(const CodingResult& r, int t) { return t >= 0 && KeyFrameOfGof(r, t) == t; }

std::vector<double> NodeCosts(const Model& model, int side) {
  const CodingResult* r = model.result_of(side);
  const EncodedFrame* f = model.coded_frame(side);
  if (!r || !f || !f->model) return {};
  int first = 0, end = 0;
  GofRange(*r, model.frame(), &first, &end);
  const EncodedFrame& head = r->frames[size_t(first)];  // the I-frame: the GoF's node facts
  // A carried set (node reuse) is another model than the one the costs were measured on.
  if (head.node_cost.size() != f->model->node_vertices.size()) return {};
  if (first + 1 < end && r->frames[size_t(first + 1)].model != f->model) return {};
  return head.node_cost;
}

CostScale CostScaleOf(const std::vector<double>& costs) {
  CostScale s;
  s.lo = 1e300;
  for (double c : costs)
    if (c > 0 && std::isfinite(c)) s.lo = std::min(s.lo, c), s.hi = std::max(s.hi, c);
  if (!(s.hi > 0)) s.lo = 0;
  return s;
}

float CostPosition(double cost, const CostScale& s) {
  if (!s.valid() || !(cost > 0)) return 0;
  if (s.hi <= s.lo) return 1;
  return float(std::clamp(std::log(cost / s.lo) / std::log(s.hi / s.lo), 0.0, 1.0));
}

std::vector<float> NodeCostColors(const std::vector<double>& costs, render::Colormap map) {
  const CostScale s = CostScaleOf(costs);
  if (!s.valid()) return {};
  std::vector<float> rgb;
  rgb.reserve(3 * costs.size());
  for (double c : costs) {
    const render::Rgb col = render::ColormapRgb(map, CostPosition(c, s));
    rgb.insert(rgb.end(), {col.r, col.g, col.b});
  }
  return rgb;
}

std::string NodesCsv(const Model& model, int side) {
  std::string csv = "node,vertex,x,y,z,region_vertices,cost\n";
  const EncodedFrame* f = model.coded_frame(side);
  const std::vector<float> xyz = NodeCentres(model, side);
  if (!f || !f->model || xyz.size() != 3 * f->model->node_vertices.size()) return csv;
  const std::vector<double> costs = NodeCosts(model, side);
  const GofOverlay* o = model.overlay(side);
  for (size_t j = 0; j < f->model->node_vertices.size(); ++j) {
    char buf[200];
    const size_t region = o && j < o->regions.size() ? o->regions[j].size() : 0;
    std::snprintf(buf, sizeof buf, "%zu,%u,%.6g,%.6g,%.6g,%zu,", j, f->model->node_vertices[j], xyz[3 * j], xyz[3 * j + 1],
                  xyz[3 * j + 2], region);
    csv += buf;
    if (j < costs.size()) std::snprintf(buf, sizeof buf, "%.6g", costs[j]), csv += buf;
    csv += "\n";
  }
  return csv;
}

}  // namespace edmc::studio
