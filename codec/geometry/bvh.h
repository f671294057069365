// Closest-point queries on a triangle mesh: an exact point-triangle routine and an AABB tree.
// Used by the metrics (method.md section 8, METRO) and by the solver's correspondence search
// (method.md section 4), which issues millions of queries per frame, so the query path is the
// part that is tuned. Point-triangle: Ericson, "Real-Time Collision Detection" (2005), 5.1.5.
// Tree: binned surface-area-heuristic build (Wald, "On fast construction of SAH-based bounding
// volume hierarchies", 2007), depth-first compact node array, nearest-child-first traversal.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "codec/geometry/mesh.h"

namespace edmc {

struct ClosestHit {
  Vec3 point = Vec3::Zero();        // closest point on the surface
  float distance = std::numeric_limits<float>::infinity();
  uint32_t face = UINT32_MAX;       // index into mesh.faces
  Vec3 barycentric = Vec3::Zero();  // of `point` in that face (sums to 1)
  bool found() const { return face != UINT32_MAX; }
};

// Exact closest point on triangle abc to p (Ericson's Voronoi-region method, evaluated in double).
// `barycentric`, if given, receives the weights of a, b, c (non-negative, sum 1). Degenerate
// triangles (collinear or coincident corners) are handled as their closest edge: no NaN for
// finite input.
Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                            Vec3* barycentric = nullptr);

// Layout shared by bvh.h and bvh.cpp only.
namespace bvh_internal {
// 32 bytes: a box, and either the first of two adjacent children or, for a leaf (count > 0),
// its first entry in the packed triangle array.
struct Node {
  float lo[3];
  uint32_t first;
  float hi[3];
  uint32_t count;
};
// A triangle as the query loop reads it: corner a and the two edges from it.
struct PackedTriangle {
  Vec3 a, ab, ac;
};
}  // namespace bvh_internal

// AABB tree over a mesh's triangles. Builds in O(n log n) on construction and copies the mesh.
// Safe on untrusted meshes: faces with an out-of-range vertex index or a non-finite corner are
// left out of the tree (they are never hit); face indices in results still refer to mesh.faces.
// Measured on dancer_fr0005 (39k faces, one core of this machine, Release): build ~25 ms;
// ~1.8M queries/s for points on a nearby surface in SampleSurface order, ~0.9M/s for the
// vertices of the next frame, ~0.7M/s for the same points in random order (cache misses).
class TriangleBvh {
 public:
  TriangleBvh() = default;
  explicit TriangleBvh(const Mesh& mesh);

  // Closest surface point within max_distance (inclusive); not found() if no triangle is that
  // close, if the tree is empty, or if the query is not finite. The winning triangle is chosen
  // in float and its distance is then recomputed in double, so `distance` is accurate to float
  // rounding of the result even for distances far below the coordinates' magnitude.
  // Thread-safe: const, no shared scratch state.
  ClosestHit Closest(const Vec3& query,
                     float max_distance = std::numeric_limits<float>::infinity()) const;

  size_t face_count() const { return mesh_.faces.size(); }
  const Mesh& mesh() const { return mesh_; }  // the copy it holds

 private:
  Mesh mesh_;
  std::vector<bvh_internal::Node> nodes_;             // nodes_[0] is the root
  std::vector<bvh_internal::PackedTriangle> packed_;  // in leaf order
  std::vector<uint32_t> packed_face_;  // packed_[i] is mesh_.faces[packed_face_[i]]
};

}  // namespace edmc
