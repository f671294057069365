// The key-node optimiser's loop (admm_nodes.h; method.md 5): P-steps, removals, stops, the
// failed-fit guard.
#include "codec/deform/admm_nodes.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "codec/deform/admm_internal.h"
#include "codec/deform/gof_model.h"
#include "codec/deform/uniform_nodes.h"

namespace edmc {

using namespace admm_internal;

namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Step {  // a P-step and what follows from it
  GofModel model;
  std::vector<NodeTransform> p;
  DataTerm data;
  std::vector<double> cost;
};

// What every iteration shares.
struct Context {
  const Mesh& reference;
  const SurfaceIndex& key;
  const AdmmOptions& o;
  std::vector<float> weight;
  float max_distance = 0;
  double reverse_weight = 0;
  std::vector<Vec3> dual;
};

// 1. the P-step on `nodes` (warm-started from `warm` when given), then the data term on its fit.
Expected<Step> PStep(Context& c, const std::vector<uint32_t>& nodes, const std::vector<NodeTransform>& warm) {
  Step s;
  s.model = BuildGofModel(c.reference, nodes, c.o.binding_q, /*with_graph=*/true);
  EDMC_ASSIGN_OR_RETURN(DeformationSolver solver,
                        DeformationSolver::Create(c.reference, s.model.node_vertices, s.model.binding, s.model.graph,
                                                  warm.empty() ? c.o.solver : c.o.warm_solver));
  EDMC_ASSIGN_OR_RETURN(SolveResult solved,
                        solver.Solve(c.reference, c.key, warm, c.o.cancel, c.o.settings.dual ? &c.dual : nullptr));
  s.p = std::move(solved.transforms);
  s.data = FindData(c.reference, ApplyDeformation(c.reference.positions, s.model.node_vertices, s.model.binding, s.p),
                    c.key, c.weight, c.max_distance, c.reverse_weight);
  s.cost = RemovalCosts(c.reference, s.model, s.p, s.data);  // 2. every candidate, in parallel
  return s;
}

// The scaled dual's update, u += (M'_t - C_t) / 2 on the matched vertices, bounded where the
// constraint cannot be met (the target has other vertices: M'_t = M_t is infeasible).
void UpdateDual(Context& c, const DataTerm& d) {
  const float bound = float(3 * std::sqrt(SurfaceArea(c.reference) / double(std::max<size_t>(c.dual.size(), 1))));
  for (size_t v = 0; v < c.dual.size(); ++v) {
    if (!d.used[v]) continue;
    Vec3 u = c.dual[v] + 0.5f * (d.deformed[v] - d.target[v]);
    if (u.norm() > bound) u *= bound / u.norm();
    c.dual[v] = u;
  }
}

// The dense start's fit of the key frame: the larger of the two directions' RMS vertex-to-surface
// distance (as metrics/frame_estimate's), over the reference's diagonal.
double FitError(const Mesh& reference, const Step& s, const SurfaceIndex& key) {
  Mesh fitted;
  fitted.faces = reference.faces;
  fitted.positions = s.data.deformed;
  const SurfaceIndex index(fitted);
  const double forward = RmsToSurface(fitted, key), backward = RmsToSurface(*key.mesh, index);
  return std::max(forward, backward) / std::max(double(BoundingBox(reference).diagonal()), 1e-30);
}

// The nodes and warm start that remain once `removed` (indices into the step's nodes) go.
void Remove(const Step& s, const std::vector<uint32_t>& removed, std::vector<uint32_t>* nodes,
            std::vector<NodeTransform>* warm) {
  std::vector<uint8_t> drop(s.model.node_vertices.size(), 0);
  for (uint32_t j : removed) drop[j] = 1;
  nodes->clear();
  warm->clear();
  for (size_t j = 0; j < drop.size(); ++j)
    if (!drop[j]) nodes->push_back(s.model.node_vertices[j]), warm->push_back(s.p[j]);  // stays sorted
}

// The remaining nodes' removal costs once `removed` went (the sweep re-priced them).
std::vector<double> KeptCosts(const std::vector<double>& cost, const std::vector<uint32_t>& removed) {
  std::vector<uint8_t> drop(cost.size(), 0);
  for (uint32_t j : removed) drop[j] = 1;
  std::vector<double> out;
  for (size_t j = 0; j < cost.size(); ++j)
    if (!drop[j]) out.push_back(cost[j]);
  return out;
}

Expected<AdmmResult> Optimise(Context& c, const std::vector<uint32_t>& start, const AdmmProgress& progress,
                              Step first) {
  const AdmmOptions& o = c.o;
  AdmmResult result;
  std::vector<uint32_t> nodes = start;
  std::vector<NodeTransform> warm;
  for (int it = 0;; ++it) {
    const auto ti = Clock::now();
    Step s;
    if (it == 0) {
      s = std::move(first);
    } else {
      EDMC_ASSIGN_OR_RETURN(s, PStep(c, nodes, warm));
    }
    AdmmIteration trace{int(nodes.size()), DataRms(s.data), *std::min_element(s.cost.begin(), s.cost.end()), 0, 0};
    const size_t batch = RemovalBatch(o.settings.schedule, nodes.size(), size_t(o.target_nodes));
    const Sweep sweep = SweepRemovals(c.reference, s.model, s.p, s.data, s.cost, batch, o.lambda, o.max_distortion);
    trace.removed = int(sweep.removed.size());
    Remove(s, sweep.removed, &nodes, &warm);
    if (o.settings.dual) UpdateDual(c, s.data);  // 3.
    trace.seconds = Since(ti);
    result.trace.push_back(trace);
    const bool at_target = nodes.size() <= size_t(o.target_nodes);
    if (at_target || sweep.stop != Sweep::kCount || it + 1 >= o.max_iterations) {
      result.nodes = nodes;
      result.removal_cost = KeptCosts(s.cost, sweep.removed);
      result.data_rms = DataRms(s.data);
      result.stopped_by = at_target ? "target count" : sweep.stop == Sweep::kDistortion ? "distortion"
                                                     : sweep.stop == Sweep::kCount ? "iterations" : "lambda";
      return result;
    }
    if (progress && !progress(it, int(nodes.size()), trace.data_rms)) return Cancelled();
  }
}

}  // namespace

