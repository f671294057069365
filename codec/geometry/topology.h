// Vertex facts that follow from the faces: which vertices are used, and which coincide
// (captured meshes duplicate vertices along texture seams).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/geometry/mesh.h"

namespace edmc {

// Which vertices are in at least one (index-valid) face.
std::vector<bool> ReferencedVertices(const Mesh& mesh);

// Vertices in at least one face.
size_t ReferencedVertexCount(const Mesh& mesh);
// `mesh` without its unreferenced vertices (a reconstruction's ghosts, method.md 7); the others
// keep their order. A copy of `mesh` when it has none.
Mesh WithoutUnreferencedVertices(const Mesh& mesh);

// For every vertex, the lowest index of a vertex at exactly the same position (itself if none).
// Captured meshes are cut into patches along texture seams, with the seam vertices duplicated
// (tvm/dancer: 17 patches); walking the surface or finding its boundary must cross those seams.
std::vector<uint32_t> WeldCoincidentVertices(const Mesh& mesh);

// For every vertex, the faces that use it (compressed rows): faces[start[v] .. start[v+1]).
// Faces with an out-of-range index are left out.
struct VertexFaces {
  std::vector<uint32_t> start;
  std::vector<uint32_t> faces;
};
VertexFaces BuildVertexFaces(const Mesh& mesh);

// The open boundary of a mesh: edges used by exactly one face, compared on welded vertices
// (`rep` from WeldCoincidentVertices), so a texture seam is not a boundary. Faces must have
// in-range indices. Linear time: edges are bucketed by their lower vertex, not sorted.
struct OpenBoundary {
  std::vector<uint8_t> on_boundary;  // per vertex; copies of a welded vertex share the flag
  std::vector<uint32_t> start;       // per vertex + 1: CSR into `next`, filled for representatives
  std::vector<uint32_t> next;        // boundary neighbours, as representatives
  // True if the welded vertices a and b (representatives) span a boundary edge.
  bool IsEdge(uint32_t a, uint32_t b) const;
};
OpenBoundary FindOpenBoundary(const Mesh& mesh, const std::vector<uint32_t>& rep);

}  // namespace edmc
