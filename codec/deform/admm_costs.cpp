// The data term and the removal costs of the key-node optimiser (admm_internal.h; method.md 5,
// the paper's Algorithms 1 and 2).
#include <algorithm>
#include <cmath>
#include <limits>

#include "codec/core/parallel.h"
#include "codec/deform/admm_internal.h"
#include "codec/deform/admm_nodes.h"
#include "codec/geometry/point_index.h"

namespace edmc::admm_internal {

std::vector<float> VertexWeights(const Mesh& mesh, bool area_weighted) {
  const size_t n = mesh.vertex_count();
  if (!area_weighted) return std::vector<float>(n, 1.0f);
  std::vector<double> area(n, 0.0);
  std::vector<uint8_t> referenced(n, 0);
  for (const Face& f : mesh.faces) {
    if (f[0] >= n || f[1] >= n || f[2] >= n) continue;
    const Vec3 e1 = mesh.positions[f[1]] - mesh.positions[f[0]], e2 = mesh.positions[f[2]] - mesh.positions[f[0]];
    const double third = 0.5 * double(e1.cross(e2).norm()) / 3.0;
    for (uint32_t v : f) area[v] += third, referenced[v] = 1;
  }
  size_t count = 0;
  double total = 0;
  for (size_t v = 0; v < n; ++v) count += referenced[v], total += area[v];
  std::vector<float> w(n, 0.0f);
  const double mean = count && total > 0 ? total / double(count) : 1.0;
  for (size_t v = 0; v < n; ++v) w[v] = float(area[v] / mean);
  return w;
}

namespace {

// Key-frame vertex k pairs with its nearest deformed reference vertex; the pair's plane and point
// energy becomes a quadratic form of that vertex's position: with r = x - q, n the key's normal,
// (n.r)^2 + k |r|^2 = x^T (n n^T + k I) x - 2 x.(n n^T + k I) q + q^T (n n^T + k I) q.
std::vector<Quadratic> ReversePairs(const Mesh& reference, const std::vector<Vec3>& deformed, const SurfaceIndex& key,
                                    float max_distance, double reverse_weight) {
  std::vector<Quadratic> out(deformed.size());
  const PointIndex tree(deformed);
  const std::vector<float> key_weight = VertexWeights(*key.mesh, true);
  const std::vector<bool> referenced = [&] {
    std::vector<bool> r(reference.vertex_count(), false);
    for (const Face& f : reference.faces)
      for (uint32_t v : f) r[v] = true;
    return r;
  }();
  // Sequential: pairs add into shared vertices, and a fixed order keeps the sums deterministic.
  for (uint32_t k = 0; k < key.mesh->vertex_count(); ++k) {
    const Vec3& n = key.normals[k];
    if (n.squaredNorm() == 0 || key_weight[k] == 0) continue;
    float d2 = 0;
    const uint32_t v = tree.Nearest(key.mesh->positions[k], &d2);
    if (v == UINT32_MAX || !referenced[v] || d2 > max_distance * max_distance) continue;
    const Eigen::Matrix3f a =
        float(reverse_weight * key_weight[k]) * (n * n.transpose() + float(kPointWeight) * Eigen::Matrix3f::Identity());
    const Vec3& q = key.mesh->positions[k];
    out[v].a += a;
    out[v].b += a * q;
    out[v].c += q.dot(a * q);
  }
  return out;
}

}  // namespace

DataTerm FindData(const Mesh& reference, std::vector<Vec3> deformed, const SurfaceIndex& key, std::vector<float> weight,
                  float max_distance, double reverse_weight) {
  DataTerm d;
  const size_t n = deformed.size();
  d.target.resize(n);
  d.normal.resize(n);
  d.used.assign(n, 0);
  d.unmatched2.assign(n, 0.0f);
  d.weight = std::move(weight);
  Mesh moved;
  moved.faces = reference.faces;
  moved.positions = deformed;
  const std::vector<Vec3> own_normals = VertexNormals(moved);
  ForEachChunk(n, 2048, [&](size_t, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) {
      if (d.weight[v] == 0) continue;
      const ClosestHit hit = key.Closest(deformed[v]);
      d.unmatched2[v] = hit.found() ? hit.distance * hit.distance : max_distance * max_distance;
      if (!hit.found() || hit.distance > max_distance) continue;
      const Face& f = key.mesh->faces[hit.face];
      Vec3 m = Vec3::Zero();
      for (int k = 0; k < 3; ++k) m += hit.barycentric[k] * key.normals[f[size_t(k)]];
      if (m.norm() == 0 || m.normalized().dot(own_normals[v]) < 0.5f) continue;
      d.normal[v] = m.normalized();
      d.target[v] = hit.point;
      d.used[v] = 1;
    }
  });
  if (reverse_weight > 0) d.reverse = ReversePairs(reference, deformed, key, max_distance, reverse_weight);
  d.deformed = std::move(deformed);
  return d;
}

