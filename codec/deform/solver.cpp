// The extractor D: input checks, the problem in normalised coordinates, and the stiff-to-soft
// schedule of ICP rounds and Levenberg-Marquardt steps (method.md section 4).
#include "codec/deform/solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "codec/core/parallel.h"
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

Status CheckOptions(const SolverOptions& o) {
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
  return Status::Ok();
}

Status CheckGof(const Mesh& reference, const std::vector<uint32_t>& nodes, const Binding& binding,
                const NodeGraph& graph, const SolverOptions& o) {
  EDMC_RETURN_IF_ERROR(CheckFinite(reference, "solver: current frame"));
  EDMC_RETURN_IF_ERROR(ValidateDeformationInputs(reference.vertex_count(), nodes, binding, nodes.size())
                           .WithContext("solver"));
  if (binding.q > kMaxQ) return BadInput("solver: binding q = " + std::to_string(binding.q) + " is above " + std::to_string(kMaxQ));
  if (graph.node_count() != nodes.size())
    return BadInput("solver: node graph has " + std::to_string(graph.node_count()) + " nodes, expected " +
                    std::to_string(nodes.size()));
  for (size_t a = 0; a < graph.node_count(); ++a)
    for (uint32_t b : graph.neighbours[a])
      if (b >= nodes.size()) return BadInput("solver: node graph: node " + std::to_string(a) + " links to missing node " + std::to_string(b));
  return CheckOptions(o);
}

Status CheckInitial(const std::vector<NodeTransform>& initial, size_t nodes) {
  if (!initial.empty() && initial.size() != nodes)
    return UsageError("solver: " + std::to_string(initial.size()) + " initial transforms for " + std::to_string(nodes) +
                      " nodes");
  for (const NodeTransform& t : initial)
    if (!t.rotation.allFinite() || !t.translation.allFinite()) return UsageError("solver: initial transform is not finite");
  return Status::Ok();
}

Status CheckFrame(const GofData& gof, const Mesh& current, const SurfaceIndex& target) {
  EDMC_RETURN_IF_ERROR(CheckFinite(current, "solver: current frame"));
  EDMC_RETURN_IF_ERROR(CheckFinite(*target.mesh, "solver: target frame"));
  if (current.vertex_count() != gof.vertex_count)
    return BadInput("solver: current frame has " + std::to_string(current.vertex_count()) + " vertices, the GoF's " +
                    std::to_string(gof.vertex_count));
  if (!(BoundingBox(current).diagonal() > 0)) return BadInput("solver: current frame has a zero-size bounding box");
  return Status::Ok();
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

std::unique_ptr<GofData> BuildGofData(const Mesh& reference, const std::vector<uint32_t>& nodes, const Binding& binding,
                                      const NodeGraph& graph) {
  auto gof = std::make_unique<GofData>();
  gof->binding = &binding;
  gof->q = binding.q;
  gof->node_count = nodes.size();
  gof->vertex_count = reference.vertex_count();
  gof->node_vertices = nodes;
  for (uint32_t a = 0; a < graph.node_count(); ++a)
    for (uint32_t b : graph.neighbours[a])
      if (a < b) gof->edges.emplace_back(a, b);
  gof->boundary_vertex = FindOpenBoundary(reference, WeldCoincidentVertices(reference)).on_boundary;
  return gof;
}

Problem BuildProblem(const GofData& gof, const Mesh& current, const SurfaceIndex& target, const SolverOptions& o) {
  Problem p;
  p.gof = &gof;
  const Aabb box = BoundingBox(current);
  p.centre = box.center();
  p.scale = double(box.diagonal());
  auto normalise = [&](const Vec3& v) { return V3((v - p.centre).cast<double>() / p.scale); };
  p.x.resize(current.vertex_count());
  for (size_t v = 0; v < p.x.size(); ++v) p.x[v] = normalise(current.positions[v]);
  const std::vector<Vec3> normals = VertexNormals(current);
  p.normals.resize(normals.size());
  for (size_t v = 0; v < normals.size(); ++v) p.normals[v] = normals[v].cast<double>();
  for (uint32_t v : gof.node_vertices) p.g.push_back(p.x[v]);
  for (const auto& [a, b] : gof.edges) p.rest_length.push_back((p.g[a] - p.g[b]).norm());
  double edge_sum = 0;
  for (const Face& f : current.faces)
    for (int k = 0; k < 3; ++k) edge_sum += (p.x[f[size_t(k)]] - p.x[f[size_t((k + 1) % 3)]]).norm();
  p.mean_edge = edge_sum / double(3 * current.faces.size());

  p.target = &target;
  const Mesh& t = *target.mesh;
  p.target_x.resize(t.vertex_count());
  p.target_normals.resize(t.vertex_count());
  for (size_t v = 0; v < t.vertex_count(); ++v) {
    p.target_x[v] = normalise(t.positions[v]);
    p.target_normals[v] = target.normals[v].cast<double>();
  }
  p.source_samples = Subsample(current.vertex_count(), o.max_source_samples);
  p.target_samples = Subsample(t.vertex_count(), o.max_target_samples);
  return p;
}

State InitialState(const Problem& p, const std::vector<NodeTransform>& initial) {
  State s;
  s.r.assign(p.g.size(), M3::Identity());
  s.t.assign(p.g.size(), V3::Zero());
  for (size_t j = 0; j < initial.size(); ++j) {
    s.r[j] = RotationFromVectorD(initial[j].rotation.cast<double>());
    s.t[j] = initial[j].translation.cast<double>() / p.scale;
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

// Mean distance of the pairs' deformed vertices to their target points, in mesh units.
double MeanPairDistance(const Problem& p, const std::vector<V3>& deformed, const std::vector<Pair>& pairs) {
  double sum = 0;
  for (const Pair& pair : pairs) sum += (deformed[pair.vertex] - pair.point).norm();
  return pairs.empty() ? 0 : sum / double(pairs.size()) * p.scale;
}

struct Loop {
  const Problem& p;
  const SolverOptions& o;
  NormalEquations& normal_equations;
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
          if (gain < o.step_tolerance) return energy;  // converged on these pairs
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
        if (o.trace) stats.residual_trace.push_back(MeanPairDistance(p, DeformAll(p, state), last.s2t));
        if (previous < INFINITY && (previous - e) < o.stage_tolerance * previous) break;
        previous = e;
      }
    }
    return Status::Ok();
  }
};

}  // namespace

