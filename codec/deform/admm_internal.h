// Internal pieces of the key-node optimiser (admm_nodes.h), shared by deform/admm_*.cpp only:
// the data term of one iteration and the removal costs priced on it (method.md 5, step 2).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "codec/deform/admm_settings.h"
#include "codec/deform/gof_model.h"
#include "codec/geometry/mesh.h"
#include "codec/geometry/surface_index.h"

namespace edmc::admm_internal {

constexpr double kPointWeight = 0.1;  // as the extractor's point-to-point term, relative to plane

// A quadratic energy of one position, x^T A x - 2 b.x + c: the target-to-source pairs of one
// reference vertex summed (their pairing held fixed while a removal is priced).
struct Quadratic {
  Eigen::Matrix3f a = Eigen::Matrix3f::Zero();
  Vec3 b = Vec3::Zero();
  float c = 0;
  double operator()(const Vec3& x) const { return double(x.dot(a * x)) - 2.0 * double(b.dot(x)) + double(c); }
};

// One iteration's data term, per reference vertex: its deformed position, its correspondence on
// the key frame (undisplaced, whatever the dual), the key's normal there, its area weight, and
// (optional) the target-to-source pairs that land on it.
struct DataTerm {
  std::vector<Vec3> deformed, target, normal;
  std::vector<uint8_t> used;
  std::vector<float> unmatched2;   // a vertex without a pair: its squared distance to the key surface
  std::vector<float> weight;       // area share, mean 1 over referenced vertices (or 1)
  std::vector<Quadratic> reverse;  // empty, or one per vertex
  double Energy(size_t v, const Vec3& x) const {
    double e = 0;
    if (used[v]) {
      const Vec3 r = x - target[v];
      const double plane = double(r.dot(normal[v]));
      e = plane * plane + kPointWeight * double(r.squaredNorm());
    }
    if (!reverse.empty()) e += reverse[v](x);
    return double(weight[v]) * e;
  }
};

// Per vertex, a third of the area of its faces, scaled so the referenced vertices average 1
// (isolated vertices get 0). All ones when `area_weighted` is off.
std::vector<float> VertexWeights(const Mesh& mesh, bool area_weighted);

// Correspondences of the deformed reference on the key frame (closest points, rejected when
// farther than max_distance or facing away), and with `reverse_weight` > 0 the key's vertices'
// nearest deformed reference vertices (weighted by the key's own vertex areas, times
// reverse_weight).
DataTerm FindData(const Mesh& reference, std::vector<Vec3> deformed, const SurfaceIndex& key,
                  std::vector<float> weight, float max_distance, double reverse_weight);

// RMS distance of the referenced vertices of `mesh` to the surface `to`, scene units.
double RmsToSurface(const Mesh& mesh, const SurfaceIndex& to);

// Weighted RMS distance of the deformed vertices to their correspondences (a vertex without one:
// its distance to the key surface, held fixed), scene units: the distortion the bound applies to.
double DataRms(const DataTerm& d);

// The reduced GT of Algorithm 2: what removing each node costs, from the cached deformation. A
// node that is the only node of some vertex cannot go (infinite cost). In parallel, deterministic.
std::vector<double> RemovalCosts(const Mesh& reference, const GofModel& model, const std::vector<NodeTransform>& p,
                                 const DataTerm& d);

// Algorithm 1 with the reduced GT of Algorithm 2, one node at a time on the cached fit: removes
// the cheapest node (ties: the lowest index), takes it out of the binding of its region (the
// other weights renormalised), re-deforms that region and re-prices the nodes that share a vertex
// with it; up to `count` times, or until every node left costs more than `lambda` (> 0), is the
// only node of a vertex, or would take DataRms past `max_rms` (> 0). `model` (its binding), `d`
// (deformed positions) and `cost` are updated in place. Sequential, so deterministic.
struct Sweep {
  std::vector<uint32_t> removed;  // indices into model.node_vertices, in removal order
  enum Stop { kCount, kLambda, kUnbound, kDistortion } stop = kCount;
};
Sweep SweepRemovals(const Mesh& reference, GofModel& model, const std::vector<NodeTransform>& p, DataTerm& d,
                    std::vector<double>& cost, size_t count, double lambda, double max_rms);

}  // namespace edmc::admm_internal
