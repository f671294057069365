#include "codec/geometry/topology.h"

#include <algorithm>

namespace edmc {

std::vector<bool> ReferencedVertices(const Mesh& mesh) {
  std::vector<bool> used(mesh.vertex_count(), false);
  const size_t n = mesh.vertex_count();
  for (const Face& f : mesh.faces) {
    if (f[0] >= n || f[1] >= n || f[2] >= n) continue;
    for (uint32_t v : f) used[v] = true;
  }
  return used;
}

std::vector<uint32_t> WeldCoincidentVertices(const Mesh& mesh) {
  const size_t n = mesh.vertex_count();
  std::vector<uint32_t> order(n);
  for (uint32_t v = 0; v < n; ++v) order[v] = v;
  auto less = [&](uint32_t a, uint32_t b) {
    const Vec3 &p = mesh.positions[a], &q = mesh.positions[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<uint32_t> rep(n);
  for (size_t i = 0; i < n;) {
    size_t j = i + 1;
    while (j < n && mesh.positions[order[j]] == mesh.positions[order[i]]) ++j;
    for (size_t k = i; k < j; ++k) rep[order[k]] = order[i];  // order[i] is the lowest index of the run
    i = j;
  }
  return rep;
}

}  // namespace edmc
