// Correspondences of the extractor D (method.md section 4, non-rigid ICP data term):
// source-to-target closest points on the target surface (TriangleBvh), target-to-source nearest
// deformed source vertices (nanoflann kd-tree, rebuilt for every search since the source moves).
// Pairs are rejected when too far apart, when the normals disagree by more than the set angle,
// or when they land on an open boundary (a hole's rim is not where the surface is).
#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>

#include "codec/deform/solver_internal.h"

namespace edmc::ed_internal {
namespace {

// Interpolated target normal at a hit; the face normal when the vertex normals cancel.
V3 TargetNormalAt(const Problem& p, const ClosestHit& hit) {
  const Face& f = p.target->faces[hit.face];
  V3 n = V3::Zero();
  for (int k = 0; k < 3; ++k) n += double(hit.barycentric[k]) * p.target_normals[f[size_t(k)]];
  double len = n.norm();
  if (len > 0) return n / len;
  const V3 e1 = p.target_x[f[1]] - p.target_x[f[0]], e2 = p.target_x[f[2]] - p.target_x[f[0]];
  n = e1.cross(e2);
  len = n.norm();
  return len > 0 ? V3(n / len) : V3::Zero();
}

bool IsBoundaryEdge(const Problem& p, uint32_t a, uint32_t b) {
  for (uint32_t c : p.target_boundary_edges[a])  // welded indices
    if (c == p.target_rep[b]) return true;
  return false;
}

// A closest point on a boundary edge or boundary vertex of the target.
bool OnTargetBoundary(const Problem& p, const ClosestHit& hit) {
  constexpr float kEps = 1e-5f;
  const Face& f = p.target->faces[hit.face];
  int zeros = 0, inside = -1;
  for (int k = 0; k < 3; ++k) {
    if (hit.barycentric[k] <= kEps) ++zeros; else inside = k;
  }
  if (zeros == 0) return false;
  if (zeros >= 2) return p.target_boundary_vertex[f[size_t(inside)]] != 0;
  for (int k = 0; k < 3; ++k)
    if (hit.barycentric[k] <= kEps) return IsBoundaryEdge(p, f[size_t((k + 1) % 3)], f[size_t((k + 2) % 3)]);
  return false;
}

void SourceToTarget(const Problem& p, const std::vector<V3>& deformed, const std::vector<V3>& normals,
                    double max_distance, double min_cos, size_t stride, std::vector<Pair>& out) {
  const float max_world = float(max_distance * p.scale);
  for (size_t i = 0; i < p.source_samples.size(); i += stride) {
    const uint32_t v = p.source_samples[i];
    if (normals[v].squaredNorm() == 0) continue;  // isolated vertex: no surface to compare
    const Vec3 query = p.centre + (p.scale * deformed[v]).cast<float>();
    const ClosestHit hit = p.bvh->Closest(query, max_world);
    if (!hit.found() || OnTargetBoundary(p, hit)) continue;
    const V3 n = TargetNormalAt(p, hit);
    if (n.dot(normals[v]) < min_cos) continue;
    out.push_back({v, (hit.point - p.centre).cast<double>() / p.scale, n});
  }
}

// nanoflann's dataset interface over the deformed source vertices (floats are enough to find the
// nearest vertex; the residual itself is computed in double).
struct PointCloud {
  std::vector<Vec3> pts;
  size_t kdtree_get_point_count() const { return pts.size(); }
  float kdtree_get_pt(size_t i, size_t dim) const { return pts[i][Eigen::Index(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointCloud>, PointCloud, 3, uint32_t>;

void TargetToSource(const Problem& p, const std::vector<V3>& deformed, const std::vector<V3>& normals,
                    double max_distance, double min_cos, size_t stride, std::vector<Pair>& out) {
  if (p.target_samples.empty()) return;
  PointCloud cloud;
  cloud.pts.reserve(deformed.size());
  for (const V3& x : deformed) cloud.pts.push_back(x.cast<float>());
  const KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  const double max2 = max_distance * max_distance;
  for (size_t i = 0; i < p.target_samples.size(); i += stride) {
    const uint32_t s = p.target_samples[i];
    const V3& n = p.target_normals[s];
    if (n.squaredNorm() == 0) continue;
    const Vec3 query = p.target_x[s].cast<float>();
    uint32_t v = 0;
    float d2 = 0;
    if (tree.knnSearch(query.data(), 1, &v, &d2) != 1 || double(d2) > max2) continue;
    if (p.source_boundary_vertex[v] || normals[v].dot(n) < min_cos) continue;
    out.push_back({v, p.target_x[s], n});
  }
}

}  // namespace

Correspondences FindCorrespondences(const Problem& p, const std::vector<V3>& deformed,
                                    const std::vector<V3>& deformed_normals, double max_distance,
                                    double min_normal_cos, int stride) {
  Correspondences c;
  const size_t step = size_t(std::max(stride, 1));
  c.s2t.reserve(p.source_samples.size() / step + 1);
  c.t2s.reserve(p.target_samples.size() / step + 1);
  SourceToTarget(p, deformed, deformed_normals, max_distance, min_normal_cos, step, c.s2t);
  TargetToSource(p, deformed, deformed_normals, max_distance, min_normal_cos, step, c.t2s);
  return c;
}

}  // namespace edmc::ed_internal
