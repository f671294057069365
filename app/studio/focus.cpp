#include "app/studio/focus.h"

#include <algorithm>
#include <cmath>

#include "app/studio/frame_queries.h"
#include "render/view_choice.h"

namespace edmc::studio {

namespace {

// Points the camera at the part from the best direction, framing `frame_radius` around it.
bool LookAtPart(Model& m, const std::vector<Vec3>& positions, const std::vector<Face>& faces,
                const std::vector<uint32_t>& part, float frame_radius) {
  if (part.empty() || positions.empty()) return false;
  render::ViewChoiceInput in;
  in.positions = positions.data()->data();
  in.vertex_count = positions.size();
  in.indices = faces.empty() ? nullptr : faces[0].data();
  in.triangle_count = faces.size();
  in.part = part.data();
  in.part_count = part.size();
  in.up = m.camera.up();
  in.preferred = m.camera.EyeDirection();
  const render::ViewChoice v = render::ChooseViewDirection(in);
  if (!v.valid) return false;
  const float r = std::max(frame_radius, 1.15f * v.radius);
  m.camera.LookAt(v.center, v.direction, 1.08f * r / std::sin(0.5f * m.camera.fov_y()));
  m.turntable = false;  // it would turn the region out of view again
  return true;
}

}  // namespace

const WorstPoint* CurrentWorstPoint(const Model& m, int side) {
  const CodingResult* r = m.result_of(side);
  const int t = m.frame();
  if (!r || t < 0 || t >= int(r->worst.size()) || !r->worst[size_t(t)].valid) return nullptr;
  return &r->worst[size_t(t)];
}

bool FrameRegion(Model& m, int side, int node) {
  const EncodedFrame* f = m.coded_frame(side);
  const GofOverlay* o = m.overlay(side);
  const std::vector<Vec3>* shown = ShownPositions(m, side);
  if (!f || !o || !shown || node < 0 || node >= int(o->regions.size())) return false;
  return LookAtPart(m, *shown, f->mesh.faces, o->regions[size_t(node)], float(0.05 * m.diag()));
}

bool FocusWorstPoint(Model& m, int side) {
  const WorstPoint* w = CurrentWorstPoint(m, side);
  const EncodedFrame* f = m.coded_frame(side);
  const Mesh* mesh = w && w->on_source ? m.source_frame() : f ? &f->mesh : nullptr;
  if (!w || !mesh || w->vertex >= mesh->vertex_count()) return false;
  // Its neighbourhood on its own surface is what must be seen; the frame keeps some context.
  const float near = float(0.03 * m.diag());
  std::vector<uint32_t> part;
  for (size_t v = 0; v < mesh->vertex_count(); ++v)
    if ((mesh->positions[v] - w->position).norm() <= near) part.push_back(uint32_t(v));
  if (!LookAtPart(m, mesh->positions, mesh->faces, part, float(0.12 * m.diag()))) return false;
  // The control region the point lies in: that of the decoded vertex nearest to it.
  if (const GofOverlay* o = m.overlay(side); o && f) {
    size_t best = SIZE_MAX;
    float d2 = 1e30f;
    for (size_t v = 0; v < f->mesh.vertex_count(); ++v)
      if (const float d = (f->mesh.positions[v] - w->position).squaredNorm(); d < d2) d2 = d, best = v;
    if (best < o->dominant.size() && o->dominant[best] >= 0) m.selected_node = o->dominant[best], m.selected_side = side;
  }
  return true;
}

bool FrameSelection(Model& m) {
  if (m.selected_node >= 0 && FrameRegion(m, m.selected_side, m.selected_node)) return true;
  return FocusWorstPoint(m, 0);
}

}  // namespace edmc::studio
