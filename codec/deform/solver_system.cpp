// The linearised energy of the extractor D (method.md section 4): GT in double, the energy, and
// the sparse normal equations of one Gauss-Newton / Levenberg-Marquardt step. Rotations are
// updated on SO(3): R_j <- exp(dtheta_j) R_j, so d(R_j a)/d(dtheta_j) = -[R_j a]x.
//
// Speed: the data term dominates (every vertex, q^2/2 blocks of 6x6 each). It is assembled in
// fixed vertex chunks, each into its own copy of the blocks, merged in chunk order (so the sums
// do not depend on the thread count). The sparse matrix keeps one pattern for the whole GoF:
// values are written in place through a precomputed index, and the symbolic factorisation
// (ordering, elimination tree) is done once.
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>

#include "codec/core/parallel.h"
#include "codec/deform/solver_internal.h"
#include "codec/geometry/rotation.h"

namespace edmc::ed_internal {
namespace {

using Mat36 = Eigen::Matrix<double, 3, 6>;

// Deformed position of vertex v.
V3 DeformOne(const Problem& p, const State& s, uint32_t v) {
  const V3& x = p.x[v];
  V3 disp = V3::Zero();
  const Binding& binding = p.binding();
  const size_t base = size_t(v) * size_t(p.q());
  for (int k = 0; k < p.q(); ++k) {
    const uint32_t j = binding.node[base + k];
    const double w = binding.weight[base + k];
    const V3 local = x - p.g[j];
    disp += w * (s.r[j] * local - local + s.t[j]);
  }
  return x + disp;
}

// Sum over chunks of pairs, added in chunk order.
double DataEnergy(const Problem& p, const State& s, const std::vector<Pair>& pairs, double wpl, double wpt) {
  std::vector<double> part(ChunkCount(pairs.size(), kPairGrain), 0.0);
  ForEachChunk(pairs.size(), kPairGrain, [&](size_t c, size_t begin, size_t end) {
    double e = 0;
    for (size_t i = begin; i < end; ++i) {
      const Pair& pair = pairs[i];
      const V3 r = DeformOne(p, s, pair.vertex) - pair.point;
      const double rn = pair.normal.dot(r);
      e += wpl * rn * rn + wpt * r.squaredNorm();
    }
    part[c] = e;
  });
  double e = 0;
  for (double x : part) e += x;
  return e;
}

// The Sumner residual of directed edge a -> b, and the isometry residual of edge {a, b}.
V3 RegResidual(const Problem& p, const State& s, uint32_t a, uint32_t b) {
  return s.r[a] * (p.g[b] - p.g[a]) + p.g[a] + s.t[a] - p.g[b] - s.t[b];
}
double IsoResidual(const Problem& p, const State& s, size_t e) {
  const auto [a, b] = p.edges()[e];
  return ((p.g[a] + s.t[a]) - (p.g[b] + s.t[b])).norm() - p.rest_length[e];
}

}  // namespace

std::vector<V3> DeformAll(const Problem& p, const State& s) {
  std::vector<V3> out(p.x.size());
  ForEachChunk(out.size(), kVertexGrain, [&](size_t, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) out[v] = DeformOne(p, s, uint32_t(v));
  });
  return out;
}

std::vector<V3> DeformNormalsAll(const Problem& p, const State& s) {
  std::vector<V3> out(p.x.size());
  const Binding& binding = p.binding();
  const size_t q = size_t(p.q());
  ForEachChunk(out.size(), kVertexGrain, [&](size_t, size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) {
      V3 acc = V3::Zero();
      for (size_t k = 0; k < q; ++k)
        acc += double(binding.weight[v * q + k]) * (s.r[binding.node[v * q + k]] * p.normals[v]);
      const double len = acc.norm();
      out[v] = len > 0 ? V3(acc / len) : V3::Zero();
    }
  });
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
  const double ne = double(std::max<size_t>(p.edges().size(), 1));
  w.reg = reg / (2 * ne);  // two directed residuals per edge
  w.iso = iso / ne;
  return w;
}

double Energy(const Problem& p, const State& s, const Correspondences& c, const Weights& w) {
  double e = DataEnergy(p, s, c.s2t, w.plane_s2t, w.point_s2t) + DataEnergy(p, s, c.t2s, w.plane_t2s, w.point_t2s);
  for (size_t k = 0; k < p.edges().size(); ++k) {
    const auto [a, b] = p.edges()[k];
    e += w.reg * (RegResidual(p, s, a, b).squaredNorm() + RegResidual(p, s, b, a).squaredNorm());
    const double ri = IsoResidual(p, s, k);
    e += w.iso * ri * ri;
  }
  return e;
}

