// AABB tree and exact point-triangle distance (see bvh.h for the references).
#include "codec/geometry/bvh.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "codec/core/parallel.h"

namespace edmc {
namespace {

using bvh_internal::Node;
using bvh_internal::PackedTriangle;

// ---------------------------------------------------------------------------------------------
// Point-triangle, in the frame of corner a: the barycentric weights (v, w) of b and c of the
// closest point to p. Templated so the tree's inner loop runs in float and the final answer can
// be recomputed in double.

template <typename S>
using V3 = Eigen::Matrix<S, 3, 1>;

template <typename S>
struct EdgeWeights {
  S v, w;  // point = a + v * ab + w * ac
};

template <typename S>
S SegmentParameter(const V3<S>& from_start, const V3<S>& dir) {
  S len2 = dir.dot(dir);
  if (!(len2 > 0)) return 0;  // zero-length edge: its start is the whole edge
  return std::clamp(from_start.dot(dir) / len2, S(0), S(1));
}

// Used for degenerate triangles and when rounding lets a point slip between Ericson's region
// tests: the closest point then lies on one of the three edges.
template <typename S>
EdgeWeights<S> ClosestOnEdges(const V3<S>& ap, const V3<S>& ab, const V3<S>& ac) {
  S t_ab = SegmentParameter<S>(ap, ab);
  S t_ac = SegmentParameter<S>(ap, ac);
  V3<S> bc = ac - ab;
  S t_bc = SegmentParameter<S>(ap - ab, bc);
  std::array<EdgeWeights<S>, 3> cand = {{{t_ab, 0}, {0, t_ac}, {1 - t_bc, t_bc}}};
  EdgeWeights<S> best = cand[0];
  S best_d2 = std::numeric_limits<S>::infinity();
  for (const auto& c : cand) {
    S d2 = (ap - c.v * ab - c.w * ac).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = c;
  }
  return best;
}

template <typename S>
EdgeWeights<S> ClosestWeights(const V3<S>& ap, const V3<S>& ab, const V3<S>& ac) {
  S d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {0, 0};  // vertex a
  V3<S> bp = ap - ab;
  S d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {1, 0};  // vertex b
  S vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {d1 / (d1 - d3), 0};  // edge ab
  V3<S> cp = ap - ac;
  S d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {0, 1};  // vertex c
  S vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {0, d2 / (d2 - d6)};  // edge ac
  S va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {  // edge bc
    S w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {1 - w, w};
  }
  // Face interior. In exact arithmetic va, vb, vc > 0 here; otherwise the triangle is
  // degenerate or p sits on a region boundary, and the edges give the right answer.
  S sum = va + vb + vc;
  if (!(va >= 0 && vb >= 0 && vc >= 0 && sum > 0)) return ClosestOnEdges<S>(ap, ab, ac);
  return {vb / sum, vc / sum};
}

V3<double> ToDouble(const Vec3& v) { return v.cast<double>(); }

// The closest point evaluated in double, with its distance taken from the residual in a's frame
// (not from the rounded point, which would lose the digits of a small distance).
struct ExactResult {
  Vec3 point, barycentric;
  float distance;
};

ExactResult ExactClosest(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  V3<double> da = ToDouble(a), ab = ToDouble(b) - da, ac = ToDouble(c) - da;
  V3<double> ap = ToDouble(p) - da;
  EdgeWeights<double> e = ClosestWeights<double>(ap, ab, ac);
  ExactResult r;
  r.point = (da + e.v * ab + e.w * ac).cast<float>();
  // 1 - v - w can round to -1e-17 on edge bc; weights are promised non-negative.
  r.barycentric = Vec3(float(std::max(0.0, 1 - e.v - e.w)), float(e.v), float(e.w));
  r.distance = static_cast<float>((ap - e.v * ab - e.w * ac).norm());
  return r;
}

// ---------------------------------------------------------------------------------------------
// Tree construction: binned SAH over triangle centroids.

constexpr int kBins = 12;
constexpr uint32_t kMaxLeafSize = 8;    // a leaf never holds more (unless all centroids coincide)
constexpr uint32_t kMinSplitSize = 3;   // ranges this small always become leaves
constexpr int kMaxSahDepth = 40;        // deeper than this, split by count: bounds the depth
constexpr float kTraversalCost = 1.0f;  // relative to one triangle test
constexpr uint32_t kMidpointSplitSize = 1024;  // ranges up to this split at the middle (see ChooseSplit)

struct BuildTri {
  Aabb box;
  Vec3 centroid;
  uint32_t face;
};

float HalfArea(const Aabb& b) {
  if (!b.valid()) return 0;
  Vec3 e = b.extent();
  return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
}

struct Split {
  int axis = -1;
  int bin = 0;  // triangles in bins [0, bin] go left
  float cost = std::numeric_limits<float>::infinity();
};

int BinOf(float c, float lo, float scale) {
  return std::clamp(static_cast<int>((c - lo) * scale), 0, kBins - 1);
}

float BinScale(const Aabb& cbox, int axis) {
  float extent = cbox.max[axis] - cbox.min[axis];
  return extent > 0 ? kBins * (1.0f - 1e-6f) / extent : 0.0f;
}

// The cheapest split over the three axes (ties keep the earlier axis, then the earlier bin). One
// pass over the triangles bins all three axes: the build is a large share of the encoder's time.
Split BestSplit(const std::vector<BuildTri>& tris, uint32_t begin, uint32_t end, const Aabb& cbox) {
  float scale[3];
  for (int axis = 0; axis < 3; ++axis) scale[axis] = BinScale(cbox, axis);
  std::array<std::array<Aabb, kBins>, 3> box;
  std::array<std::array<uint32_t, kBins>, 3> count{};
  for (uint32_t i = begin; i < end; ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      if (scale[axis] == 0) continue;
      const int b = BinOf(tris[i].centroid[axis], cbox.min[axis], scale[axis]);
      box[axis][b].extend(tris[i].box);
      ++count[axis][b];
    }
  }
  Split split;
  for (int axis = 0; axis < 3; ++axis) {
    if (scale[axis] == 0) continue;
    // Sweep from the right to get the cost of every right side, then from the left.
    std::array<float, kBins> right_cost{};
    Aabb acc;
    uint32_t n = 0;
    for (int b = kBins - 1; b > 0; --b) {
      acc.extend(box[axis][b]);
      n += count[axis][b];
      right_cost[b] = HalfArea(acc) * n;
    }
    acc = Aabb();
    n = 0;
    for (int b = 0; b < kBins - 1; ++b) {
      acc.extend(box[axis][b]);
      n += count[axis][b];
      if (n == 0 || n == end - begin) continue;  // both sides must hold triangles
      const float cost = HalfArea(acc) * n + right_cost[b + 1];
      if (cost < split.cost) split = {axis, b, cost};
    }
  }
  return split;
}

// In-place two-way partition written out so the order does not depend on the standard library.
uint32_t PartitionRange(std::vector<BuildTri>& tris, uint32_t begin, uint32_t end, const Split& s,
                        const Aabb& cbox) {
  float scale = BinScale(cbox, s.axis);
  auto goes_left = [&](const BuildTri& t) {
    return BinOf(t.centroid[s.axis], cbox.min[s.axis], scale) <= s.bin;
  };
  uint32_t i = begin, j = end;
  while (i < j) {
    if (goes_left(tris[i])) {
      ++i;
    } else {
      std::swap(tris[i], tris[--j]);
    }
  }
  return i;
}

class Builder {
 public:
  Builder(std::vector<BuildTri>& tris, std::vector<Node>& nodes)
      : tris_(tris), nodes_(nodes) {}

