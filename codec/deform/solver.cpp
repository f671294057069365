// The extractor D: input checks, the problem in normalised coordinates, and the stiff-to-soft
// schedule of ICP rounds and Levenberg-Marquardt steps (method.md section 4).
#include "codec/deform/solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "codec/deform/solver_internal.h"
#include "codec/geometry/rotation.h"
#include "codec/geometry/topology.h"

namespace edmc {
namespace {

using namespace ed_internal;

Status CheckFinite(const Mesh& m, const char* what) {
  for (size_t i = 0; i < m.positions.size(); ++i)
    if (!m.positions[i].allFinite()) return BadInput(std::string(what) + ": vertex " + std::to_string(i) + " is not finite");
  for (size_t i = 0; i < m.faces.size(); ++i)
    for (uint32_t v : m.faces[i])
      if (v >= m.vertex_count())
        return BadInput(std::string(what) + ": face " + std::to_string(i) + " has vertex index " + std::to_string(v) +
                        " out of range");
  if (m.empty()) return BadInput(std::string(what) + ": mesh has no vertices or no faces");
  return Status::Ok();
}

Status CheckInputs(const Mesh& current, const std::vector<uint32_t>& nodes, const Binding& binding,
                   const NodeGraph& graph, const Mesh& target, const TriangleBvh& bvh, const SolverOptions& o) {
  EDMC_RETURN_IF_ERROR(CheckFinite(current, "solver: current frame"));
  EDMC_RETURN_IF_ERROR(CheckFinite(target, "solver: target frame"));
  EDMC_RETURN_IF_ERROR(ValidateDeformationInputs(current.vertex_count(), nodes, binding, nodes.size())
                           .WithContext("solver"));
  if (binding.q > kMaxQ) return BadInput("solver: binding q = " + std::to_string(binding.q) + " is above " + std::to_string(kMaxQ));
  if (graph.node_count() != nodes.size())
    return BadInput("solver: node graph has " + std::to_string(graph.node_count()) + " nodes, expected " +
                    std::to_string(nodes.size()));
  for (size_t a = 0; a < graph.node_count(); ++a)
    for (uint32_t b : graph.neighbours[a])
      if (b >= nodes.size()) return BadInput("solver: node graph: node " + std::to_string(a) + " links to missing node " + std::to_string(b));
  if (bvh.face_count() != target.face_count())
    return BadInput("solver: target BVH has " + std::to_string(bvh.face_count()) + " faces, target has " +
                    std::to_string(target.face_count()));
  if (o.reg_schedule.empty()) return UsageError("solver: reg_schedule is empty");
  for (double a : o.reg_schedule)
    if (!(a >= 0) || !std::isfinite(a)) return UsageError("solver: reg_schedule values must be finite and >= 0");
  if (o.icp_iterations < 1 || o.lm_iterations < 1) return UsageError("solver: icp_iterations and lm_iterations must be >= 1");
  if (!(o.max_distance_first > 0) || !(o.max_distance_last > 0) || !(o.min_distance_edges >= 0))
    return UsageError("solver: rejection distances must be positive");
  if (!(o.max_normal_angle_degrees > 0 && o.max_normal_angle_degrees <= 180))
    return UsageError("solver: max_normal_angle_degrees must be in (0, 180]");
  for (double w : {o.point_to_plane_weight, o.point_to_point_weight, o.target_to_source_weight, o.isometry_weight})
    if (!(w >= 0) || !std::isfinite(w)) return UsageError("solver: term weights must be finite and >= 0");
  if (!(o.point_to_plane_weight + o.point_to_point_weight > 0)) return UsageError("solver: no data term weight");
  if (!(o.initial_damping > 0) || !std::isfinite(o.initial_damping)) return UsageError("solver: initial_damping must be > 0");
  if (!o.initial.empty() && o.initial.size() != nodes.size())
    return UsageError("solver: " + std::to_string(o.initial.size()) + " initial transforms for " +
                      std::to_string(nodes.size()) + " nodes");
  for (const NodeTransform& t : o.initial)
    if (!t.rotation.allFinite() || !t.translation.allFinite()) return UsageError("solver: initial transform is not finite");
  return Status::Ok();
}

// Per-vertex flags for open-boundary vertices, and each vertex's boundary-edge neighbours. Edges
// are compared on welded vertices: a texture seam (duplicated vertices) is not a boundary.
void FindBoundary(const Mesh& m, std::vector<uint8_t>* vertex_flag, std::vector<std::vector<uint32_t>>* edges) {
  const std::vector<uint32_t> rep = WeldCoincidentVertices(m);
  std::vector<std::pair<uint32_t, uint32_t>> all;
  all.reserve(m.faces.size() * 3);
  for (const Face& f : m.faces)
    for (int k = 0; k < 3; ++k) all.emplace_back(std::minmax(rep[f[size_t(k)]], rep[f[size_t((k + 1) % 3)]]));
  std::sort(all.begin(), all.end());
  vertex_flag->assign(m.vertex_count(), 0);
  if (edges) edges->assign(m.vertex_count(), {});
  for (size_t i = 0; i < all.size();) {
    size_t j = i;
    while (j < all.size() && all[j] == all[i]) ++j;
    if (j - i == 1 && all[i].first != all[i].second) {  // used by exactly one face
      (*vertex_flag)[all[i].first] = (*vertex_flag)[all[i].second] = 1;
      if (edges) {
        (*edges)[all[i].first].push_back(all[i].second);
        (*edges)[all[i].second].push_back(all[i].first);
      }
    }
    i = j;
  }
  // Copies of a welded vertex share its flags and (welded) boundary neighbours.
  for (size_t v = 0; v < rep.size(); ++v) {
    if (rep[v] == v) continue;
    (*vertex_flag)[v] = (*vertex_flag)[rep[v]];
    if (edges) (*edges)[v] = (*edges)[rep[v]];
  }
}

std::vector<uint32_t> Subsample(size_t count, int max_samples) {
  std::vector<uint32_t> out;
  if (max_samples <= 0 || count <= size_t(max_samples)) {
    for (uint32_t i = 0; i < count; ++i) out.push_back(i);
    return out;
  }
  const double step = double(count) / double(max_samples);
  for (int k = 0; k < max_samples; ++k) out.push_back(uint32_t(double(k) * step));
  return out;
}

Problem BuildProblem(const Mesh& current, const std::vector<uint32_t>& nodes, const Binding& binding,
                     const NodeGraph& graph, const Mesh& target, const TriangleBvh& bvh, const SolverOptions& o) {
  Problem p;
  const Aabb box = BoundingBox(current);
  p.centre = box.center();
  p.scale = double(box.diagonal());
  auto normalise = [&](const Vec3& v) { return V3((v - p.centre).cast<double>() / p.scale); };
  for (const Vec3& v : current.positions) p.x.push_back(normalise(v));
  for (const Vec3& n : VertexNormals(current)) p.normals.push_back(n.cast<double>());
  for (uint32_t v : nodes) p.g.push_back(p.x[v]);
  p.binding = &binding;
  p.q = binding.q;
  for (uint32_t a = 0; a < graph.node_count(); ++a)
    for (uint32_t b : graph.neighbours[a])
      if (a < b) p.edges.emplace_back(a, b), p.rest_length.push_back((p.g[a] - p.g[b]).norm());
  double edge_sum = 0;
  for (const Face& f : current.faces)
    for (int k = 0; k < 3; ++k) edge_sum += (p.x[f[size_t(k)]] - p.x[f[size_t((k + 1) % 3)]]).norm();
  p.mean_edge = edge_sum / double(3 * current.faces.size());
  FindBoundary(current, &p.source_boundary_vertex, nullptr);

  p.target = &target;
  p.bvh = &bvh;
  for (const Vec3& v : target.positions) p.target_x.push_back(normalise(v));
  for (const Vec3& n : VertexNormals(target)) p.target_normals.push_back(n.cast<double>());
  FindBoundary(target, &p.target_boundary_vertex, &p.target_boundary_edges);
  p.target_rep = WeldCoincidentVertices(target);
  p.source_samples = Subsample(current.vertex_count(), o.max_source_samples);
  p.target_samples = Subsample(target.vertex_count(), o.max_target_samples);
  return p;
}

State InitialState(const Problem& p, const SolverOptions& o) {
  State s;
  s.r.assign(p.g.size(), M3::Identity());
  s.t.assign(p.g.size(), V3::Zero());
  for (size_t j = 0; j < o.initial.size(); ++j) {
    s.r[j] = RotationFromVectorD(o.initial[j].rotation.cast<double>());
    s.t[j] = o.initial[j].translation.cast<double>() / p.scale;
  }
  return s;
}

// Threshold of stage k of n: geometric from first to last, floored by the mesh resolution.
double StageDistance(const Problem& p, const SolverOptions& o, size_t k, size_t n) {
  const double f = n > 1 ? double(k) / double(n - 1) : 1.0;
  const double d = o.max_distance_first * std::pow(o.max_distance_last / o.max_distance_first, f);
  return std::max(d, o.min_distance_edges * p.mean_edge);
}

bool Cancelled(const std::atomic<bool>* cancel) { return cancel && cancel->load(std::memory_order_relaxed); }

struct Loop {
  const Problem& p;
  const SolverOptions& o;
  NormalEquations normal_equations;
  State state;
  double lambda;
  SolveStats stats;
  Correspondences last;

