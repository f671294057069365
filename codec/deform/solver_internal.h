// Internal pieces of the extractor D (codec/deform/solver.h), shared by deform/solver*.cpp only:
// the problem data of one solve, the unknowns, the correspondences and the normal equations.
// Everything here is in normalised coordinates (bbox centre of the current frame at 0, its
// diagonal = 1), in double.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <cstdint>
#include <utility>
#include <vector>

#include "codec/core/status.h"
#include "codec/deform/deformation.h"
#include "codec/deform/solver.h"
#include "codec/geometry/bvh.h"
#include "codec/geometry/mesh.h"

namespace edmc::ed_internal {

using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;
using Mat66 = Eigen::Matrix<double, 6, 6>;
constexpr int kMaxQ = 16;  // slots per vertex the solver supports

// Fixed chunk sizes of the parallel loops (core/parallel.h): results never depend on threads.
constexpr size_t kVertexGrain = 2048;
constexpr size_t kPairGrain = 2048;

// What depends only on the GoF: the binding, the graph's edges and the reference topology.
struct GofData {
  const Binding* binding = nullptr;
  int q = 0;
  size_t node_count = 0;
  size_t vertex_count = 0;
  std::vector<uint32_t> node_vertices;
  std::vector<std::pair<uint32_t, uint32_t>> edges;  // undirected graph edges, a < b
  std::vector<uint8_t> boundary_vertex;              // 1 if on an open boundary of the reference
};

// One solve: the current frame and the target in normalised coordinates.
struct Problem {
  const GofData* gof = nullptr;
  Vec3 centre = Vec3::Zero();  // world = centre + scale * normalised
  double scale = 1;
  std::vector<V3> x;           // current vertices
  std::vector<V3> normals;     // current vertex normals (unit or zero)
  std::vector<V3> g;           // node positions (current vertices at the node ids)
  std::vector<double> rest_length;  // |g_a - g_b| per edge
  double mean_edge = 0;             // of the current mesh

  const SurfaceIndex* target = nullptr;
  const std::vector<Vec3>* offsets = nullptr;  // per current vertex, world units (see Solve)
  std::vector<V3> target_x;        // target vertices, normalised
  std::vector<V3> target_normals;  // target vertex normals
  std::vector<uint32_t> source_samples;  // vertices used by the source-to-target term
  std::vector<uint32_t> target_samples;  // target vertices used by the target-to-source term

  const Binding& binding() const { return *gof->binding; }
  int q() const { return gof->q; }
  const std::vector<std::pair<uint32_t, uint32_t>>& edges() const { return gof->edges; }
};

// The unknowns: one rotation and translation per node.
struct State {
  std::vector<M3> r;
  std::vector<V3> t;
};

// A data pair: deformed source vertex `vertex` should lie on the plane through `point` with
// normal `normal` (and, more weakly, at `point`).
struct Pair {
  uint32_t vertex;
  V3 point;
  V3 normal;
};

struct Correspondences {
  std::vector<Pair> s2t;  // source vertex -> closest point on the target surface
  std::vector<Pair> t2s;  // target vertex -> nearest deformed source vertex
};

// Term weights for one stage, already divided by their residual counts.
struct Weights {
  double plane_s2t = 0, point_s2t = 0;
  double plane_t2s = 0, point_t2s = 0;
  double reg = 0, iso = 0;
};

// GT in double (same formula as ApplyDeformation), and the blended-rotation normals.
std::vector<V3> DeformAll(const Problem& p, const State& s);
std::vector<V3> DeformNormalsAll(const Problem& p, const State& s);

// Source-to-target closest points (one-ring of the nearest target vertex) and target-to-source nearest vertices (kd-tree), rejected
// by distance (normalised) and by the angle between deformed source and target normals. Uses
// every stride-th sample of each list.
Correspondences FindCorrespondences(const Problem& p, const std::vector<V3>& deformed,
                                    const std::vector<V3>& deformed_normals, double max_distance,
                                    double min_normal_cos, int stride);

Weights StageWeights(const Problem& p, const Correspondences& c, double plane, double point, double t2s,
                     double reg, double iso);

double Energy(const Problem& p, const State& s, const Correspondences& c, const Weights& w);

// J^T J and J^T r of the linearised energy, over a block pattern fixed for the GoF: a 6x6 block
// for every node pair that shares a vertex or a graph edge. The sparse matrix, its symbolic
// factorisation and the map from blocks to its values are built once; each solve only writes
// values and factorises numerically.
class NormalEquations {
 public:
  explicit NormalEquations(const GofData& gof);
  void Assemble(const Problem& p, const State& s, const Correspondences& c, const Weights& w);
  // Solves (H + lambda * diag(H)) delta = -b. kInternal if the factorisation fails.
  Expected<Eigen::VectorXd> Solve(double lambda);

 private:
  struct VertexTerm {  // the data pairs of one vertex, folded: sum W_p and sum W_p r_p
    M3 weight;
    V3 residual;
  };
  struct Partial {  // one chunk's share of the blocks and of b
    std::vector<Mat66> blocks;
    Eigen::VectorXd b;
  };
  void FoldDataPairs(const std::vector<V3>& deformed, const std::vector<Pair>& pairs, double w_plane,
                     double w_point);
  void AddVertexTerm(const Problem& p, const State& s, uint32_t v, const VertexTerm& term, Partial& out) const;
  void AddRegEdge(const Problem& p, const State& s, size_t edge, double w_reg, double w_iso);
  int BlockOf(uint32_t a, uint32_t b) const;  // a <= b

  size_t nodes_ = 0;
  std::vector<std::vector<std::pair<uint32_t, int>>> row_;  // row_[a]: (b >= a, block index)
  std::vector<Mat66> blocks_;
  std::vector<int> slot_block_;  // per vertex, q*q: block of (slot k1, slot k2), -1 for zero weight
  std::vector<int> edge_block_;  // per edge: block of (a, b)
  std::vector<VertexTerm> vertex_terms_;
  std::vector<uint8_t> vertex_used_;
  std::vector<uint32_t> used_vertices_;  // vertices with a term, in first-use order
  std::vector<Partial> partials_;
  Eigen::VectorXd b_;
  Eigen::SparseMatrix<double> h_;              // lower triangle, pattern fixed
  std::vector<std::array<int, 36>> value_at_;  // per block: index into h_'s values, -1 = unused
  std::vector<int> diagonal_at_;               // per unknown: index of its diagonal entry
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt_;
};

// R_j <- exp(delta_theta_j) R_j, t_j <- t_j + delta_t_j.
State ApplyIncrement(const State& s, const Eigen::VectorXd& delta);

}  // namespace edmc::ed_internal
