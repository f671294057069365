// Uniform key nodes (method.md section 5, "n^(0) dense and uniformly sampled over the surface";
// issue 3 item 1): farthest-point sampling over the reference mesh's vertices.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/geometry/mesh.h"

namespace edmc {

// `count` vertex indices spread evenly over the surface, returned sorted ascending and unique.
// Farthest-point sampling (Euclidean), seeded with the referenced vertex nearest the bbox centre
// (seed 0) or, for seed k > 0, with referenced vertex number floor(frac(k * 0.618..) * R) of the
// R referenced vertices (a golden-ratio walk, so seeds spread over the mesh): every seed is an
// equally uniform layout, and comparing layouts over several seeds measures their noise (issue
// 17). Ties go to the lowest index, so the result is deterministic. count is clamped to the number of
// vertices that are in at least one face; isolated vertices are never chosen. Returns an empty
// list for count <= 0 or a mesh without faces. Safe on any mesh whose face indices are in range
// (faces with out-of-range indices are ignored).
std::vector<uint32_t> SampleUniformNodes(const Mesh& reference, int count, int seed = 0);

// Farthest-point sampling in general: continues from the nodes already `chosen` (kept), adding
// vertices where `allowed` is true until `count` nodes in all (or no allowed vertex is left).
// With nothing chosen it seeds as SampleUniformNodes with `seed`. Sorted ascending. Deterministic.
std::vector<uint32_t> FarthestPointNodes(const Mesh& reference, const std::vector<bool>& allowed,
                                         std::vector<uint32_t> chosen, size_t count, int seed = 0);

}  // namespace edmc
