// Vertex facts that follow from the faces: which vertices are used, and which coincide
// (captured meshes duplicate vertices along texture seams).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/geometry/mesh.h"

namespace edmc {

// Which vertices are in at least one (index-valid) face.
std::vector<bool> ReferencedVertices(const Mesh& mesh);

// For every vertex, the lowest index of a vertex at exactly the same position (itself if none).
// Captured meshes are cut into patches along texture seams, with the seam vertices duplicated
// (tvm/dancer: 17 patches); walking the surface or finding its boundary must cross those seams.
std::vector<uint32_t> WeldCoincidentVertices(const Mesh& mesh);

}  // namespace edmc
