#include "codec/deform/simplify_nodes.h"

#include <meshoptimizer.h>

#include <algorithm>

#include "codec/deform/uniform_nodes.h"
#include "codec/geometry/topology.h"

namespace edmc {

std::vector<uint32_t> SimplificationNodes(const Mesh& reference, int count) {
  const size_t n = reference.vertex_count();
  if (count <= 0 || reference.faces.empty()) return {};
  const std::vector<uint32_t> rep = WeldCoincidentVertices(reference);
  std::vector<uint32_t> indices;
  indices.reserve(reference.faces.size() * 3);
  for (const Face& f : reference.faces)
    for (uint32_t v : f) indices.push_back(rep[v]);
  std::vector<uint32_t> kept(indices.size());
  std::vector<bool> survivor;
  size_t survivors = 0;
  // A closed surface has about two triangles a vertex; the simplifier may stop above the target
  // (borders, components), so the target shrinks until few enough vertices survive.
  for (size_t target = size_t(count) * 6; target >= 3; target = target * 2 / 3) {
    const size_t kept_count = meshopt_simplify(kept.data(), indices.data(), indices.size(),
                                               reference.position_data(), n, sizeof(Vec3), target, 1.0f, 0, nullptr);
    survivor.assign(n, false);
    for (size_t i = 0; i < kept_count; ++i) survivor[kept[i]] = true;
    survivors = size_t(std::count(survivor.begin(), survivor.end(), true));
    if (survivors <= size_t(count) * 5 / 4) break;
  }
  if (survivors >= size_t(count)) return FarthestPointNodes(reference, survivor, {}, size_t(count));
  std::vector<uint32_t> chosen;
  for (uint32_t v = 0; v < n; ++v)
    if (survivor[v]) chosen.push_back(v);
  return FarthestPointNodes(reference, ReferencedVertices(reference), chosen, size_t(count));
}

}  // namespace edmc
