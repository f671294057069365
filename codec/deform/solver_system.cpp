// The linearised energy of the extractor D (method.md section 4): GT in double, the energy, and
// the sparse normal equations of one Gauss-Newton / Levenberg-Marquardt step. Rotations are
// updated on SO(3): R_j <- exp(dtheta_j) R_j, so d(R_j a)/d(dtheta_j) = -[R_j a]x.
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>

#include "codec/deform/solver_internal.h"
#include "codec/geometry/rotation.h"

namespace edmc::ed_internal {
namespace {

using Mat36 = Eigen::Matrix<double, 3, 6>;
using Mat66 = Eigen::Matrix<double, 6, 6>;

// Deformed position of vertex v; also returns a_k = R_j (x - g_j) per slot when asked.
V3 DeformOne(const Problem& p, const State& s, uint32_t v, V3* arms) {
  const V3& x = p.x[v];
  V3 disp = V3::Zero();
  const size_t base = size_t(v) * size_t(p.q);
  for (int k = 0; k < p.q; ++k) {
    const uint32_t j = p.binding->node[base + k];
    const double w = p.binding->weight[base + k];
    const V3 local = x - p.g[j];
    const V3 arm = s.r[j] * local;
    if (arms) arms[k] = arm;
    disp += w * (arm - local + s.t[j]);
  }
  return x + disp;
}

double DataEnergy(const Problem& p, const State& s, const std::vector<Pair>& pairs, double wpl, double wpt) {
  double e = 0;
  for (const Pair& pair : pairs) {
    const V3 r = DeformOne(p, s, pair.vertex, nullptr) - pair.point;
    const double rn = pair.normal.dot(r);
    e += wpl * rn * rn + wpt * r.squaredNorm();
  }
  return e;
}

// The Sumner residual of directed edge a -> b, and the isometry residual of edge {a, b}.
V3 RegResidual(const Problem& p, const State& s, uint32_t a, uint32_t b) {
  return s.r[a] * (p.g[b] - p.g[a]) + p.g[a] + s.t[a] - p.g[b] - s.t[b];
}
double IsoResidual(const Problem& p, const State& s, size_t e) {
  const auto [a, b] = p.edges[e];
  return ((p.g[a] + s.t[a]) - (p.g[b] + s.t[b])).norm() - p.rest_length[e];
}

}  // namespace

std::vector<V3> DeformAll(const Problem& p, const State& s) {
  std::vector<V3> out(p.x.size());
  for (uint32_t v = 0; v < p.x.size(); ++v) out[v] = DeformOne(p, s, v, nullptr);
  return out;
}

std::vector<V3> DeformNormalsAll(const Problem& p, const State& s) {
  std::vector<V3> out(p.x.size());
  for (size_t v = 0; v < p.x.size(); ++v) {
    V3 acc = V3::Zero();
    for (int k = 0; k < p.q; ++k) {
      const size_t slot = v * size_t(p.q) + size_t(k);
      acc += double(p.binding->weight[slot]) * (s.r[p.binding->node[slot]] * p.normals[v]);
    }
    const double len = acc.norm();
    out[v] = len > 0 ? V3(acc / len) : V3::Zero();
  }
  return out;
}

Weights StageWeights(const Problem& p, const Correspondences& c, double plane, double point, double t2s,
                     double reg, double iso) {
  Weights w;
  const double ns = double(std::max<size_t>(c.s2t.size(), 1)), nt = double(std::max<size_t>(c.t2s.size(), 1));
  w.plane_s2t = plane / ns;
  w.point_s2t = point / ns;
  w.plane_t2s = t2s * plane / nt;
  w.point_t2s = t2s * point / nt;
  const double ne = double(std::max<size_t>(p.edges.size(), 1));
  w.reg = reg / (2 * ne);  // two directed residuals per edge
  w.iso = iso / ne;
  return w;
}

double Energy(const Problem& p, const State& s, const Correspondences& c, const Weights& w) {
  double e = DataEnergy(p, s, c.s2t, w.plane_s2t, w.point_s2t) + DataEnergy(p, s, c.t2s, w.plane_t2s, w.point_t2s);
  for (size_t k = 0; k < p.edges.size(); ++k) {
    const auto [a, b] = p.edges[k];
    e += w.reg * (RegResidual(p, s, a, b).squaredNorm() + RegResidual(p, s, b, a).squaredNorm());
    const double ri = IsoResidual(p, s, k);
    e += w.iso * ri * ri;
  }
  return e;
}

NormalEquations::NormalEquations(const Problem& p) : nodes_(p.g.size()) {
  // The block pattern: diagonal, every pair of nodes sharing a vertex, every graph edge.
  std::vector<std::vector<uint32_t>> partners(nodes_);
  for (uint32_t a = 0; a < nodes_; ++a) partners[a].push_back(a);
  const size_t q = size_t(p.q);
  for (size_t v = 0; v < p.x.size(); ++v)
    for (size_t k1 = 0; k1 < q; ++k1)
      for (size_t k2 = 0; k2 < q; ++k2) {
        const uint32_t a = p.binding->node[v * q + k1], b = p.binding->node[v * q + k2];
        if (a < b && p.binding->weight[v * q + k1] > 0 && p.binding->weight[v * q + k2] > 0) partners[a].push_back(b);
      }
  for (const auto& [a, b] : p.edges) partners[a].push_back(b);
  row_.resize(nodes_);
  for (uint32_t a = 0; a < nodes_; ++a) {
    auto& list = partners[a];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    for (uint32_t b : list) row_[a].emplace_back(b, int(blocks_.size())), blocks_.push_back(Mat66::Zero());
  }
  slot_block_.assign(p.x.size() * q * q, -1);
  for (size_t v = 0; v < p.x.size(); ++v)
    for (size_t k1 = 0; k1 < q; ++k1)
      for (size_t k2 = k1; k2 < q; ++k2) {
        if (!(p.binding->weight[v * q + k1] > 0 && p.binding->weight[v * q + k2] > 0)) continue;
        const uint32_t a = p.binding->node[v * q + k1], b = p.binding->node[v * q + k2];
        slot_block_[(v * q + k1) * q + k2] = BlockOf(std::min(a, b), std::max(a, b));
      }
  for (const auto& [a, b] : p.edges) edge_block_.push_back(BlockOf(a, b));
  b_ = Eigen::VectorXd::Zero(Eigen::Index(6 * nodes_));
  vertex_terms_.resize(p.x.size());
}

int NormalEquations::BlockOf(uint32_t a, uint32_t b) const {
  const auto& list = row_[a];
  auto it = std::lower_bound(list.begin(), list.end(), std::make_pair(b, -1));
  return (it != list.end() && it->first == b) ? it->second : -1;
}

void NormalEquations::AddDataPairs(const std::vector<V3>& deformed, const std::vector<Pair>& pairs,
                                   double w_plane, double w_point) {
  // Every pair on vertex v has the same Jacobian J_v, so sum_p J_v^T W_p J_v = J_v^T (sum_p W_p) J_v:
  // pairs are first folded into one 3x3 weight and one weighted residual per vertex.
  for (const Pair& pair : pairs) {
    const M3 weight = w_plane * pair.normal * pair.normal.transpose() + w_point * M3::Identity();
    VertexTerm& term = vertex_terms_[pair.vertex];
    if (!term.used) {
      term = {M3::Zero(), V3::Zero(), true};
      used_vertices_.push_back(pair.vertex);
    }
    term.weight += weight;
    term.residual += weight * (deformed[pair.vertex] - pair.point);
  }
}

void NormalEquations::AddVertexTerm(const Problem& p, const State& s, uint32_t v, const VertexTerm& term) {
  // J_k = w_k [A_k | I] with A_k = -[a_k]x, a_k = R_j (x - g_j). With P_k = W A_k:
  //   J_k1^T W J_k2 = w1 w2 [[A_k1^T P_k2, P_k1^T], [P_k2, W]],  A^T M = [a]x M (cross with columns),
  //   J_k^T W r = w_k [a_k x (W r); W r].
  const size_t q = size_t(p.q), base = size_t(v) * q;
  std::array<V3, kMaxQ> arms;
  std::array<M3, kMaxQ> pw;
  for (size_t k = 0; k < q; ++k) {
    const uint32_t j = p.binding->node[base + k];
    arms[k] = s.r[j] * (p.x[v] - p.g[j]);
    pw[k] = -(term.weight * Skew(arms[k]));
    const double w = p.binding->weight[base + k];
    if (w > 0) {
      b_.segment<3>(6 * Eigen::Index(j)) += w * arms[k].cross(term.residual);
      b_.segment<3>(6 * Eigen::Index(j) + 3) += w * term.residual;
    }
  }
  for (size_t k1 = 0; k1 < q; ++k1)
    for (size_t k2 = k1; k2 < q; ++k2) {
      const int blk = slot_block_[(base + k1) * q + k2];
      if (blk < 0) continue;
      const double ww = double(p.binding->weight[base + k1]) * double(p.binding->weight[base + k2]);
      M3 top_left;
      for (int c = 0; c < 3; ++c) top_left.col(c) = arms[k1].cross(V3(pw[k2].col(c)));
      Mat66 c;
      c.topLeftCorner<3, 3>() = top_left;
      c.topRightCorner<3, 3>() = pw[k1].transpose();
      c.bottomLeftCorner<3, 3>() = pw[k2];
      c.bottomRightCorner<3, 3>() = term.weight;
      // The block is stored for (smaller node, larger node); transpose when the slots are reversed.
      if (p.binding->node[base + k1] <= p.binding->node[base + k2]) blocks_[size_t(blk)] += ww * c;
      else blocks_[size_t(blk)] += ww * c.transpose();
    }
}

void NormalEquations::AddRegEdge(const Problem& p, const State& s, size_t edge, double w_reg, double w_iso) {
  const auto [a, b] = p.edges[edge];
  Mat66& haa = blocks_[size_t(row_[a].front().second)];
  Mat66& hbb = blocks_[size_t(row_[b].front().second)];
  Mat66& hab = blocks_[size_t(edge_block_[edge])];
  // Directed residual i -> k: J_i = [-[R_i d]x | I], J_k = [0 | -I].
  auto directed = [&](uint32_t i, uint32_t k, Mat66& hii, Mat66& hkk, bool i_first) {
    const V3 r = RegResidual(p, s, i, k);
    Mat36 ji, jk = Mat36::Zero();
    ji.leftCols<3>() = -Skew(s.r[i] * (p.g[k] - p.g[i]));
    ji.rightCols<3>() = M3::Identity();
    jk.rightCols<3>() = -M3::Identity();
    hii += w_reg * ji.transpose() * ji;
    hkk += w_reg * jk.transpose() * jk;
    const Mat66 cross = w_reg * ji.transpose() * jk;
    hab += i_first ? cross : Mat66(cross.transpose());
    b_.segment<6>(6 * Eigen::Index(i)) += w_reg * ji.transpose() * r;
    b_.segment<6>(6 * Eigen::Index(k)) += w_reg * jk.transpose() * r;
  };
  directed(a, b, haa, hbb, true);
  directed(b, a, hbb, haa, false);
  // Isometry: r = |p_a - p_b| - rest, dr/dt_a = u^T, dr/dt_b = -u^T.
  const V3 u = (p.g[a] + s.t[a]) - (p.g[b] + s.t[b]);
  const double len = u.norm();
  if (w_iso > 0 && len > 0) {
    const V3 dir = u / len;
    const double r = len - p.rest_length[edge];
    const M3 outer = w_iso * dir * dir.transpose();
    haa.bottomRightCorner<3, 3>() += outer;
    hbb.bottomRightCorner<3, 3>() += outer;
    hab.bottomRightCorner<3, 3>() -= outer;
    b_.segment<3>(6 * Eigen::Index(a) + 3) += w_iso * r * dir;
    b_.segment<3>(6 * Eigen::Index(b) + 3) -= w_iso * r * dir;
  }
}

void NormalEquations::Assemble(const Problem& p, const State& s, const Correspondences& c, const Weights& w) {
  for (Mat66& m : blocks_) m.setZero();
  b_.setZero();
  const std::vector<V3> deformed = DeformAll(p, s);
  AddDataPairs(deformed, c.s2t, w.plane_s2t, w.point_s2t);
  AddDataPairs(deformed, c.t2s, w.plane_t2s, w.point_t2s);
  for (uint32_t v : used_vertices_) {
    AddVertexTerm(p, s, v, vertex_terms_[v]);
    vertex_terms_[v].used = false;
  }
  used_vertices_.clear();
  for (size_t e = 0; e < p.edges.size(); ++e) AddRegEdge(p, s, e, w.reg, w.iso);
}

Expected<Eigen::VectorXd> NormalEquations::Solve(double lambda) {
  const Eigen::Index n = Eigen::Index(6 * nodes_);
  // Marquardt damping scales with each unknown's own curvature; the floor keeps nodes that no
  // term constrains (no data, rotation about a lone edge) positive definite.
  double mean_diag = 0;
  for (uint32_t a = 0; a < nodes_; ++a) mean_diag += blocks_[size_t(row_[a].front().second)].trace();
  mean_diag = std::max(mean_diag / double(n), 1e-30);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(blocks_.size() * 36);
  for (uint32_t a = 0; a < nodes_; ++a)
    for (const auto& [b, blk] : row_[a]) {
      const Mat66& m = blocks_[size_t(blk)];
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
          if (a == b && i < j) continue;
          // Lower triangle: row in block b, column in block a.
          double v = a == b ? m(i, j) : m(j, i);
          if (a == b && i == j) v += lambda * std::max(m(i, i), 1e-6 * mean_diag) + 1e-12 * mean_diag;
          triplets.emplace_back(Eigen::Index(6 * b + i), Eigen::Index(6 * a + j), v);
        }
    }
  Eigen::SparseMatrix<double> h(n, n);
  h.setFromTriplets(triplets.begin(), triplets.end());
  if (!analysed_) {
    ldlt_.analyzePattern(h);
    analysed_ = true;
  }
  ldlt_.factorize(h);
  if (ldlt_.info() != Eigen::Success) return InternalError("solver: the normal equations could not be factorised");
  Eigen::VectorXd delta = ldlt_.solve(-b_);
  if (ldlt_.info() != Eigen::Success || !delta.allFinite())
    return InternalError("solver: the linear solve gave a non-finite step");
  return delta;
}

State ApplyIncrement(const State& s, const Eigen::VectorXd& delta) {
  State out = s;
  for (size_t j = 0; j < s.r.size(); ++j) {
    out.r[j] = RotationFromVectorD(delta.segment<3>(Eigen::Index(6 * j))) * s.r[j];
    out.t[j] += delta.segment<3>(Eigen::Index(6 * j + 3));
  }
  return out;
}

}  // namespace edmc::ed_internal