  // A few LM steps on fixed correspondences; returns the energy reached.
  Expected<double> Steps(const Correspondences& c, const Weights& w) {
    double energy = Energy(p, state, c, w);
    for (int it = 0; it < o.lm_iterations; ++it) {
      normal_equations.Assemble(p, state, c, w);
      bool improved = false;
      for (int attempt = 0; attempt < 6 && !improved; ++attempt) {
        ++stats.inner_iterations;
        Expected<Eigen::VectorXd> delta = normal_equations.Solve(lambda);
        if (!delta.ok()) {
          if (attempt == 5) return delta.status();
          lambda *= 10;
          continue;
        }
        State next = ApplyIncrement(state, *delta);
        const double e = Energy(p, next, c, w);
        if (std::isfinite(e) && e < energy) {
          improved = true;
          const double gain = (energy - e) / std::max(energy, 1e-300);
          state = std::move(next);
          energy = e;
          lambda = std::max(lambda / 3, 1e-9);
          if (gain < 1e-4) return energy;  // converged on these pairs
        } else {
          lambda *= 4;
        }
      }
      if (!improved) break;
    }
    return energy;
  }

  Status Run(const std::atomic<bool>* cancel) {
    const double min_cos = std::cos(o.max_normal_angle_degrees * M_PI / 180.0);
    const size_t stages = o.reg_schedule.size();
    for (size_t k = 0; k < stages; ++k) {
      const double max_distance = StageDistance(p, o, k, stages);
      const double a_reg = o.reg_schedule[k];
      double previous = INFINITY;
      for (int round = 0; round < o.icp_iterations; ++round) {
        if (Cancelled(cancel)) return edmc::Cancelled();
        ++stats.outer_iterations;
        // The stiff stages only fix the coarse motion: a sparser data term is enough there.
        const int stride = k + size_t(std::max(o.fine_stages, 1)) < stages ? std::max(o.coarse_stride, 1) : 1;
        last = FindCorrespondences(p, DeformAll(p, state), DeformNormalsAll(p, state), max_distance, min_cos, stride);
        const Weights w = StageWeights(p, last, o.point_to_plane_weight, o.point_to_point_weight,
                                       o.target_to_source_weight, a_reg, a_reg * o.isometry_weight);
        EDMC_ASSIGN_OR_RETURN(const double e, Steps(last, w));
        stats.final_energy = e;
        if (previous < INFINITY && (previous - e) < o.stage_tolerance * previous) break;
        previous = e;
      }
    }
    return Status::Ok();
  }
};

}  // namespace

Expected<SolveResult> SolveDeformation(const Mesh& current, const std::vector<uint32_t>& node_vertices,
                                       const Binding& binding, const NodeGraph& graph, const Mesh& target,
                                       const TriangleBvh& target_bvh, const SolverOptions& options,
                                       const std::atomic<bool>* cancel) {
  const auto start = std::chrono::steady_clock::now();
  EDMC_RETURN_IF_ERROR(CheckInputs(current, node_vertices, binding, graph, target, target_bvh, options));
  SolveResult result;
  if (node_vertices.empty() || binding.q == 0) return result;
  const Aabb box = BoundingBox(current);
  if (!(box.diagonal() > 0)) return BadInput("solver: current frame has a zero-size bounding box");

  const Problem p = BuildProblem(current, node_vertices, binding, graph, target, target_bvh, options);
  Loop loop{p, options, NormalEquations(p), InitialState(p, options), options.initial_damping, {}, {}};
  EDMC_RETURN_IF_ERROR(loop.Run(cancel));

  // Output: float axis-angle and mesh-unit translations; stats from the last pairs.
  result.transforms.resize(node_vertices.size());
  for (size_t j = 0; j < node_vertices.size(); ++j) {
    const Vec3 w = VectorFromRotationD(loop.state.r[j]).cast<float>();
    const Vec3 t = (loop.state.t[j] * p.scale).cast<float>();
    if (!w.allFinite() || !t.allFinite()) return InternalError("solver: node " + std::to_string(j) + " transform is not finite");
    result.transforms[j] = {w, t};
  }
  result.stats = loop.stats;
  double sum = 0;
  const std::vector<V3> deformed = DeformAll(p, loop.state);
  for (const Pair& pair : loop.last.s2t) sum += (deformed[pair.vertex] - pair.point).norm();
  result.stats.mean_residual = loop.last.s2t.empty() ? 0 : sum / double(loop.last.s2t.size()) * p.scale;
  result.stats.source_matches = loop.last.s2t.size();
  result.stats.target_matches = loop.last.t2s.size();
  result.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace edmc