NormalEquations::NormalEquations(const GofData& gof) : nodes_(gof.node_count) {
  // The block pattern: diagonal, every pair of nodes sharing a vertex, every graph edge.
  const Binding& binding = *gof.binding;
  const size_t q = size_t(gof.q), nv = gof.vertex_count;
  std::vector<std::vector<uint32_t>> partners(nodes_);
  for (uint32_t a = 0; a < nodes_; ++a) partners[a].push_back(a);
  for (size_t v = 0; v < nv; ++v)
    for (size_t k1 = 0; k1 < q; ++k1)
      for (size_t k2 = 0; k2 < q; ++k2) {
        const uint32_t a = binding.node[v * q + k1], b = binding.node[v * q + k2];
        if (a < b && binding.weight[v * q + k1] > 0 && binding.weight[v * q + k2] > 0) partners[a].push_back(b);
      }
  for (const auto& [a, b] : gof.edges) partners[a].push_back(b);
  row_.resize(nodes_);
  for (uint32_t a = 0; a < nodes_; ++a) {
    auto& list = partners[a];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    for (uint32_t b : list) row_[a].emplace_back(b, int(blocks_.size())), blocks_.push_back(Mat66::Zero());
  }
  slot_block_.assign(nv * q * q, -1);
  for (size_t v = 0; v < nv; ++v)
    for (size_t k1 = 0; k1 < q; ++k1)
      for (size_t k2 = k1; k2 < q; ++k2) {
        if (!(binding.weight[v * q + k1] > 0 && binding.weight[v * q + k2] > 0)) continue;
        const uint32_t a = binding.node[v * q + k1], b = binding.node[v * q + k2];
        slot_block_[(v * q + k1) * q + k2] = BlockOf(std::min(a, b), std::max(a, b));
      }
  for (const auto& [a, b] : gof.edges) edge_block_.push_back(BlockOf(a, b));
  b_ = Eigen::VectorXd::Zero(Eigen::Index(6 * nodes_));
  vertex_terms_.resize(nv);
  vertex_used_.assign(nv, 0);

  // The lower triangle of H, once: entry (6b + i, 6a + j) of block (a, b), a <= b.
  const Eigen::Index n = Eigen::Index(6 * nodes_);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(blocks_.size() * 36);
  for (uint32_t a = 0; a < nodes_; ++a)
    for (const auto& [b, blk] : row_[a])
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          if (a != b || i >= j) triplets.emplace_back(Eigen::Index(6 * b + i), Eigen::Index(6 * a + j), 1.0);
  h_.resize(n, n);
  h_.setFromTriplets(triplets.begin(), triplets.end());
  h_.makeCompressed();
  auto index_of = [&](Eigen::Index row, Eigen::Index col) {
    const int* inner = h_.innerIndexPtr();
    const int* first = inner + h_.outerIndexPtr()[col];
    const int* last = inner + h_.outerIndexPtr()[col + 1];
    return int(std::lower_bound(first, last, int(row)) - inner);
  };
  value_at_.resize(blocks_.size());
  for (uint32_t a = 0; a < nodes_; ++a)
    for (const auto& [b, blk] : row_[a])
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {  // m(i, j) of block (a, b) is H(6a + i, 6b + j) = H(6b + j, 6a + i)
          int& at = value_at_[size_t(blk)][size_t(6 * i + j)];
          if (a != b) at = index_of(Eigen::Index(6 * b + j), Eigen::Index(6 * a + i));
          else at = i >= j ? index_of(Eigen::Index(6 * a + i), Eigen::Index(6 * a + j)) : -1;
        }
  diagonal_at_.resize(size_t(n));
  for (Eigen::Index k = 0; k < n; ++k) diagonal_at_[size_t(k)] = index_of(k, k);
  ldlt_.analyzePattern(h_);
}

int NormalEquations::BlockOf(uint32_t a, uint32_t b) const {
  const auto& list = row_[a];
  auto it = std::lower_bound(list.begin(), list.end(), std::make_pair(b, -1));
  return (it != list.end() && it->first == b) ? it->second : -1;
}

void NormalEquations::FoldDataPairs(const std::vector<V3>& deformed, const std::vector<Pair>& pairs,
                                    double w_plane, double w_point) {
  // Every pair on vertex v has the same Jacobian J_v, so sum_p J_v^T W_p J_v = J_v^T (sum_p W_p) J_v:
  // pairs are first folded into one 3x3 weight and one weighted residual per vertex.
  for (const Pair& pair : pairs) {
    const M3 weight = w_plane * pair.normal * pair.normal.transpose() + w_point * M3::Identity();
    VertexTerm& term = vertex_terms_[pair.vertex];
    if (!vertex_used_[pair.vertex]) {
      term = {M3::Zero(), V3::Zero()};
      vertex_used_[pair.vertex] = 1;
      used_vertices_.push_back(pair.vertex);
    }
    term.weight += weight;
    term.residual += weight * (deformed[pair.vertex] - pair.point);
  }
}

