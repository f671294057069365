// Optimal key nodes (method.md 5; the paper's "Optimal Key Node Generator", its Algorithms 1 and
// 2): the fewest, best-placed nodes that still predict the GoF's key frame from its decoded
// I-frame, found by ADMM on
//
//   argmin_{n, P}  L_data + a_reg L_reg + a_rot L_rot + lambda ||n||_0,  M'_t = GT(M'_{t-1}) = M_t
//
// Each iteration:
//   1. P-step: P = D(M'_{t-1}, n), warm-started from the previous iteration's R, T (with the
//      dual on, its source-to-target points shifted by u).
//   2. n-step, removal (coordinate descent, Algorithm 1): the cost of removing each node is the
//      data cost its control region gains when that node's weight is taken out and the others
//      renormalised ("reduced GT", Algorithm 2: the cached deformation, only that region
//      re-deformed), priced against the undisplaced correspondences on the key frame, each
//      vertex weighted by its share of the surface area; all candidates in parallel. Nodes then
//      go one at a time: the cheapest goes, its region is re-deformed in the cache, and the nodes
//      that share a vertex with it are priced again on that fit, so every removal is priced on
//      the current fit with the other nodes held fixed (the paper's "one at a time"). The
//      schedule (AdmmSettings) says how many go before the next P-step re-fits R, T.
//   3. (dual on) dual update: u += (M'_t - C_t) / 2, bounded.
// Relocation (method.md 5 step 3) is not done: with a fixed binding, moving node j by d is the
// same motion as changing t_j by (I - R_j) d, which the next P-step re-optimises anyway; with the
// id mapping fixed it measured -0.04% on dancer and +12.8% on basketball at 150 nodes
// (docs/results_issue17.md), so it was deleted.
// Stops: the target count, lambda (the cheapest removal costs more than the price of one node),
// or the distortion bound (the last set within it is returned). A failed key-frame fit falls back
// to a frame nearer the I-frame. Deterministic: the same nodes for any thread count.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "codec/core/status.h"
#include "codec/deform/admm_settings.h"
#include "codec/deform/solver.h"
#include "codec/geometry/mesh.h"
#include "codec/geometry/surface_index.h"

namespace edmc {

struct AdmmOptions {
  int target_nodes = 150;          // stop at this many (>= 4)
  double lambda = 0;               // price of one node, in the cost's units (see AdmmResult); 0 = none
  double max_distortion = 0;       // return the last set whose data RMS (scene units) is within this; 0 = none
  int start_nodes = 0;             // the dense uniform start; 0 = max(4 * target, 600), at most V / 8
  int seed = 0;                    // the dense start's farthest-point seed (SampleUniformNodes)
  AdmmSettings settings;           // schedule, dual, area weighting, target-to-source
  int max_iterations = 1000;
  // Guard against a failed key-frame fit (issue 17: samba's GoF 4, I-frame to frame 45, ends at
  // 1.4-1.9e-2 of the diagonal for every layout, and removals priced on it are noise): when the
  // dense start's fit leaves the key frame farther than this (symmetric RMS over the reference's
  // bbox diagonal), the next key of the list (nearer the I-frame) is fitted instead.
  double failed_fit_over_diag = 4e-3;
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
  // squared scene units summed over its control region (area-weighted: a vertex of mean area
  // counts 1): how much its region needs it (the paper's "insight into regions undergoing
  // prominent changes").
  std::vector<double> removal_cost;
  std::vector<AdmmIteration> trace;
  double data_rms = 0;               // the returned set's weighted data RMS on the fit it was priced on
  std::string stopped_by;            // "target count", "lambda", "distortion" or "iterations"
  size_t key_used = 0;               // which of the keys the nodes were fitted to
  double key_fit_over_diag = 0;      // the dense start's fit of that key (symmetric RMS / diag)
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

// The number of nodes one iteration removes with `nodes` left and `target` wanted (>= 1 while
// nodes > target, never past the target).
size_t RemovalBatch(AdmmSettings::Schedule schedule, size_t nodes, size_t target);

// `reference`: the decoded I-frame (M'_{t-1}); `keys`: the key frame's source, indexed, then
// fallbacks nearer the I-frame for the failed-fit guard (at least one). kCancelled when progress
// or the cancel flag says so; the solver's errors otherwise.
Expected<AdmmResult> OptimiseKeyNodes(const Mesh& reference, const std::vector<const SurfaceIndex*>& keys,
                                      const AdmmOptions& options, const AdmmProgress& progress = {});
Expected<AdmmResult> OptimiseKeyNodes(const Mesh& reference, const SurfaceIndex& key, const AdmmOptions& options,
                                      const AdmmProgress& progress = {});

}  // namespace edmc
