// Closest-point queries on a triangle mesh: an exact point-triangle routine and a BVH.
// Used by the metrics (method.md section 8, METRO) and by the encoder's edits and estimates
// (method.md section 7), which build several trees per P-frame and query them millions of
// times. Point-triangle: Ericson, "Real-Time Collision Detection" (2005), 5.1.5. Tree: Embree 3
// (Debian libembree-dev), searched with rtcPointQuery (issue 24: its build took half the time of
// the project's own binned-SAH tree at the same query speed; docs/results.md). The decoder uses
// none of this: only the encoder's choices and the metrics depend on it.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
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
// A triangle as the query loop reads it: corner a and the two edges from it.
struct PackedTriangle {
  Vec3 a, ab, ac;
};
}  // namespace bvh_internal

// A tree over a mesh's triangles, built on construction; it copies the mesh. Copies share the
// (immutable) Embree scene. Safe on untrusted meshes: faces with an out-of-range vertex index or a
// non-finite corner are left out of the tree (they are never hit); face indices in results still
// refer to mesh.faces. Measured on dancer (39k faces, one thread, edmc-bench closest): build
// ~9-12 ms (the own tree's was 16-25 ms), ~0.8M queries/s for the next frame's vertices.
class TriangleBvh {
 public:
  TriangleBvh() = default;
  explicit TriangleBvh(const Mesh& mesh);

  // Closest surface point within max_distance (inclusive); not found() if no triangle is that
  // close, if the tree is empty, or if the query is not finite. The winning triangle is chosen
  // in float (ties to the lower face, so the answer does not depend on the tree's shape) and its
  // distance is then recomputed in double, so `distance` is accurate to float rounding of the
  // result even for distances far below the coordinates' magnitude.
  // Thread-safe: const, no shared scratch state.
  ClosestHit Closest(const Vec3& query,
                     float max_distance = std::numeric_limits<float>::infinity()) const;

  size_t face_count() const { return mesh_.faces.size(); }
  const Mesh& mesh() const { return mesh_; }  // the copy it holds

 private:
  struct Scene;
  Mesh mesh_;
  std::shared_ptr<const Scene> scene_;                // Embree's tree, shared by copies
  std::vector<bvh_internal::PackedTriangle> packed_;  // in face order
  std::vector<uint32_t> packed_face_;  // packed_[i] is mesh_.faces[packed_face_[i]]
};

}  // namespace edmc
