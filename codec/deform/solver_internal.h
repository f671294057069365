// Internal pieces of the extractor D (codec/deform/solver.h), shared by ed_solver*.cpp only:
// the fixed problem data, the unknowns, the correspondences and the normal equations.
// Everything here is in normalised coordinates (bbox centre of the current frame at 0, its
// diagonal = 1), in double.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "codec/geometry/bvh.h"
#include "codec/deform/deformation.h"
#include "codec/geometry/mesh.h"
#include "codec/core/status.h"

namespace edmc::ed_internal {

using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;
constexpr int kMaxQ = 16;  // slots per vertex the solver supports

// What stays fixed during one SolveDeformation call.
struct Problem {
  Vec3 centre = Vec3::Zero();  // world = centre + scale * normalised
  double scale = 1;
  std::vector<V3> x;           // current vertices
  std::vector<V3> normals;     // current vertex normals (unit or zero)
  std::vector<V3> g;           // node positions (current vertices at the node ids)
  const Binding* binding = nullptr;
  int q = 0;
  std::vector<std::pair<uint32_t, uint32_t>> edges;  // undirected graph edges, a < b
  std::vector<double> rest_length;                    // |g_a - g_b| per edge
  double mean_edge = 0;                               // of the current mesh
  std::vector<uint8_t> source_boundary_vertex;        // 1 if on an open boundary of current

  const Mesh* target = nullptr;
  const TriangleBvh* bvh = nullptr;
  std::vector<V3> target_x;          // target vertices
  std::vector<V3> target_normals;    // target vertex normals (unit or zero)
  std::vector<uint8_t> target_boundary_vertex;  // 1 if on an open boundary
  std::vector<std::vector<uint32_t>> target_boundary_edges;  // per vertex: boundary neighbours (welded)
  std::vector<uint32_t> target_rep;                          // WeldCoincidentVertices(target)
  std::vector<uint32_t> source_samples;  // vertices used by the source-to-target term
  std::vector<uint32_t> target_samples;  // target vertices used by the target-to-source term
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

// Source-to-target closest points (BVH) and target-to-source nearest vertices (kd-tree), rejected
// by distance (normalised) and by the angle between deformed source and target normals. Uses
// every stride-th sample of each list.
Correspondences FindCorrespondences(const Problem& p, const std::vector<V3>& deformed,
                                    const std::vector<V3>& deformed_normals, double max_distance,
                                    double min_normal_cos, int stride);

Weights StageWeights(const Problem& p, const Correspondences& c, double plane, double point, double t2s,
                     double reg, double iso);

double Energy(const Problem& p, const State& s, const Correspondences& c, const Weights& w);

// J^T J and J^T r of the linearised energy, over a block pattern fixed for one solve: a 6x6 block
// for every node pair that shares a vertex or a graph edge.
class NormalEquations {
 public:
  explicit NormalEquations(const Problem& p);
  void Assemble(const Problem& p, const State& s, const Correspondences& c, const Weights& w);
  // Solves (H + lambda * diag(H)) delta = -b. kInternal if the factorisation fails.
  Expected<Eigen::VectorXd> Solve(double lambda);

 private:
  struct VertexTerm {  // the data pairs of one vertex, folded: sum W_p and sum W_p r_p
    M3 weight;
    V3 residual;
    bool used = false;
  };
  void AddDataPairs(const std::vector<V3>& deformed, const std::vector<Pair>& pairs, double w_plane,
                    double w_point);
  void AddVertexTerm(const Problem& p, const State& s, uint32_t v, const VertexTerm& term);
  void AddRegEdge(const Problem& p, const State& s, size_t edge, double w_reg, double w_iso);
  int BlockOf(uint32_t a, uint32_t b) const;  // a <= b

  size_t nodes_ = 0;
  std::vector<std::vector<std::pair<uint32_t, int>>> row_;  // row_[a]: (b >= a, block index)
  std::vector<Eigen::Matrix<double, 6, 6>> blocks_;
  std::vector<int> slot_block_;  // per vertex, q*q: block of (slot k1, slot k2), -1 for zero weight
  std::vector<int> edge_block_;  // per edge: block of (a, b)
  std::vector<VertexTerm> vertex_terms_;
  std::vector<uint32_t> used_vertices_;  // vertices with a term, in first-use order
  Eigen::VectorXd b_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt_;
  bool analysed_ = false;
};

// R_j <- exp(delta_theta_j) R_j, t_j <- t_j + delta_t_j.
State ApplyIncrement(const State& s, const Eigen::VectorXd& delta);

}  // namespace edmc::ed_internal
