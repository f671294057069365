// Optimal key nodes (method.md 5; the paper's "Optimal Key Node Generator", its Algorithms 1 and
// 2): the fewest, best-placed nodes that still predict the GoF's key frame from its decoded
// I-frame, found by ADMM on
//
//   argmin_{n, P}  L_data + a_reg L_reg + a_rot L_rot + lambda ||n||_0,  M'_t = GT(M'_{t-1}) = M_t
//
// with the scaled augmented Lagrangian (one 3-vector of dual u per reference vertex). Each
// iteration:
//   1. P-step: P = D(M'_{t-1}, n), the extractor with its data term shifted by u.
//   2. n-step, removal (coordinate descent, Algorithm 1): the cost of removing each node is the
//      data cost its control region gains when that node's weight is taken out and the others
//      renormalised ("reduced GT", Algorithm 2: the cached deformation, only that region
//      re-deformed), all candidates evaluated in parallel. The cheapest nodes go, several per
//      iteration when their regions do not overlap (their costs then add up exactly).
//   3. n-step, relocation: the remaining nodes move a small step down the gradient of the data
//      cost and snap to the nearest reference vertex (nodes are sent as vertex indices).
//   4. dual update: u += M'_t - C_t.
// Stops: the target count, lambda (the cheapest removal costs more than the price of one node),
// or the distortion bound. Deterministic: the same nodes for any thread count.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "codec/core/status.h"
#include "codec/deform/solver.h"
#include "codec/geometry/mesh.h"
#include "codec/geometry/surface_index.h"

namespace edmc {

struct AdmmOptions {
  int target_nodes = 150;          // stop at this many (>= 4)
  double lambda = 0;               // price of one node, in the cost's units (see AdmmResult); 0 = none
  double max_distortion = 0;       // stop before the data RMS (scene units) passes this; 0 = none
  int start_nodes = 0;             // the dense uniform start; 0 = max(4 * target, 600), at most V / 8
  double removal_fraction = 0.15;  // of the nodes left, removed per iteration at most
  int max_iterations = 60;
  double relocation_step = 0.1;    // the largest move, as a fraction of the mean node spacing
  int binding_q = 4;
  const std::atomic<bool>* cancel = nullptr;  // checked inside every P-step's solve too (kCancelled)
  SolverOptions solver;            // the P-step's extractor (the first iteration's schedule)
  SolverOptions warm_solver;       // later iterations: a short, warm-started schedule
  AdmmOptions() {
    warm_solver.reg_schedule = {0.01, 0.001};
    warm_solver.icp_iterations = 2;
  }
};

struct AdmmIteration {
  int nodes = 0;              // before this iteration's removals
  double data_rms = 0;        // RMS distance of the deformed reference to the key frame, scene units
  double cheapest = 0;        // the smallest removal cost
  int removed = 0;
  double seconds = 0;
};

struct AdmmResult {
  std::vector<uint32_t> nodes;       // sorted vertex ids into the reference
  // Per final node (same order): what removing it would have cost in the last iteration, in
  // squared scene units summed over its control region: how much its region needs it (the
  // paper's "insight into regions undergoing prominent changes").
  std::vector<double> removal_cost;
  std::vector<AdmmIteration> trace;
  std::string stopped_by;            // "target count", "lambda", "distortion" or "iterations"
  double seconds = 0;
};

// Called once before the first solve (iteration -1, the dense start count, 0) and after each
// iteration (iteration, nodes left, data RMS); a false return cancels.
using AdmmProgress = std::function<bool(int iteration, int nodes, double data_rms)>;

// The reduced GT of Algorithm 2 for one vertex: its deformed position x' with node j taken out of
// its binding and the other weights renormalised, from the cached x' alone:
//   x'_{-j} = (x' - w_j T_j(x)) / (1 - w_j),  T_j(x) = R_j (x - g_j) + g_j + t_j,
// where x is the rest position, g_j the node, w_j < 1 the vertex's weight on j.
Vec3 WithoutNode(const Vec3& deformed, const Vec3& rest, float w, const Vec3& node, const Eigen::Matrix3f& rotation,
                 const Vec3& translation);

// `reference`: the decoded I-frame (M'_{t-1}); `key`: the key frame's source, indexed. kCancelled
// when progress says so; the solver's errors otherwise.
Expected<AdmmResult> OptimiseKeyNodes(const Mesh& reference, const SurfaceIndex& key, const AdmmOptions& options,
                                      const AdmmProgress& progress = {});

}  // namespace edmc