  // Sets the node's box and returns where its right half starts, or `begin` when it became a leaf.
  uint32_t SplitNode(uint32_t node, uint32_t begin, uint32_t end, int depth) {
    Aabb box, cbox;
    for (uint32_t i = begin; i < end; ++i) {
      box.extend(tris_[i].box);
      cbox.extend(tris_[i].centroid);
    }
    SetBox(node, box);
    const uint32_t mid = ChooseSplit(begin, end, depth, box, cbox);
    if (mid == begin) MakeLeaf(node, begin, end);
    return mid;
  }

  void Build(uint32_t node, uint32_t begin, uint32_t end, int depth) {
    const uint32_t mid = SplitNode(node, begin, end, depth);
    if (mid == begin) return;
    uint32_t left = static_cast<uint32_t>(nodes_.size());
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[node].first = left;
    nodes_[node].count = 0;
    Build(left, begin, mid, depth + 1);
    Build(left + 1, mid, end, depth + 1);
  }

 private:
  // Returns where the right half starts, or `begin` for "make a leaf".
  uint32_t ChooseSplit(uint32_t begin, uint32_t end, int depth, const Aabb& box,
                       const Aabb& cbox) {
    uint32_t n = end - begin;
    if (n < kMinSplitSize) return begin;
    bool same_centroids = !(cbox.extent().array() > 0).any();
    if (depth >= kMaxSahDepth || same_centroids) {
      // Rare: a long thin chain or a stack of identical triangles. Halving by count keeps the
      // depth logarithmic from here on, so the traversal stack cannot overflow.
      return n <= kMaxLeafSize && same_centroids ? begin : begin + n / 2;
    }
    if (n > kMaxLeafSize && n <= kMidpointSplitSize) {
      // Small ranges: the middle of the centroids' longest side, no cost evaluation. The SAH
      // pays at the top of the tree; below this its binning is most of the build's time.
      const Vec3 e = cbox.extent();
      const int axis = e.x() >= e.y() && e.x() >= e.z() ? 0 : e.y() >= e.z() ? 1 : 2;
      const uint32_t mid = PartitionRange(tris_, begin, end, {axis, kBins / 2 - 1, 0}, cbox);
      if (mid != begin && mid != end) return mid;
    }
    const Split split = BestSplit(tris_, begin, end, cbox);
    float leaf_cost = HalfArea(box) * n;
    float split_cost = kTraversalCost * HalfArea(box) + split.cost;
    if (split.axis < 0) return begin + n / 2;
    if (n <= kMaxLeafSize && leaf_cost <= split_cost) return begin;
    return PartitionRange(tris_, begin, end, split, cbox);
  }