DeformationSolver::DeformationSolver() = default;
DeformationSolver::DeformationSolver(DeformationSolver&&) noexcept = default;
DeformationSolver& DeformationSolver::operator=(DeformationSolver&&) noexcept = default;
DeformationSolver::~DeformationSolver() = default;

Expected<DeformationSolver> DeformationSolver::Create(const Mesh& reference, const std::vector<uint32_t>& node_vertices,
                                                      const Binding& binding, const NodeGraph& graph,
                                                      const SolverOptions& options) {
  EDMC_RETURN_IF_ERROR(CheckGof(reference, node_vertices, binding, graph, options));
  EDMC_RETURN_IF_ERROR(CheckInitial(options.initial, node_vertices.size()));
  DeformationSolver s;
  s.options_ = options;
  s.gof_ = BuildGofData(reference, node_vertices, binding, graph);
  if (!node_vertices.empty() && binding.q > 0) s.equations_ = std::make_unique<NormalEquations>(*s.gof_);
  return s;
}

Expected<SolveResult> DeformationSolver::Solve(const Mesh& current, const SurfaceIndex& target,
                                               const std::vector<NodeTransform>& initial,
                                               const std::atomic<bool>* cancel, const std::vector<Vec3>* offsets) {
  const auto start = std::chrono::steady_clock::now();
  EDMC_RETURN_IF_ERROR(CheckFrame(*gof_, current, target));
  EDMC_RETURN_IF_ERROR(CheckInitial(initial, gof_->node_count));
  SolveResult result;
  if (!equations_) return result;

  if (offsets && offsets->size() != current.vertex_count()) return InternalError("solver: one offset per vertex expected");
  Problem p = BuildProblem(*gof_, current, target, options_);
  p.offsets = offsets;
  Loop loop{p, options_, *equations_, InitialState(p, initial.empty() ? options_.initial : initial),
            options_.initial_damping, {}, {}};
  EDMC_RETURN_IF_ERROR(loop.Run(cancel));

  // Output: float axis-angle and mesh-unit translations; stats from the last pairs.
  result.transforms.resize(gof_->node_count);
  for (size_t j = 0; j < gof_->node_count; ++j) {
    const Vec3 w = VectorFromRotationD(loop.state.r[j]).cast<float>();
    const Vec3 t = (loop.state.t[j] * p.scale).cast<float>();
    if (!w.allFinite() || !t.allFinite()) return InternalError("solver: node " + std::to_string(j) + " transform is not finite");
    result.transforms[j] = {w, t};
  }
  result.stats = loop.stats;
  result.stats.mean_residual = MeanPairDistance(p, DeformAll(p, loop.state), loop.last.s2t);
  result.stats.source_matches = loop.last.s2t.size();
  result.stats.target_matches = loop.last.t2s.size();
  result.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

Expected<SolveResult> SolveDeformation(const Mesh& current, const std::vector<uint32_t>& node_vertices,
                                       const Binding& binding, const NodeGraph& graph, const Mesh& target,
                                       const SolverOptions& options,
                                       const std::atomic<bool>* cancel) {
  EDMC_ASSIGN_OR_RETURN(DeformationSolver solver, DeformationSolver::Create(current, node_vertices, binding, graph, options));
  EDMC_RETURN_IF_ERROR(CheckFinite(target, "solver: target frame"));
  const SurfaceIndex prepared(target);
  return solver.Solve(current, prepared, {}, cancel);
}

}  // namespace edmc
