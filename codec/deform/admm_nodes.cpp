// The key-node optimiser (admm_nodes.h; method.md 5).
#include "codec/deform/admm_nodes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "codec/core/parallel.h"
#include "codec/deform/gof_model.h"
#include "codec/deform/uniform_nodes.h"
#include "codec/geometry/point_index.h"
#include "codec/geometry/rotation.h"
#include "codec/geometry/topology.h"

namespace edmc {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPointWeight = 0.1;  // as the extractor's point-to-point term, relative to plane

// One iteration's view of the data term: per reference vertex, the target q = c - u (the
// correspondence on the key frame shifted by the dual) and its surface normal.
struct DataTerm {
  std::vector<Vec3> deformed, target, normal;
  std::vector<uint8_t> used;
  double Energy(size_t v, const Vec3& x) const {
    const Vec3 r = x - target[v];
    const double plane = double(r.dot(normal[v]));
    return plane * plane + kPointWeight * double(r.squaredNorm());
  }
  Vec3 Gradient(size_t v, const Vec3& x) const {
    const Vec3 r = x - target[v];
    return 2 * r.dot(normal[v]) * normal[v] + float(2 * kPointWeight) * r;
  }
};

// Correspondences of the deformed reference on the key frame, rejected when far or facing away.
DataTerm FindData(const Mesh& reference, const std::vector<Vec3>& deformed, const SurfaceIndex& key,
                  const std::vector<Vec3>& dual, float max_distance) {
  DataTerm d;
  d.deformed = deformed;
  d.target.resize(deformed.size());
  d.normal.resize(deformed.size());
  d.used.assign(deformed.size(), 0);
  Mesh moved;
  moved.faces = reference.faces;
  moved.positions = deformed;
  const std::vector<Vec3> own_normals = VertexNormals(moved);
  ForEachChunk(deformed.size(), 2048, [&](size_t, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) {
      const ClosestHit hit = key.Closest(deformed[v]);
      if (!hit.found() || hit.distance > max_distance) continue;
      const Face& f = key.mesh->faces[hit.face];
      Vec3 m = Vec3::Zero();
      for (int k = 0; k < 3; ++k) m += hit.barycentric[k] * key.normals[f[size_t(k)]];
      if (m.norm() == 0 || m.normalized().dot(own_normals[v]) < 0.5f) continue;
      d.normal[v] = m.normalized();
      d.target[v] = hit.point - dual[v];
      d.used[v] = 1;
    }
  });
  return d;
}

double DataRms(const DataTerm& d) {
  double sum = 0;
  size_t n = 0;
  for (size_t v = 0; v < d.deformed.size(); ++v)
    if (d.used[v]) sum += double((d.deformed[v] - d.target[v]).squaredNorm()), ++n;
  return n ? std::sqrt(sum / double(n)) : 0;
}

// The reduced GT of Algorithm 2: what removing node j costs, from the cached deformation. A
// vertex that only j moves would be left unbound: such a node cannot go (infinite cost).
std::vector<double> RemovalCosts(const Mesh& reference, const GofModel& model, const std::vector<NodeTransform>& p,
                                 const DataTerm& d) {
  const std::vector<std::vector<uint32_t>> regions = ControlRegions(model.binding, model.node_vertices.size());
  const std::vector<Eigen::Matrix3f> rotations = NodeRotations(p);
  const size_t q = size_t(model.binding.q);
  std::vector<double> cost(regions.size(), 0.0);
  ForEachChunk(regions.size(), 16, [&](size_t, size_t begin, size_t end) {
    for (size_t j = begin; j < end; ++j) {
      const Vec3 g = reference.positions[model.node_vertices[j]];
      double c = 0;
      for (uint32_t v : regions[j]) {
        float w = 0;
        for (size_t k = 0; k < q; ++k)
          if (model.binding.node[v * q + k] == j) w += model.binding.weight[v * q + k];
        if (w >= 1.0f - 1e-4f) {
          c = std::numeric_limits<double>::infinity();
          break;
        }
        if (!d.used[v]) continue;
        const Vec3 without = WithoutNode(d.deformed[v], reference.positions[v], w, g, rotations[j], p[j].translation);
        c += d.Energy(v, without) - d.Energy(v, d.deformed[v]);
      }
      cost[j] = c;
    }
  });
  return cost;
}