double RmsToSurface(const Mesh& mesh, const SurfaceIndex& to) {
  std::vector<uint8_t> in_face(mesh.vertex_count(), 0);
  for (const Face& f : mesh.faces)
    for (uint32_t v : f) in_face[v] = 1;
  std::vector<double> part(ChunkCount(mesh.vertex_count(), 2048), 0.0);
  std::vector<size_t> count(part.size(), 0);
  ForEachChunk(mesh.vertex_count(), 2048, [&](size_t chunk, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) {
      if (!in_face[v]) continue;
      const ClosestHit hit = to.Closest(mesh.positions[v]);
      if (hit.found()) part[chunk] += double(hit.distance) * double(hit.distance), ++count[chunk];
    }
  });
  double sum = 0;
  size_t n = 0;
  for (size_t k = 0; k < part.size(); ++k) sum += part[k], n += count[k];  // chunk order: deterministic
  return n ? std::sqrt(sum / double(n)) : 0;
}

namespace {
double SquaredDistance(const DataTerm& d, size_t v) {
  return d.used[v] ? double((d.deformed[v] - d.target[v]).squaredNorm()) : double(d.unmatched2[v]);
}
}  // namespace

double DataRms(const DataTerm& d) {
  double sum = 0, weight = 0;
  for (size_t v = 0; v < d.deformed.size(); ++v) sum += double(d.weight[v]) * SquaredDistance(d, v), weight += d.weight[v];
  return weight > 0 ? std::sqrt(sum / weight) : 0;
}

namespace {

// Node j's weight at vertex v (0 once j is out of v's binding).
float WeightOf(const Binding& b, uint32_t v, uint32_t j) {
  const size_t q = size_t(b.q);
  float w = 0;
  for (size_t k = 0; k < q; ++k)
    if (b.node[v * q + k] == j) w += b.weight[v * q + k];
  return w;
}

// Calls fn(v, x'_v without j) for every vertex of `region` (j's vertices, some perhaps no longer
// bound to it) that j still moves; false, and no more calls, at a vertex j alone would move.
template <typename Fn>
bool ForEachWithout(const Mesh& reference, const GofModel& model, const std::vector<NodeTransform>& p,
                    const std::vector<Eigen::Matrix3f>& rotations, const DataTerm& d, uint32_t j,
                    const std::vector<uint32_t>& region, const Fn& fn) {
  const Vec3 g = reference.positions[model.node_vertices[j]];
  for (uint32_t v : region) {
    const float w = WeightOf(model.binding, v, j);
    if (w == 0) continue;
    if (w >= 1.0f - 1e-4f) return false;  // v would be left unbound
    fn(v, WithoutNode(d.deformed[v], reference.positions[v], w, g, rotations[j], p[j].translation));
  }
  return true;
}

// What removing node j costs: the data energy its region gains.
double RemovalCost(const Mesh& reference, const GofModel& model, const std::vector<NodeTransform>& p,
                   const std::vector<Eigen::Matrix3f>& rotations, const DataTerm& d, uint32_t j,
                   const std::vector<uint32_t>& region) {
  double c = 0;
  const bool bound = ForEachWithout(reference, model, p, rotations, d, j, region, [&](uint32_t v, const Vec3& without) {
    c += d.Energy(v, without) - d.Energy(v, d.deformed[v]);
  });
  return bound ? c : std::numeric_limits<double>::infinity();
}

}  // namespace

std::vector<double> RemovalCosts(const Mesh& reference, const GofModel& model, const std::vector<NodeTransform>& p,
                                 const DataTerm& d) {
  const std::vector<std::vector<uint32_t>> regions = ControlRegions(model.binding, model.node_vertices.size());
  const std::vector<Eigen::Matrix3f> rotations = NodeRotations(p);
  std::vector<double> cost(regions.size(), 0.0);
  ForEachChunk(regions.size(), 16, [&](size_t, size_t begin, size_t end) {
    for (size_t j = begin; j < end; ++j) cost[j] = RemovalCost(reference, model, p, rotations, d, uint32_t(j), regions[j]);
  });
  return cost;
}