  void SetBox(uint32_t node, const Aabb& box) {
    for (int k = 0; k < 3; ++k) {
      nodes_[node].lo[k] = box.min[k];
      nodes_[node].hi[k] = box.max[k];
    }
  }

  void MakeLeaf(uint32_t node, uint32_t begin, uint32_t end) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
  }

  std::vector<BuildTri>& tris_;
  std::vector<Node>& nodes_;
};

// The tree of tris[begin, end) as its own node array (its root first). The top levels of large
// trees build their two halves concurrently (the halves own disjoint ranges of `tris`); where
// they split depends on the triangles alone, so the tree is the same for any thread count. The
// build is a quarter of a P-frame's encode time (one tree per frame and per edit tried).
constexpr int kParallelDepth = 4;            // up to 16 subtrees built at once
constexpr uint32_t kParallelMinSize = 8192;  // smaller ranges are not worth a task

// [root, left subtree, right subtree] as one array: the children pair sits right after the root
// (a node's children are `first` and `first + 1`), the rest of each subtree follows, re-indexed.
std::vector<Node> Join(const Node& root, const std::vector<Node>& left, const std::vector<Node>& right) {
  std::vector<Node> out;
  out.reserve(1 + left.size() + right.size());
  out.push_back(root);
  out[0].first = 1;
  out[0].count = 0;
  const uint32_t left_base = 3, right_base = left_base + uint32_t(left.size()) - 1;
  auto moved = [](Node n, uint32_t base) {  // local index i >= 1 goes to base + i - 1
    if (n.count == 0) n.first = base + n.first - 1;
    return n;
  };
  out.push_back(moved(left[0], left_base));
  out.push_back(moved(right[0], right_base));
  for (size_t i = 1; i < left.size(); ++i) out.push_back(moved(left[i], left_base));
  for (size_t i = 1; i < right.size(); ++i) out.push_back(moved(right[i], right_base));
  return out;
}

std::vector<Node> BuildTree(std::vector<BuildTri>& tris, uint32_t begin, uint32_t end, int depth) {
  std::vector<Node> nodes(1);
  Builder builder(tris, nodes);
  if (depth >= kParallelDepth || end - begin < kParallelMinSize) {
    nodes.reserve(2 * size_t(end - begin));  // a binary tree of <= n leaves has < 2n nodes
    builder.Build(0, begin, end, depth);
    return nodes;
  }
  const uint32_t mid = builder.SplitNode(0, begin, end, depth);
  if (mid == begin) return nodes;
  std::vector<Node> half[2];
  ForEachChunk(2, 1, [&](size_t c, size_t, size_t) {
    half[c] = c == 0 ? BuildTree(tris, begin, mid, depth + 1) : BuildTree(tris, mid, end, depth + 1);
  });
  return Join(nodes[0], half[0], half[1]);
}

bool UsableFace(const Mesh& mesh, const Face& f) {
  for (uint32_t v : f) {
    if (v >= mesh.positions.size() || !mesh.positions[v].allFinite()) return false;
  }
  return true;
}

