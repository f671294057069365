#include "codec/residual/residual.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "codec/core/parallel.h"
#include "codec/geometry/topology.h"

namespace edmc {

namespace {

// Order, slots and coded-earlier neighbour lists from `rep`. Each face edge is listed under its
// later end (bucketed, then sorted and deduplicated per bucket): the same lists as one global
// sort of (later, earlier) pairs, in linear time plus small sorts, which matters because the
// decoder redoes this whenever a reconstruction gains or loses faces.
ResidualTopology TopologyFromReps(const Mesh& reference, std::vector<uint32_t> rep) {
  ResidualTopology t;
  const size_t n = reference.vertex_count();
  t.rep = std::move(rep);
  t.slot.assign(n, UINT32_MAX);
  for (uint32_t v = 0; v < n; ++v)
    if (t.rep[v] == v) t.slot[v] = uint32_t(t.order.size()), t.order.push_back(v);
  for (uint32_t v = 0; v < n; ++v) t.slot[v] = t.slot[t.rep[v]];
  const size_t m = t.order.size();
  auto for_each_edge = [&](auto&& fn) {
    for (const Face& f : reference.faces)
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = t.slot[f[size_t(k)]], b = t.slot[f[size_t((k + 1) % 3)]];
        if (a != b) fn(std::max(a, b), std::min(a, b));
      }
  };
  std::vector<uint32_t> start(m + 1, 0);
  for_each_edge([&](uint32_t later, uint32_t) { ++start[later + 1]; });
  for (size_t i = 0; i < m; ++i) start[i + 1] += start[i];
  std::vector<uint32_t> bucket(start[m]), fill(start.begin(), start.end() - 1);
  for_each_edge([&](uint32_t later, uint32_t earlier) { bucket[fill[later]++] = earlier; });
  t.earlier_start.assign(m + 1, 0);
  t.earlier.reserve(bucket.size() / 2);
  for (size_t i = 0; i < m; ++i) {
    uint32_t* first = bucket.data() + start[i];
    uint32_t* last = bucket.data() + start[i + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    t.earlier.insert(t.earlier.end(), first, last);
    t.earlier_start[i + 1] = uint32_t(t.earlier.size());
  }
  return t;
}

}  // namespace

ResidualTopology BuildResidualTopology(const Mesh& reference) {
  return TopologyFromReps(reference, WeldCoincidentVertices(reference));
}

ResidualTopology UpdateResidualTopology(const ResidualTopology& previous, const Mesh& reference) {
  std::vector<uint32_t> rep(reference.vertex_count());
  for (uint32_t v = 0; v < rep.size(); ++v) rep[v] = v < previous.rep.size() ? previous.rep[v] : v;
  return TopologyFromReps(reference, std::move(rep));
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

}  // namespace

std::optional<double> DistanceAlongNormal(const Vec3& x, const Vec3& n, const SurfaceIndex& source,
                                          const ResidualOptions& o) {
  double r = 0;
  for (int it = 0; it < o.iterations; ++it) {
    const Vec3 at = x + float(r) * n;
    const ClosestHit hit = source.Closest(at);
    if (!hit.found() || (o.max_distance > 0 && hit.distance > o.max_distance)) return it == 0 ? std::nullopt : std::optional<double>(r);
    const Vec3 m = SurfaceNormalAt(source, hit);
    const double facing = double(m.dot(n));
    if (facing >= double(o.min_normal_cos)) {
      r += double((hit.point - at).dot(m)) / facing;  // onto the tangent plane along n
    } else if (o.oblique && facing > 0) {
      // A surface tilted past the bound (a turned hand): the plane intersection runs off, but
      // the closest point's offset along n still brings the vertex nearer (measured on dancer's
      // late P-frames: decoded-to-source 3.45e-4 -> 2.99e-4 of the diagonal for a perfect normal
      // residual). A surface facing away (facing <= 0) is another sheet: left alone.
      r += double((hit.point - at).dot(n));
    } else {
      return it == 0 ? std::nullopt : std::optional<double>(r);
    }
    if (o.max_distance > 0 && std::fabs(r) > double(o.max_distance)) return std::nullopt;
  }
  return r;
}

int32_t QuantiseResidual(double r, double inv_step, float rounding) {
  const double m = std::floor(std::fabs(r) * inv_step + double(rounding));
  return int32_t(std::copysign(std::min(m, double(kMaxResidualSteps)), r));
}

std::vector<int32_t> ComputeResiduals(const Mesh& predicted, const std::vector<Vec3>& normals,
                                      const SurfaceIndex& source, const ResidualTopology& topo,
                                      const ResidualOptions& o) {
  std::vector<int32_t> q(topo.order.size(), 0);
  const double inv_step = 1.0 / double(o.step);
  ForEachChunk(q.size(), 2048, [&](size_t, size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      if (normals[i].squaredNorm() == 0) continue;
      const std::optional<double> r = DistanceAlongNormal(predicted.positions[topo.order[i]], normals[i], source, o);
      if (r) q[i] = QuantiseResidual(*r, inv_step, o.rounding);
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
