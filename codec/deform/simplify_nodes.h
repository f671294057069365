// Key nodes from a mesh simplification (the paper's third baseline, its Fig. 6): the reference
// simplified to about N vertices by meshoptimizer's edge-collapse simplifier (Debian's
// libmeshoptimizer), whose output keeps original vertices, so the nodes are reference vertices.
// Texture seams are welded first (the simplifier would keep seam edges as borders); the count is
// then made exactly N by farthest-point sampling among the survivors, or from them.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/geometry/mesh.h"

namespace edmc {

// `count` vertex ids, sorted ascending and unique (fewer only if the mesh has fewer vertices in
// faces). Deterministic.
std::vector<uint32_t> SimplificationNodes(const Mesh& reference, int count);

}  // namespace edmc
