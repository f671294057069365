// Farthest-point sampling of key nodes (method.md section 5, start layout; issue 3 item 1).
// Each step adds the vertex farthest from every node chosen so far, which spreads N nodes evenly
// in space whatever the vertex density of the capture.
#include "codec/deform/uniform_nodes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "codec/geometry/topology.h"

namespace edmc {

namespace {

// Seed 0: the referenced vertex nearest the bbox centre, a stable, pose-independent start.
// Seed k > 0: the allowed vertex at a golden-ratio fraction of the way through them.
uint32_t SeedVertex(const Mesh& mesh, const std::vector<bool>& used, int seed) {
  if (seed > 0) {
    std::vector<uint32_t> allowed;
    for (uint32_t v = 0; v < mesh.vertex_count(); ++v)
      if (used[v]) allowed.push_back(v);
    if (allowed.empty()) return 0;
    const double walk = double(seed) * 0.6180339887498949;
    return allowed[std::min(allowed.size() - 1, size_t((walk - std::floor(walk)) * double(allowed.size())))];
  }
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

std::vector<uint32_t> FarthestPointNodes(const Mesh& reference, const std::vector<bool>& allowed,
                                         std::vector<uint32_t> chosen, size_t count, int seed) {
  const size_t n = reference.vertex_count();
  size_t available = 0;
  for (size_t v = 0; v < n; ++v) available += allowed[v];
  const size_t target = std::min(available + chosen.size(), count);
  // dist[v]: squared distance from v to its nearest chosen node; -1 marks "never choose".
  std::vector<float> dist(n, std::numeric_limits<float>::infinity());
  for (size_t v = 0; v < n; ++v)
    if (!allowed[v]) dist[v] = -1.0f;
  auto add = [&](uint32_t node) {  // returns the farthest allowed vertex from every node so far
    dist[node] = -1.0f;
    const Vec3 p = reference.positions[node];
    float far_d = -1.0f;
    uint32_t far = 0;
    for (uint32_t v = 0; v < n; ++v) {
      if (dist[v] < 0) continue;
      dist[v] = std::min(dist[v], (reference.positions[v] - p).squaredNorm());
      if (dist[v] > far_d) far_d = dist[v], far = v;  // strict '>' keeps the lowest index on ties
    }
    return far_d < 0 ? UINT32_MAX : far;
  };
  uint32_t next = UINT32_MAX;
  if (chosen.empty() && target > 0) chosen.push_back(SeedVertex(reference, allowed, seed));
  for (uint32_t c : chosen) next = add(c);
  while (chosen.size() < target && next != UINT32_MAX) {
    chosen.push_back(next);
    next = add(next);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

std::vector<uint32_t> SampleUniformNodes(const Mesh& reference, int count, int seed) {
  return FarthestPointNodes(reference, ReferencedVertices(reference), {}, size_t(std::max(count, 0)), seed);
}

}  // namespace edmc
