// The rotation/translation extractor D (method.md section 4; issue 3 item 3): non-rigid ICP that
// finds one rotation and translation per key node so that GT(current) matches a target frame
// with its own vertices and faces.
//
//   E = L_data + a_reg L_reg + a_iso L_iso         (L_rot = 0: every R_j stays on SO(3))
//   L_data: source-to-target point-to-plane + point-to-point (closest points on the target
//           surface, rejected by distance and normal angle), plus a target-to-source term
//           (target vertices to the nearest deformed source vertex) that keeps thin parts.
//   L_reg:  Sumner et al. 2007, || R_j (n_k - n_j) + n_j + t_j - (n_k + t_k) ||^2 on graph edges.
//   L_iso:  (|n'_j - n'_k| - |n_j - n_k|)^2 on graph edges (the isometric term of Chen et al. 2022).
// Solved by Levenberg-Marquardt on increments (tangent-space rotation, translation) with a
// sparse LDLT, correspondences re-found after every solve, inside a stiff-to-soft a_reg schedule.
// Each term is normalised by its number of residuals, so the weights are dimensionless.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "codec/deform/deformation.h"
#include "codec/geometry/mesh.h"
#include "codec/geometry/surface_index.h"
#include "codec/deform/node_graph.h"
#include "codec/core/status.h"

namespace edmc {

// Defaults tuned on tvm/dancer (GoF 10, 150 nodes, closed loop) and checked on samba: the soft
// end of the schedule matters most (a last a_reg of 0.1 left dancer P-frames at ~0.5x the error of
// repeating the previous frame, 0.001 at <= 0.30x). With the encoder's warm start (the previous
// P-frame's R, T), three stages of one LM step per round do what five stages of two did: 9
// rounds and 9 solves instead of 15 and 30, sequence RMSE within -1.7%..+0.7% on every shared
// sequence (docs/results.md, "Solver schedule"); two stages cost 1.5-2%, two rounds per stage 3%.
struct SolverOptions {
  // a_reg per stage, stiff to soft; every stage runs up to icp_iterations correspondence rounds.
  std::vector<double> reg_schedule = {1.0, 0.01, 0.001};
  int icp_iterations = 3;       // correspondence searches per stage
  int lm_iterations = 1;        // Levenberg-Marquardt steps per correspondence search
  double isometry_weight = 0.5; // a_iso as a fraction of the stage's a_reg

  double point_to_plane_weight = 1.0;
  double point_to_point_weight = 0.1;
  double target_to_source_weight = 0.5;  // relative to the source-to-target term

  // Pair rejection. Distances are fractions of the reference (current) bbox diagonal; the
  // threshold shrinks geometrically from the first to the last stage and never goes below
  // min_distance_edges mean edge lengths of the current mesh.
  double max_distance_first = 0.08;
  double max_distance_last = 0.02;
  double min_distance_edges = 3.0;
  double max_normal_angle_degrees = 60.0;

  // Data subsampling (0 = use every vertex): a deterministic stride over the vertices. 10,000
  // samples per side leave the sequence RMSE within +0.3% on every shared sequence (dancer's
  // 20k vertices: half the data term for the same fit; 7,000 cost up to 4%).
  int max_source_samples = 10000;
  int max_target_samples = 10000;
  // All stages but the last fine_stages use every coarse_stride-th sample (speed).
  int coarse_stride = 4;
  int fine_stages = 2;

  double initial_damping = 1e-4;      // LM lambda, times the diagonal of J^T J
  double stage_tolerance = 1e-3;      // relative energy decrease below which a stage ends early
  double step_tolerance = 1e-4;       // relative energy decrease below which LM steps stop
  bool trace = false;                 // fill SolveStats::residual_trace (one pass per round)

  // Optional warm start (one per node, same units as the output); empty = identity.
  std::vector<NodeTransform> initial;
};

struct SolveStats {
  int outer_iterations = 0;   // correspondence searches
  int inner_iterations = 0;   // linear solves (accepted or not)
  double final_energy = 0;    // normalised units (bbox diagonal = 1)
  double mean_residual = 0;   // mean distance of accepted source-to-target pairs, mesh units
  double seconds = 0;
  size_t source_matches = 0;  // accepted pairs in the last search
  size_t target_matches = 0;
  // Per correspondence search: the mean distance of the deformed source vertices to the target
  // surface after that round's steps (mesh units), i.e. the solver's convergence curve.
  std::vector<double> residual_trace;
};

struct SolveResult {
  std::vector<NodeTransform> transforms;
  SolveStats stats;
};

namespace ed_internal {
struct GofData;
class NormalEquations;
}  // namespace ed_internal

// The extractor D for one GoF: what depends only on the binding, the node graph and the
// reference's topology (the sparsity pattern of the normal equations and its symbolic
// factorisation, the boundary) is built once by Create and reused by every Solve. Solve calls
// on one object must not overlap; separate objects are independent.
class DeformationSolver {
 public:
  // `reference`: any frame with the GoF's topology (the decoded I-frame). Errors as
  // SolveDeformation's for the binding, graph, nodes and options.
  static Expected<DeformationSolver> Create(const Mesh& reference, const std::vector<uint32_t>& node_vertices,
                                            const Binding& binding, const NodeGraph& graph,
                                            const SolverOptions& options);
  DeformationSolver(DeformationSolver&&) noexcept;
  DeformationSolver& operator=(DeformationSolver&&) noexcept;
  ~DeformationSolver();

  // Finds R, T for `current` (same topology as the reference) against `target`. `initial`
  // (empty, or one per node) overrides options.initial as the warm start. `offsets` (null, or one
  // per vertex of `current`, scene units) shifts each vertex's source-to-target point by minus its
  // offset: the scaled dual variable of the key-node optimiser's augmented Lagrangian
  // (method.md 5, P-step: || M'_t - C_t + u ||^2).
  Expected<SolveResult> Solve(const Mesh& current, const SurfaceIndex& target,
                              const std::vector<NodeTransform>& initial = {},
                              const std::atomic<bool>* cancel = nullptr,
                              const std::vector<Vec3>* offsets = nullptr);

 private:
  DeformationSolver();
  SolverOptions options_;
  std::unique_ptr<ed_internal::GofData> gof_;
  std::unique_ptr<ed_internal::NormalEquations> equations_;
};

// Finds R, T so that ApplyDeformation(current.positions, node_vertices, binding, transforms)
// matches `target` (other vertices, other faces). `current` = reconstructed frame t-1 (topology
// of the decoded I-frame, which the binding and graph were built on). Errors: kBadInput for non-finite coordinates, mismatched binding/graph/nodes, or an
// empty mesh; kInternal if the linear system cannot be factorised; kCancelled when *cancel becomes
// true (checked between steps). Never returns non-finite transforms. Deterministic, and the same
// for any thread count. A one-shot DeformationSolver.
Expected<SolveResult> SolveDeformation(const Mesh& current, const std::vector<uint32_t>& node_vertices,
                                       const Binding& binding, const NodeGraph& graph,
                                       const Mesh& target, const SolverOptions& options,
                                       const std::atomic<bool>* cancel = nullptr);

}  // namespace edmc