Vec3 WithoutNode(const Vec3& deformed, const Vec3& rest, float w, const Vec3& node, const Eigen::Matrix3f& rotation,
                 const Vec3& translation) {
  return (deformed - w * (rotation * (rest - node) + node + translation)) / (1 - w);
}

size_t RemovalBatch(AdmmSettings::Schedule schedule, size_t nodes, size_t target) {
  if (nodes <= target) return 0;
  double fraction = 0;
  switch (schedule) {
    case AdmmSettings::Schedule::kBalanced: fraction = nodes > 2 * target ? 0.25 : 0.10; break;
    case AdmmSettings::Schedule::kFine: fraction = 0.02; break;
    case AdmmSettings::Schedule::kSingle: fraction = 0; break;
  }
  return std::min(nodes - target, std::max<size_t>(1, size_t(fraction * double(nodes))));
}

Expected<AdmmResult> OptimiseKeyNodes(const Mesh& reference, const std::vector<const SurfaceIndex*>& keys,
                                      const AdmmOptions& o, const AdmmProgress& progress) {
  const auto t0 = Clock::now();
  if (o.target_nodes < 4) return UsageError("key-node optimiser: target below 4 nodes");
  if (keys.empty()) return UsageError("key-node optimiser: no key frame");
  const size_t vertices = reference.vertex_count();
  const int start = o.start_nodes > 0 ? o.start_nodes : std::max(4 * o.target_nodes, 600);
  const std::vector<uint32_t> nodes =
      SampleUniformNodes(reference, std::min<int>(start, int(std::max<size_t>(vertices / 8, 4))), o.seed);
  if (nodes.size() <= size_t(o.target_nodes)) {  // nothing to remove: the uniform layout is the answer
    AdmmResult r;
    r.nodes = nodes;
    r.removal_cost.assign(nodes.size(), 0.0);
    r.stopped_by = "target count";
    return r;
  }
  // Before the first (longest) solve: the dense start's size, and a chance to cancel.
  if (progress && !progress(-1, int(nodes.size()), 0.0)) return Cancelled();
  const std::vector<float> weight = VertexWeights(reference, o.settings.area_weighted);
  const float max_distance = 0.05f * BoundingBox(reference).diagonal();
  const double reverse = o.settings.target_to_source ? o.solver.target_to_source_weight : 0.0;
  for (size_t k = 0; k < keys.size(); ++k) {  // the failed-fit guard: the first key that fits
    Context c{reference, *keys[k], o, weight, max_distance, reverse, std::vector<Vec3>(vertices, Vec3::Zero())};
    EDMC_ASSIGN_OR_RETURN(Step first, PStep(c, nodes, {}));
    const double fit = FitError(reference, first, *keys[k]);
    if (fit > o.failed_fit_over_diag && k + 1 < keys.size()) continue;
    EDMC_ASSIGN_OR_RETURN(AdmmResult r, Optimise(c, nodes, progress, std::move(first)));
    r.key_used = k;
    r.key_fit_over_diag = fit;
    r.seconds = Since(t0);
    return r;
  }
  return InternalError("key-node optimiser: no key frame tried");  // unreachable: the last key always runs
}

Expected<AdmmResult> OptimiseKeyNodes(const Mesh& reference, const SurfaceIndex& key, const AdmmOptions& o,
                                      const AdmmProgress& progress) {
  return OptimiseKeyNodes(reference, std::vector<const SurfaceIndex*>{&key}, o, progress);
}

}  // namespace edmc
