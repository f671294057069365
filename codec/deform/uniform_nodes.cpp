// Farthest-point sampling of key nodes (method.md section 5, start layout; issue 3 item 1).
// Each step adds the vertex farthest from every node chosen so far, which spreads N nodes evenly
// in space whatever the vertex density of the capture.
#include "codec/deform/uniform_nodes.h"

#include <algorithm>
#include <limits>

#include "codec/geometry/topology.h"

namespace edmc {

namespace {

// The referenced vertex nearest the bbox centre: a stable, pose-independent start.
uint32_t SeedVertex(const Mesh& mesh, const std::vector<bool>& used) {
  const Vec3 centre = BoundingBox(mesh).center();
  uint32_t best = 0;
  float best_d = std::numeric_limits<float>::infinity();
  for (uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    if (!used[v]) continue;
    const float d = (mesh.positions[v] - centre).squaredNorm();
    if (d < best_d) best_d = d, best = v;
  }
  return best;
}

}  // namespace

std::vector<uint32_t> SampleUniformNodes(const Mesh& reference, int count) {
  const std::vector<bool> used = ReferencedVertices(reference);
  const size_t available = static_cast<size_t>(std::count(used.begin(), used.end(), true));
  const size_t target = std::min(available, static_cast<size_t>(std::max(count, 0)));
  std::vector<uint32_t> nodes;
  if (target == 0) return nodes;
  nodes.reserve(target);

  // dist[v]: squared distance from v to its nearest chosen node; -1 marks "never choose".
  const size_t n = reference.vertex_count();
  std::vector<float> dist(n, std::numeric_limits<float>::infinity());
  for (size_t v = 0; v < n; ++v)
    if (!used[v]) dist[v] = -1.0f;
  uint32_t next = SeedVertex(reference, used);
  while (true) {
    nodes.push_back(next);
    dist[next] = -1.0f;
    if (nodes.size() == target) break;
    const Vec3 p = reference.positions[next];
    float far_d = -1.0f;
    for (uint32_t v = 0; v < n; ++v) {
      if (dist[v] < 0) continue;
      dist[v] = std::min(dist[v], (reference.positions[v] - p).squaredNorm());
      if (dist[v] > far_d) far_d = dist[v], next = v;  // strict '>' keeps the lowest index on ties
    }
    if (far_d < 0) break;  // cannot happen while nodes.size() < available; a guard, not a path
  }
  std::sort(nodes.begin(), nodes.end());
  return nodes;
}

}  // namespace edmc
