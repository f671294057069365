// Correspondences of the extractor D (method.md section 4, non-rigid ICP data term):
// source-to-target closest points on the target surface, target-to-source nearest deformed
// source vertices. The closest surface point of a deformed source vertex is searched on the faces
// around its nearest target vertex (a k-d tree built once per target, then an exact
// point-triangle projection on that one-ring): for a point near a reasonably meshed surface this
// is where the closest point lies, and it costs a third of an exact BVH query (measured on
// dancer: docs/results.md, "Solver speed"). The target-to-source tree is over the deformed
// source, so it is rebuilt for every search. Both searches run over fixed chunks of samples in
// parallel and keep the sample order, so the pairs are the same for any thread count.
// Pairs are rejected when too far apart, when the normals disagree by more than the set angle,
// or when they land on an open boundary (a hole's rim is not where the surface is).
#include <algorithm>
#include <cmath>

#include "codec/core/parallel.h"
#include "codec/deform/solver_internal.h"
#include "codec/geometry/bvh.h"

namespace edmc::ed_internal {
namespace {

// Interpolated target normal at a hit; the face normal when the vertex normals cancel.
V3 TargetNormalAt(const Problem& p, const ClosestHit& hit) {
  const Face& f = p.target->mesh->faces[hit.face];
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
  return p.target->boundary.IsEdge(p.target->rep[a], p.target->rep[b]);
}

// A closest point on a boundary edge or boundary vertex of the target.
bool OnTargetBoundary(const Problem& p, const ClosestHit& hit) {
  constexpr float kEps = 1e-5f;
  const Face& f = p.target->mesh->faces[hit.face];
  int zeros = 0, inside = -1;
  for (int k = 0; k < 3; ++k) {
    if (hit.barycentric[k] <= kEps) ++zeros; else inside = k;
  }
  if (zeros == 0) return false;
  if (zeros >= 2) return p.target->boundary.on_boundary[f[size_t(inside)]] != 0;
  for (int k = 0; k < 3; ++k)
    if (hit.barycentric[k] <= kEps) return IsBoundaryEdge(p, f[size_t((k + 1) % 3)], f[size_t((k + 2) % 3)]);
  return false;
}

// Pairs found by chunk, concatenated in chunk order (the order of a sequential loop).
template <typename Fn>
void CollectPairs(size_t samples, size_t stride, std::vector<Pair>& out, const Fn& find) {
  const size_t n = (samples + stride - 1) / stride;  // every stride-th sample
  std::vector<std::vector<Pair>> parts(ChunkCount(n, kPairGrain));
  ForEachChunk(n, kPairGrain, [&](size_t c, size_t begin, size_t end) {
    parts[c].reserve(end - begin);
    for (size_t i = begin; i < end; ++i) find(i * stride, parts[c]);
  });
  for (const std::vector<Pair>& part : parts) out.insert(out.end(), part.begin(), part.end());
}

void SourceToTarget(const Problem& p, const std::vector<V3>& deformed, const std::vector<V3>& normals,
                    double max_distance, double min_cos, size_t stride, std::vector<Pair>& out) {
  const float max_world = float(max_distance * p.scale);
  CollectPairs(p.source_samples.size(), stride, out, [&](size_t i, std::vector<Pair>& part) {
    const uint32_t v = p.source_samples[i];
    if (normals[v].squaredNorm() == 0) return;  // isolated vertex: no surface to compare
    const Vec3 query = p.centre + (p.scale * deformed[v]).cast<float>();
    float d2 = 0;
    const uint32_t near = p.target->NearestVertex(query, &d2);
    if (near == UINT32_MAX || d2 > 4 * max_world * max_world) return;  // the surface is nearer than its vertices
    const ClosestHit hit = p.target->ClosestAround(near, query);
    if (!hit.found() || hit.distance > max_world || OnTargetBoundary(p, hit)) return;
    const V3 n = TargetNormalAt(p, hit);
    if (n.dot(normals[v]) < min_cos) return;
    const Vec3 point = p.offsets ? Vec3(hit.point - (*p.offsets)[v]) : hit.point;
    part.push_back({v, (point - p.centre).cast<double>() / p.scale, n});
  });
}

void TargetToSource(const Problem& p, const std::vector<V3>& deformed, const std::vector<V3>& normals,
                    double max_distance, double min_cos, size_t stride, std::vector<Pair>& out) {
  if (p.target_samples.empty()) return;
  // Over the vertices with a surface around them: a reconstruction's ghosts (in no face since its
  // faces were deleted, method.md 7) have a zero normal and take no part in the data terms.
  std::vector<Vec3> cloud;
  std::vector<uint32_t> ids;
  cloud.reserve(deformed.size());
  ids.reserve(deformed.size());
  for (uint32_t v = 0; v < deformed.size(); ++v)
    if (normals[v].squaredNorm() > 0) ids.push_back(v), cloud.push_back(deformed[v].cast<float>());
  const PointIndex tree(std::move(cloud));  // floats find the nearest vertex; residuals use double
  const double max2 = max_distance * max_distance;
  CollectPairs(p.target_samples.size(), stride, out, [&](size_t i, std::vector<Pair>& part) {
    const uint32_t s = p.target_samples[i];
    const V3& n = p.target_normals[s];
    if (n.squaredNorm() == 0) return;
    float d2 = 0;
    const uint32_t k = tree.Nearest(p.target_x[s].cast<float>(), &d2);
    if (k == UINT32_MAX || double(d2) > max2) return;
    const uint32_t v = ids[k];
    if (p.gof->boundary_vertex[v] || normals[v].dot(n) < min_cos) return;
    part.push_back({v, p.target_x[s], n});
  });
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