// The cheapest nodes with disjoint control regions, at most `count`, none above `lambda` (> 0).
std::vector<uint32_t> ChooseRemovals(const GofModel& model, const std::vector<double>& cost, size_t count,
                                     double lambda, size_t vertex_count) {
  std::vector<uint32_t> order(cost.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return cost[a] < cost[b]; });
  const std::vector<std::vector<uint32_t>> regions = ControlRegions(model.binding, model.node_vertices.size());
  std::vector<uint8_t> taken(vertex_count, 0);
  std::vector<uint32_t> out;
  for (uint32_t j : order) {
    if (out.size() == count || !std::isfinite(cost[j]) || (lambda > 0 && cost[j] > lambda)) break;
    bool free = true;
    for (uint32_t v : regions[j]) free = free && !taken[v];
    if (!free) continue;  // its cost was measured with the neighbour present: not additive
    for (uint32_t v : regions[j]) taken[v] = 1;
    out.push_back(j);
  }
  return out;
}

// Relocation: each node moves down the gradient of the data cost over its region (d x'_v / d g_j
// = w_vj (I - R_j)), the largest move `step` scene units, then snaps to the nearest reference
// vertex that is not a node yet.
std::vector<uint32_t> Relocate(const Mesh& reference, const GofModel& model, const std::vector<NodeTransform>& p,
                               const DataTerm& d, float step, const PointIndex& vertices) {
  const std::vector<std::vector<uint32_t>> regions = ControlRegions(model.binding, model.node_vertices.size());
  const std::vector<Eigen::Matrix3f> rotations = NodeRotations(p);
  const size_t n = model.node_vertices.size(), q = size_t(model.binding.q);
  std::vector<Vec3> grad(n, Vec3::Zero());
  ForEachChunk(n, 16, [&](size_t, size_t begin, size_t end) {
    for (size_t j = begin; j < end; ++j) {
      const Eigen::Matrix3f a = Eigen::Matrix3f::Identity() - rotations[j];
      for (uint32_t v : regions[j]) {
        if (!d.used[v]) continue;
        float w = 0;
        for (size_t k = 0; k < q; ++k)
          if (model.binding.node[v * q + k] == j) w += model.binding.weight[v * q + k];
        grad[j] += w * (a.transpose() * d.Gradient(v, d.deformed[v]));
      }
    }
  });
  float largest = 0;
  for (const Vec3& g : grad) largest = std::max(largest, g.norm());
  std::vector<uint32_t> nodes = model.node_vertices;
  if (!(largest > 0)) return nodes;
  std::vector<uint8_t> is_node(reference.vertex_count(), 0);
  for (uint32_t v : nodes) is_node[v] = 1;
  for (size_t j = 0; j < n; ++j) {  // in node order: a snap never lands on another node
    const Vec3 moved = reference.positions[nodes[j]] - (step / largest) * grad[j];
    const uint32_t v = vertices.Nearest(moved);
    if (v == UINT32_MAX || is_node[v]) continue;
    is_node[nodes[j]] = 0;
    is_node[v] = 1;
    nodes[j] = v;
  }
  return nodes;
}

struct Step {  // a P-step and what follows from it
  GofModel model;
  std::vector<NodeTransform> p;
  DataTerm data;
  std::vector<double> cost;
};

}  // namespace

Vec3 WithoutNode(const Vec3& deformed, const Vec3& rest, float w, const Vec3& node, const Eigen::Matrix3f& rotation,
                 const Vec3& translation) {
  return (deformed - w * (rotation * (rest - node) + node + translation)) / (1 - w);
}

