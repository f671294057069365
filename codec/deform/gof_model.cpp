#include "codec/deform/gof_model.h"

#include <algorithm>

#include "codec/geometry/point_index.h"
#include "codec/geometry/topology.h"

namespace edmc {

std::vector<Vec3> NodePositions(const Mesh& frame, const std::vector<uint32_t>& node_vertices) {
  std::vector<Vec3> out;
  out.reserve(node_vertices.size());
  for (uint32_t v : node_vertices) out.push_back(frame.positions[v]);
  return out;
}

std::vector<uint32_t> CarryNodes(const Mesh& last_frame, const std::vector<uint32_t>& nodes, const Mesh& iframe) {
  const std::vector<bool> used = ReferencedVertices(iframe);
  std::vector<uint32_t> ids;
  std::vector<Vec3> points;
  for (uint32_t v = 0; v < iframe.vertex_count(); ++v)
    if (used[v]) ids.push_back(v), points.push_back(iframe.positions[v]);
  const PointIndex index(std::move(points));
  std::vector<uint32_t> out;
  for (uint32_t n : nodes) {
    if (n >= last_frame.vertex_count()) continue;
    const uint32_t k = index.Nearest(last_frame.positions[n]);
    if (k != UINT32_MAX) out.push_back(ids[k]);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

GofModel BuildGofModel(const Mesh& iframe, std::vector<uint32_t> node_vertices, int q, bool with_graph) {
  GofModel m;
  m.node_vertices = std::move(node_vertices);
  m.binding = ComputeBinding(iframe, m.node_vertices, q);
  if (with_graph) m.graph = BuildNodeGraphFromBinding(m.binding, NodePositions(iframe, m.node_vertices));
  return m;
}

Mesh PredictFrame(const Mesh& previous, const GofModel& model, const std::vector<NodeTransform>& transforms) {
  Mesh next;
  next.faces = previous.faces;  // inside a GoF every frame has the I-frame's topology
  next.positions = ApplyDeformation(previous.positions, model.node_vertices, model.binding, transforms);
  return next;
}

}  // namespace edmc
