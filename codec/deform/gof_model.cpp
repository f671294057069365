#include "codec/deform/gof_model.h"

namespace edmc {

std::vector<Vec3> NodePositions(const Mesh& frame, const std::vector<uint32_t>& node_vertices) {
  std::vector<Vec3> out;
  out.reserve(node_vertices.size());
  for (uint32_t v : node_vertices) out.push_back(frame.positions[v]);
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