void NormalEquations::AddVertexTerm(const Problem& p, const State& s, uint32_t v, const VertexTerm& term,
                                    Partial& out) const {
  // J_k = w_k [A_k | I] with A_k = -[a_k]x, a_k = R_j (x - g_j). With P_k = W A_k:
  //   J_k1^T W J_k2 = w1 w2 [[A_k1^T P_k2, P_k1^T], [P_k2, W]],  A^T M = [a]x M (cross with columns),
  //   J_k^T W r = w_k [a_k x (W r); W r].
  const Binding& binding = p.binding();
  const size_t q = size_t(p.q()), base = size_t(v) * q;
  std::array<V3, kMaxQ> arms;
  std::array<M3, kMaxQ> pw;
  for (size_t k = 0; k < q; ++k) {
    const uint32_t j = binding.node[base + k];
    arms[k] = s.r[j] * (p.x[v] - p.g[j]);
    pw[k] = -(term.weight * Skew(arms[k]));
    const double w = binding.weight[base + k];
    if (w > 0) {
      out.b.segment<3>(6 * Eigen::Index(j)) += w * arms[k].cross(term.residual);
      out.b.segment<3>(6 * Eigen::Index(j) + 3) += w * term.residual;
    }
  }
  for (size_t k1 = 0; k1 < q; ++k1)
    for (size_t k2 = k1; k2 < q; ++k2) {
      const int blk = slot_block_[(base + k1) * q + k2];
      if (blk < 0) continue;
      const double ww = double(binding.weight[base + k1]) * double(binding.weight[base + k2]);
      M3 top_left;
      for (int c = 0; c < 3; ++c) top_left.col(c) = arms[k1].cross(V3(pw[k2].col(c)));
      Mat66 c;
      c.topLeftCorner<3, 3>() = top_left;
      c.topRightCorner<3, 3>() = pw[k1].transpose();
      c.bottomLeftCorner<3, 3>() = pw[k2];
      c.bottomRightCorner<3, 3>() = term.weight;
      // The block is stored for (smaller node, larger node); transpose when the slots are reversed.
      if (binding.node[base + k1] <= binding.node[base + k2]) out.blocks[size_t(blk)] += ww * c;
      else out.blocks[size_t(blk)] += ww * c.transpose();
    }
}

void NormalEquations::AddRegEdge(const Problem& p, const State& s, size_t edge, double w_reg, double w_iso) {
  const auto [a, b] = p.edges()[edge];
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
  const std::vector<V3> deformed = DeformAll(p, s);
  FoldDataPairs(deformed, c.s2t, w.plane_s2t, w.point_s2t);
  FoldDataPairs(deformed, c.t2s, w.plane_t2s, w.point_t2s);
  const size_t chunks = ChunkCount(used_vertices_.size(), kVertexGrain);
  partials_.resize(std::max<size_t>(chunks, 1));
  ForEachChunk(used_vertices_.size(), kVertexGrain, [&](size_t chunk, size_t begin, size_t end) {
    Partial& part = partials_[chunk];
    part.blocks.assign(blocks_.size(), Mat66::Zero());
    part.b = Eigen::VectorXd::Zero(Eigen::Index(6 * nodes_));
    for (size_t i = begin; i < end; ++i) AddVertexTerm(p, s, used_vertices_[i], vertex_terms_[used_vertices_[i]], part);
  });
  for (Mat66& m : blocks_) m.setZero();
  b_.setZero();
  for (size_t chunk = 0; chunk < chunks; ++chunk) {  // chunk order: independent of the threads
    const Partial& part = partials_[chunk];
    for (size_t k = 0; k < blocks_.size(); ++k) blocks_[k] += part.blocks[k];
    b_ += part.b;
  }
  for (uint32_t v : used_vertices_) vertex_used_[v] = 0;
  used_vertices_.clear();
  for (size_t e = 0; e < p.edges().size(); ++e) AddRegEdge(p, s, e, w.reg, w.iso);
}

Expected<Eigen::VectorXd> NormalEquations::Solve(double lambda) {
  const Eigen::Index n = Eigen::Index(6 * nodes_);
  // Marquardt damping scales with each unknown's own curvature; the floor keeps nodes that no
  // term constrains (no data, rotation about a lone edge) positive definite.
  double mean_diag = 0;
  for (uint32_t a = 0; a < nodes_; ++a) mean_diag += blocks_[size_t(row_[a].front().second)].trace();
  mean_diag = std::max(mean_diag / double(n), 1e-30);
  double* values = h_.valuePtr();
  for (size_t blk = 0; blk < blocks_.size(); ++blk) {
    const Mat66& m = blocks_[blk];
    const std::array<int, 36>& at = value_at_[blk];
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        if (at[size_t(6 * i + j)] >= 0) values[at[size_t(6 * i + j)]] = m(i, j);
  }
  for (uint32_t a = 0; a < nodes_; ++a) {
    const Mat66& m = blocks_[size_t(row_[a].front().second)];
    for (int i = 0; i < 6; ++i)
      values[diagonal_at_[size_t(6 * a + i)]] += lambda * std::max(m(i, i), 1e-6 * mean_diag) + 1e-12 * mean_diag;
  }
  ldlt_.factorize(h_);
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