Expected<AdmmResult> OptimiseKeyNodes(const Mesh& reference, const SurfaceIndex& key, const AdmmOptions& o,
                                      const AdmmProgress& progress) {
  const auto t0 = Clock::now();
  if (o.target_nodes < 4) return UsageError("key-node optimiser: target below 4 nodes");
  const size_t vertices = reference.vertex_count();
  const int start = o.start_nodes > 0 ? o.start_nodes : std::max(4 * o.target_nodes, 600);
  std::vector<uint32_t> nodes = SampleUniformNodes(reference, std::min<int>(start, int(std::max<size_t>(vertices / 8, 4))));
  if (nodes.size() <= size_t(o.target_nodes)) {  // nothing to remove: the uniform layout is the answer
    AdmmResult r;
    r.nodes = nodes;
    r.removal_cost.assign(nodes.size(), 0.0);
    r.stopped_by = "target count";
    return r;
  }
  const float max_distance = 0.05f * BoundingBox(reference).diagonal();
  double spacing = std::sqrt(SurfaceArea(reference) / double(nodes.size()));
  std::vector<Vec3> dual(vertices, Vec3::Zero());
  const float dual_bound = float(3 * std::sqrt(SurfaceArea(reference) / double(std::max<size_t>(vertices, 1))));
  std::vector<uint32_t> referenced;
  const std::vector<bool> used = ReferencedVertices(reference);
  std::vector<Vec3> candidates;  // vertices a node may snap to, and their ids
  for (uint32_t v = 0; v < vertices; ++v)
    if (used[v]) referenced.push_back(v), candidates.push_back(reference.positions[v]);
  const PointIndex snap(candidates);
  std::vector<NodeTransform> warm;
  AdmmResult result;
  // Before the first (longest) solve: the dense start's size, and a chance to cancel.
  if (progress && !progress(-1, int(nodes.size()), 0.0)) return Cancelled();
  for (int it = 0;; ++it) {
    const auto ti = Clock::now();
    Step s;
    s.model = BuildGofModel(reference, nodes, o.binding_q, /*with_graph=*/true);
    EDMC_ASSIGN_OR_RETURN(DeformationSolver solver,
                          DeformationSolver::Create(reference, s.model.node_vertices, s.model.binding, s.model.graph,
                                                    it == 0 ? o.solver : o.warm_solver));
    EDMC_ASSIGN_OR_RETURN(SolveResult solved, solver.Solve(reference, key, warm, o.cancel, &dual));  // 1. P-step
    s.p = std::move(solved.transforms);
    s.data = FindData(reference, ApplyDeformation(reference.positions, s.model.node_vertices, s.model.binding, s.p),
                      key, dual, max_distance);
    s.cost = RemovalCosts(reference, s.model, s.p, s.data);  // 2. candidates, in parallel
    AdmmIteration trace{int(nodes.size()), DataRms(s.data), *std::min_element(s.cost.begin(), s.cost.end()), 0, 0};
    const bool at_target = nodes.size() <= size_t(o.target_nodes);
    const bool priced_out = o.lambda > 0 && trace.cheapest > o.lambda;
    const bool distorted = o.max_distortion > 0 && trace.data_rms > o.max_distortion;
    if (at_target || priced_out || distorted || it + 1 >= o.max_iterations) {
      result.nodes = s.model.node_vertices;
      result.removal_cost = s.cost;
      result.stopped_by = at_target ? "target count" : priced_out ? "lambda" : distorted ? "distortion" : "iterations";
      trace.seconds = std::chrono::duration<double>(Clock::now() - ti).count();
      result.trace.push_back(trace);
      break;
    }
    const size_t room = nodes.size() - size_t(o.target_nodes);
    const size_t batch = std::min(room, std::max<size_t>(1, size_t(o.removal_fraction * double(nodes.size()))));
    const std::vector<uint32_t> removed = ChooseRemovals(s.model, s.cost, batch, o.lambda, vertices);
    trace.removed = int(removed.size());
    // 3. relocation of every node (the removed ones are dropped after), 4. dual update.
    std::vector<uint32_t> moved = Relocate(reference, s.model, s.p, s.data, float(o.relocation_step * spacing), snap);
    std::vector<uint8_t> drop(nodes.size(), 0);
    for (uint32_t j : removed) drop[j] = 1;
    std::vector<std::pair<uint32_t, NodeTransform>> kept;  // (vertex, warm start), sorted by vertex
    for (size_t j = 0; j < nodes.size(); ++j)
      if (!drop[j]) kept.emplace_back(moved[j], s.p[j]);
    std::sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    nodes.clear();
    warm.clear();
    for (const auto& [v, t] : kept) nodes.push_back(v), warm.push_back(t);
    for (size_t v = 0; v < vertices; ++v) {
      if (!s.data.used[v]) continue;
      Vec3 u = dual[v] + 0.5f * (s.data.deformed[v] - (s.data.target[v] + dual[v]));
      if (u.norm() > dual_bound) u *= dual_bound / u.norm();  // the constraint is infeasible: keep u bounded
      dual[v] = u;
    }
    spacing = std::sqrt(SurfaceArea(reference) / double(nodes.size()));
    trace.seconds = std::chrono::duration<double>(Clock::now() - ti).count();
    result.trace.push_back(trace);
    if (progress && !progress(it, int(nodes.size()), trace.data_rms)) return Cancelled();
    if (removed.empty()) {  // every candidate is priced out or unbound
      result.nodes = nodes;
      result.removal_cost.assign(nodes.size(), 0.0);
      result.stopped_by = "lambda";
      break;
    }
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace edmc
