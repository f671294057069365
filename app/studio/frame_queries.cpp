#include "app/studio/frame_queries.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/common/bits_split.h"
#include "app/studio/model_queries.h"
#include "render/mesh_renderer.h"
#include "render/palette.h"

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

FrameEdits EditsOf(const FrameInfo& f) {
  if (f.type == format::FrameType::kIntra) return {};
  return {f.refinement_bits > 0, f.patch_bits > 0, f.deletion_bits > 0};
}

bool HasEdits(const CodingResult& r) {
  for (const EncodedFrame& f : r.frames)
    if (EditsOf(f.info).any()) return true;
  return false;
}

BitsBar BitsBarOf(const FrameInfo& f) {
  const BitsSplit s = SplitBits(f);  // as `edmc info` splits it
  const double motion = double(s.motion) / 1000, displacement = motion + double(s.residual) / 1000;
  return {motion, displacement, displacement + double(s.patch) / 1000};
}

glm::vec3 FaceOriginColor(FaceOrigin origin) {
  switch (origin) {
    case FaceOrigin::kRefined: return render::palette::kRefined;
    case FaceOrigin::kPatch: return render::palette::kPatch;
    case FaceOrigin::kReference: break;
  }
  return render::palette::kMaterial;
}

FaceOriginCounts CountFaceOrigins(const EncodedFrame& f) {
  FaceOriginCounts n;
  n.deleted = f.deleted_faces.size();
  if (f.face_origin.size() != f.mesh.face_count()) {  // empty: every face is the reference's
    n.reference = f.mesh.face_count();
    return n;
  }
  for (uint8_t o : f.face_origin) {
    if (o == uint8_t(FaceOrigin::kRefined)) ++n.refined;
    else if (o == uint8_t(FaceOrigin::kPatch)) ++n.patch;
    else ++n.reference;
  }
  return n;
}

OriginMesh MakeOriginMesh(const EncodedFrame& f, const std::vector<Vec3>& positions) {
  OriginMesh out;
  const Mesh& m = f.mesh;
  if (f.face_origin.size() != m.face_count() || positions.size() != m.vertex_count() || m.faces.empty()) return out;
  const std::vector<float> normals =
      render::ComputeVertexNormals(positions.data()->data(), positions.size(), m.faces[0].data(), m.face_count());
  const size_t corners = 3 * m.face_count();
  out.positions.reserve(3 * corners), out.normals.reserve(3 * corners), out.tints.reserve(3 * corners);
  out.indices.resize(corners);
  for (size_t i = 0; i < m.face_count(); ++i) {
    const glm::vec3 c = FaceOriginColor(FaceOrigin(f.face_origin[i]));
    for (uint32_t v : m.faces[i]) {
      const Vec3& p = positions[v];
      out.positions.insert(out.positions.end(), {p.x(), p.y(), p.z()});
      out.normals.insert(out.normals.end(), {normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]});
      out.tints.insert(out.tints.end(), {c.r, c.g, c.b});
    }
  }
  for (size_t k = 0; k < corners; ++k) out.indices[k] = uint32_t(k);
  return out;
}

}  // namespace edmc::studio