std::vector<BuildTri> CollectTriangles(const Mesh& mesh) {
  std::vector<BuildTri> tris;
  tris.reserve(mesh.faces.size());
  for (uint32_t i = 0; i < mesh.faces.size(); ++i) {
    const Face& f = mesh.faces[i];
    if (!UsableFace(mesh, f)) continue;
    BuildTri t;
    for (uint32_t v : f) t.box.extend(mesh.positions[v]);
    t.centroid = t.box.center();
    t.face = i;
    tris.push_back(t);
  }
  return tris;
}

// ---------------------------------------------------------------------------------------------
// Query helpers.

inline float BoxDistance2(const Node& n, const Vec3& q) {
  float d2 = 0;
  for (int k = 0; k < 3; ++k) {
    float d = std::max(std::max(n.lo[k] - q[k], q[k] - n.hi[k]), 0.0f);
    d2 += d * d;
  }
  return d2;
}

inline float TriangleDistance2(const PackedTriangle& t, const Vec3& q) {
  Vec3 ap = q - t.a;
  EdgeWeights<float> e = ClosestWeights<float>(ap, t.ab, t.ac);
  return (ap - e.v * t.ab - e.w * t.ac).squaredNorm();
}

// Depth is bounded by kMaxSahDepth plus log2 of the face count; one entry per level suffices.
constexpr int kStackSize = kMaxSahDepth + 34;

}  // namespace

Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                            Vec3* barycentric) {
  ExactResult r = ExactClosest(p, a, b, c);
  if (barycentric) *barycentric = r.barycentric;
  return r.point;
}

TriangleBvh::TriangleBvh(const Mesh& mesh) : mesh_(mesh) {
  std::vector<BuildTri> tris = CollectTriangles(mesh_);
  if (tris.empty()) return;
  nodes_ = BuildTree(tris, 0, static_cast<uint32_t>(tris.size()), 0);
  nodes_.shrink_to_fit();
  packed_.reserve(tris.size());
  packed_face_.reserve(tris.size());
  for (const BuildTri& t : tris) {
    const Face& f = mesh_.faces[t.face];
    const Vec3& a = mesh_.positions[f[0]];
    packed_.push_back({a, mesh_.positions[f[1]] - a, mesh_.positions[f[2]] - a});
    packed_face_.push_back(t.face);
  }
}

ClosestHit TriangleBvh::Closest(const Vec3& query, float max_distance) const {
  if (nodes_.empty() || !query.allFinite() || !(max_distance >= 0)) return {};
  float best = max_distance * max_distance;
  uint32_t best_index = UINT32_MAX;
  struct Entry {
    uint32_t node;
    float d2;
  };
  Entry stack[kStackSize];
  int sp = 0;
  if (BoxDistance2(nodes_[0], query) <= best) stack[sp++] = {0, 0.0f};
  while (sp > 0) {
    Entry e = stack[--sp];
    if (e.d2 > best) continue;  // a closer triangle was found since this was pushed
    const Node* n = &nodes_[e.node];
    while (n->count == 0) {  // descend, nearer child first, pushing the farther one
      uint32_t near = n->first, far = n->first + 1;
      float d_near = BoxDistance2(nodes_[near], query), d_far = BoxDistance2(nodes_[far], query);
      if (d_far < d_near) std::swap(near, far), std::swap(d_near, d_far);
      if (d_far <= best) stack[sp++] = {far, d_far};
      if (d_near > best) break;
      n = &nodes_[near];
    }
    if (n->count == 0) continue;
    for (uint32_t i = n->first, end = n->first + n->count; i < end; ++i) {
      float d2 = TriangleDistance2(packed_[i], query);
      // `<=` only for the first hit, so a triangle exactly at max_distance counts as found.
      if (d2 < best || (d2 == best && best_index == UINT32_MAX)) best = d2, best_index = i;
    }
  }
  if (best_index == UINT32_MAX) return {};
  // Recompute the winner in double from the original corners: the float residual loses
  // relative precision when the distance is far below the size of the coordinates.
  ClosestHit hit;
  hit.face = packed_face_[best_index];
  const Face& f = mesh_.faces[hit.face];
  ExactResult r = ExactClosest(query, mesh_.positions[f[0]], mesh_.positions[f[1]],
                               mesh_.positions[f[2]]);
  hit.point = r.point;
  hit.barycentric = r.barycentric;
  hit.distance = r.distance;
  return hit;
}

}  // namespace edmc
