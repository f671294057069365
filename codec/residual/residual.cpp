#include "codec/residual/residual.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "codec/core/parallel.h"
#include "codec/geometry/topology.h"

namespace edmc {

ResidualTopology BuildResidualTopology(const Mesh& reference) {
  ResidualTopology t;
  const size_t n = reference.vertex_count();
  t.rep = WeldCoincidentVertices(reference);
  t.slot.assign(n, UINT32_MAX);
  for (uint32_t v = 0; v < n; ++v)
    if (t.rep[v] == v) t.slot[v] = uint32_t(t.order.size()), t.order.push_back(v);
  for (uint32_t v = 0; v < n; ++v) t.slot[v] = t.slot[t.rep[v]];
  // Edges between representatives, each listed under its later end.
  std::vector<std::pair<uint32_t, uint32_t>> edges;  // (later slot, earlier slot)
  edges.reserve(reference.faces.size() * 3);
  for (const Face& f : reference.faces)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t.slot[f[size_t(k)]], b = t.slot[f[size_t((k + 1) % 3)]];
      if (a != b) edges.emplace_back(std::max(a, b), std::min(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  t.earlier_start.assign(t.order.size() + 1, 0);
  for (const auto& e : edges) ++t.earlier_start[e.first + 1];
  for (size_t i = 0; i < t.order.size(); ++i) t.earlier_start[i + 1] += t.earlier_start[i];
  t.earlier.reserve(edges.size());
  for (const auto& e : edges) t.earlier.push_back(e.second);
  return t;
}

std::vector<Vec3> WeldedNormals(const Mesh& frame, const ResidualTopology& topo) {
  std::vector<Vec3> sum(topo.order.size(), Vec3::Zero());
  for (const Face& f : frame.faces) {
    const Vec3& a = frame.positions[f[0]];
    const Vec3 n = (frame.positions[f[1]] - a).cross(frame.positions[f[2]] - a);  // area weight
    for (uint32_t v : f) sum[topo.slot[v]] += n;
  }
  for (Vec3& n : sum) {
    const float len = n.norm();
    n = len > 0 ? Vec3(n / len) : Vec3::Zero();
  }
  return sum;  // per representative; ApplyResiduals maps vertices to them
}

namespace {

// The interpolated vertex normal of `source` at a hit.
Vec3 SurfaceNormalAt(const SurfaceIndex& source, const ClosestHit& hit) {
  const Face& f = source.mesh->faces[hit.face];
  Vec3 m = Vec3::Zero();
  for (int k = 0; k < 3; ++k) m += hit.barycentric[k] * source.normals[f[size_t(k)]];
  const float len = m.norm();
  return len > 0 ? Vec3(m / len) : Vec3::Zero();
}

// How far along n (from x) the source surface lies: where the normal line meets the tangent plane
// at the closest point, refined once from the point reached. Lands on the surface, not just
// nearer to it, when the vertex has slid sideways. nullopt when the surface there is not the one
// this vertex belongs to (too far, facing away).
std::optional<double> DistanceAlongNormal(const Vec3& x, const Vec3& n, const SurfaceIndex& source,
                                          const ResidualOptions& o) {
  double r = 0;
  for (int it = 0; it < 2; ++it) {
    const Vec3 at = x + float(r) * n;
    const ClosestHit hit = source.Closest(at);
    if (!hit.found() || (o.max_distance > 0 && hit.distance > o.max_distance)) return std::nullopt;
    const Vec3 m = SurfaceNormalAt(source, hit);
    const double facing = double(m.dot(n));
    if (facing < double(o.min_normal_cos)) return it == 0 ? std::nullopt : std::optional<double>(r);
    r += double((hit.point - at).dot(m)) / facing;
    if (o.max_distance > 0 && std::fabs(r) > double(o.max_distance)) return std::nullopt;
  }
  return r;
}

}  // namespace

std::vector<int32_t> ComputeResiduals(const Mesh& predicted, const std::vector<Vec3>& normals,
                                      const SurfaceIndex& source, const ResidualTopology& topo,
                                      const ResidualOptions& o) {
  std::vector<int32_t> q(topo.order.size(), 0);
  const double inv_step = 1.0 / double(o.step);
  ForEachChunk(q.size(), 2048, [&](size_t, size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      if (normals[i].squaredNorm() == 0) continue;
      const std::optional<double> r = DistanceAlongNormal(predicted.positions[topo.order[i]], normals[i], source, o);
      if (!r) continue;
      const double m = std::floor(std::fabs(*r) * inv_step + double(o.rounding));
      q[i] = int32_t(std::copysign(std::min(m, double(kMaxResidualSteps)), *r));
    }
  });
  return q;
}

void ApplyResiduals(Mesh* frame, const std::vector<Vec3>& normals, const std::vector<int32_t>& q, float step,
                    const ResidualTopology& topo) {
  for (size_t v = 0; v < frame->positions.size(); ++v) {
    const uint32_t s = topo.slot[v];
    if (q[s] != 0) frame->positions[v] += (float(q[s]) * step) * normals[s];
  }
}

}  // namespace edmc
