// Uniform key nodes (method.md section 5, "n^(0) dense and uniformly sampled over the surface";
// issue 3 item 1): farthest-point sampling over the reference mesh's vertices.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/mesh.h"

namespace edmc {

// `count` vertex indices spread evenly over the surface, returned sorted ascending and unique.
// Farthest-point sampling (Euclidean), seeded with the referenced vertex nearest the bbox centre;
// ties go to the lowest index, so the result is deterministic. count is clamped to the number of
// vertices that are in at least one face; isolated vertices are never chosen. Returns an empty
// list for count <= 0 or a mesh without faces. Safe on any mesh whose face indices are in range
// (faces with out-of-range indices are ignored).
std::vector<uint32_t> SampleUniformNodes(const Mesh& reference, int count);

// Which vertices are in at least one (index-valid) face.
std::vector<bool> ReferencedVertices(const Mesh& mesh);

// For every vertex, the lowest index of a vertex at exactly the same position (itself if none).
// Captured meshes are cut into patches along texture seams, with the seam vertices duplicated
// (tvm/dancer: 17 patches); walking the surface or finding its boundary must cross those seams.
std::vector<uint32_t> WeldCoincidentVertices(const Mesh& mesh);

}  // namespace edmc