namespace {

// Takes node j out of the binding of its region (the other weights renormalised) and re-deforms
// those vertices; returns the nodes whose regions it touched.
std::vector<uint32_t> TakeOut(const Mesh& reference, GofModel& model, const std::vector<NodeTransform>& p,
                              const std::vector<Eigen::Matrix3f>& rotations, const std::vector<uint32_t>& region,
                              uint32_t j, DataTerm& d, std::vector<uint8_t>& touched) {
  Binding& b = model.binding;
  const size_t q = size_t(b.q);
  std::vector<uint32_t> neighbours;
  for (uint32_t v : region) {
    const float w = WeightOf(b, v, j);
    if (w == 0) continue;
    for (size_t k = size_t(v) * q; k < size_t(v + 1) * q; ++k) {
      if (b.node[k] == j) b.weight[k] = 0;
      else b.weight[k] /= (1 - w);
      if (b.weight[k] > 0 && !touched[b.node[k]]) touched[b.node[k]] = 1, neighbours.push_back(b.node[k]);
    }
    d.deformed[v] = DeformVertex(v, reference.positions, model.node_vertices, b, rotations, p);
  }
  for (uint32_t k : neighbours) touched[k] = 0;
  return neighbours;
}

// The change of the weighted squared distance sum (DataRms's numerator) if node j went.
double SquaredSumChange(const Mesh& reference, const GofModel& model, const std::vector<NodeTransform>& p,
                        const std::vector<Eigen::Matrix3f>& rotations, const DataTerm& d, uint32_t j,
                        const std::vector<uint32_t>& region) {
  double change = 0;
  ForEachWithout(reference, model, p, rotations, d, j, region, [&](uint32_t v, const Vec3& without) {
    if (d.used[v])
      change += double(d.weight[v]) * (double((without - d.target[v]).squaredNorm()) -
                                       double((d.deformed[v] - d.target[v]).squaredNorm()));
  });
  return change;
}

}  // namespace

Sweep SweepRemovals(const Mesh& reference, GofModel& model, const std::vector<NodeTransform>& p, DataTerm& d,
                    std::vector<double>& cost, size_t count, double lambda, double max_rms) {
  const std::vector<std::vector<uint32_t>> regions = ControlRegions(model.binding, model.node_vertices.size());
  const std::vector<Eigen::Matrix3f> rotations = NodeRotations(p);
  double sum = 0, weight = 0;  // DataRms's parts, kept current
  for (size_t v = 0; v < d.deformed.size(); ++v) sum += double(d.weight[v]) * SquaredDistance(d, v), weight += d.weight[v];
  std::vector<uint8_t> gone(cost.size(), 0), touched(cost.size(), 0);
  Sweep out;
  while (out.removed.size() < count) {
    uint32_t best = UINT32_MAX;
    for (uint32_t j = 0; j < cost.size(); ++j)
      if (!gone[j] && std::isfinite(cost[j]) && (best == UINT32_MAX || cost[j] < cost[best])) best = j;
    if (best == UINT32_MAX || (lambda > 0 && cost[best] > lambda)) {
      out.stop = best == UINT32_MAX ? Sweep::kUnbound : Sweep::kLambda;
      break;
    }
    if (max_rms > 0) {
      const double next = sum + SquaredSumChange(reference, model, p, rotations, d, best, regions[best]);
      if (weight > 0 && std::sqrt(std::max(next, 0.0) / weight) > max_rms) {
        out.stop = Sweep::kDistortion;
        break;
      }
    }
    gone[best] = 1;
    out.removed.push_back(best);
    for (uint32_t v : regions[best]) sum -= double(d.weight[v]) * SquaredDistance(d, v);
    const std::vector<uint32_t> neighbours = TakeOut(reference, model, p, rotations, regions[best], best, d, touched);
    for (uint32_t v : regions[best]) sum += double(d.weight[v]) * SquaredDistance(d, v);
    for (uint32_t k : neighbours) cost[k] = RemovalCost(reference, model, p, rotations, d, k, regions[k]);  // re-priced
  }
  for (uint32_t j : out.removed) cost[j] = std::numeric_limits<double>::infinity();
  return out;
}

}  // namespace edmc::admm_internal
