// A triangle mesh prepared for many "closest point on this surface" queries from points that lie
// near it (a deformed frame, a prediction): a k-d tree over its vertices and each vertex's faces.
// The query finds the nearest vertex and projects exactly onto the faces around it (over seam
// copies too), which for a point near a reasonably meshed surface is where the closest point
// lies, at a third of the cost of an exact BVH query. Not exact far from the surface or near a
// long thin triangle: use TriangleBvh (geometry/bvh.h) where exactness matters (the metrics).
// Also holds what its users need per vertex: normals, seam welds, the open boundary.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/geometry/bvh.h"
#include "codec/geometry/mesh.h"
#include "codec/geometry/point_index.h"
#include "codec/geometry/topology.h"

namespace edmc {

struct SurfaceIndex {
  // `mesh` is borrowed and must outlive the index. Faces must have in-range indices.
  explicit SurfaceIndex(const Mesh& mesh);
  explicit SurfaceIndex(Mesh&&) = delete;  // it would dangle

  // The closest point to `query` on the faces around its nearest vertex (`face`, `barycentric`
  // and `distance` as TriangleBvh's); not found() if the mesh has no vertices or the query is
  // not finite. Thread-safe.
  ClosestHit Closest(const Vec3& query) const;
  // The same around a given vertex.
  ClosestHit ClosestAround(uint32_t vertex, const Vec3& query) const;
  // The nearest vertex that a face uses (an unreferenced vertex, such as a reconstruction's
  // ghost, is not on the surface) and its squared distance; UINT32_MAX if none.
  uint32_t NearestVertex(const Vec3& query, float* distance2 = nullptr) const;

  const Mesh* mesh;
  std::vector<Vec3> normals;  // area-weighted vertex normals
  std::vector<uint32_t> rep;  // WeldCoincidentVertices(mesh)
  OpenBoundary boundary;      // over welded vertices
  std::vector<uint32_t> vertex_ids;  // the referenced vertices, in index order
  PointIndex vertices;               // over them: point k is vertex vertex_ids[k]
  VertexFaces rings;          // faces around each welded vertex (filled for representatives)
};

}  // namespace edmc
