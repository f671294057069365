// The deformation operator GT and its binding (method.md section 3; Sumner et al. 2007).
#include "codec/deform/deformation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>

#include "codec/core/parallel.h"
#include "codec/geometry/rotation.h"
#include "codec/geometry/topology.h"

namespace edmc {

uint32_t Binding::DominantNode(size_t vertex) const {
  if (q <= 0) return 0;
  const size_t base = vertex * static_cast<size_t>(q);
  size_t best = base;
  for (size_t k = base + 1; k < base + static_cast<size_t>(q); ++k)
    if (weight[k] > weight[best]) best = k;
  return node[best];
}

namespace {

struct NodeDistance {
  double d;
  uint32_t node;
  bool operator<(const NodeDistance& o) const { return d < o.d || (d == o.d && node < o.node); }
};

// The `keep` nearest nodes of point p (Euclidean), nearest first, by insertion into a short list.
void NearestNodesEuclidean(const Vec3& p, const std::vector<Vec3>& nodes, size_t keep, std::vector<NodeDistance>& out) {
  out.clear();
  for (uint32_t j = 0; j < nodes.size(); ++j) {
    const NodeDistance c{double((nodes[j] - p).norm()), j};
    if (out.size() == keep && !(c < out.back())) continue;
    if (out.size() < keep) out.push_back(c); else out.back() = c;
    for (size_t k = out.size() - 1; k > 0 && out[k] < out[k - 1]; --k) std::swap(out[k], out[k - 1]);
  }
}

// Vertex adjacency in compressed rows, from the faces with valid indices.
struct Adjacency {
  std::vector<uint32_t> start, next;
  std::vector<double> length;
};

// Over welded vertices (`rep`), so paths cross texture seams. Built by bucketing each face's
// edges under both ends (no global sort: this runs on both sides for every GoF), then sorting
// and deduplicating each vertex's short list. Lengths are float distances, widened to double.
Adjacency BuildAdjacency(const Mesh& m, const std::vector<uint32_t>& rep) {
  const size_t n = m.vertex_count();
  auto for_each_edge = [&](auto&& fn) {
    for (const Face& f : m.faces) {
      if (f[0] >= n || f[1] >= n || f[2] >= n) continue;
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = rep[f[size_t(k)]], b = rep[f[size_t((k + 1) % 3)]];
        if (a != b) fn(a, b), fn(b, a);
      }
    }
  };
  std::vector<uint32_t> start(n + 1, 0);
  for_each_edge([&](uint32_t a, uint32_t) { ++start[a + 1]; });
  for (size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<uint32_t> next(start[n]), fill(start.begin(), start.end() - 1);
  for_each_edge([&](uint32_t a, uint32_t b) { next[fill[a]++] = b; });
  Adjacency adj;
  adj.start.assign(n + 1, 0);
  adj.next.reserve(next.size() / 2);
  adj.length.reserve(next.size() / 2);
  for (uint32_t a = 0; a < n; ++a) {
    uint32_t* first = next.data() + start[a];
    uint32_t* last = std::unique(first, (std::sort(first, next.data() + start[a + 1]), next.data() + start[a + 1]));
    for (uint32_t* b = first; b != last; ++b) {
      adj.next.push_back(*b);
      adj.length.push_back(double((m.positions[a] - m.positions[*b]).norm()));
    }
    adj.start[a + 1] = uint32_t(adj.next.size());
  }
  return adj;
}

// The `keep` nearest nodes of every vertex along mesh edges: one Dijkstra front per node, run
// together; a vertex stops accepting fronts once it holds `keep` labels (a farther node cannot
// be among the nearest of anything reached through it). Ties break by node then vertex index.
// Runs on welded vertices; coincident vertices get identical labels, so seams stay closed.
struct Labels {  // up to `keep` (distance, node) labels per vertex, nearest first, in flat arrays
  size_t keep = 0;
  std::vector<uint8_t> count;
  std::vector<NodeDistance> slot;
  std::vector<uint32_t> node;  // slot[i].node again, packed: the search's hot test reads one cache line
  const NodeDistance* of(size_t v) const { return &slot[v * keep]; }
};

Labels NearestNodesGeodesic(const Mesh& m, const std::vector<uint32_t>& node_vertex, size_t keep) {
  struct Entry {
    double d;
    uint32_t node, vertex;
    bool operator>(const Entry& o) const {
      return d != o.d ? d > o.d : node != o.node ? node > o.node : vertex > o.vertex;
    }
  };
  const std::vector<uint32_t> rep = WeldCoincidentVertices(m);
  const Adjacency adj = BuildAdjacency(m, rep);
  Labels labels;
  labels.keep = keep;
  labels.count.assign(m.vertex_count(), 0);
  labels.slot.resize(m.vertex_count() * keep);
  labels.node.resize(m.vertex_count() * keep);
  auto open = [&](uint32_t v, uint32_t j) {  // v can still take a label from node j
    if (labels.count[v] >= keep) return false;
    for (size_t i = 0; i < labels.count[v]; ++i)
      if (labels.node[v * keep + i] == j) return false;
    return true;
  };
  // Pruning that keeps the result of pushing everything, with a fraction of the queue work. Each
  // vertex records the entries queued for it (best per node, up to kPending). An entry is not
  // pushed when (a) one for the same node and vertex, no farther, is queued: that one pops first
  // and settles the pair either way; or (b) the vertex's labels plus its queued entries that pop
  // before this one already make `keep`: the vertex is full by then, so this one would be refused.
  constexpr size_t kPending = 8;
  struct Pending {
    double d;
    uint32_t node;
  };
  std::vector<Pending> pending(m.vertex_count() * kPending);
  std::vector<uint8_t> pending_count(m.vertex_count(), 0);
  auto before = [](double d1, uint32_t j1, double d2, uint32_t j2) { return d1 < d2 || (d1 == d2 && j1 < j2); };
  auto worth_pushing = [&](uint32_t v, uint32_t j, double d) {  // records (j, d) at v when it is
    Pending* p = &pending[size_t(v) * kPending];
    size_t earlier = labels.count[v], same = kPending;
    for (size_t i = 0; i < pending_count[v]; ++i) {
      if (p[i].node == j) same = i;
      else if (before(p[i].d, p[i].node, d, j)) ++earlier;
    }
    if (same < kPending && p[same].d <= d) return false;  // (a)
    if (earlier >= keep) return false;                    // (b)
    if (same < kPending) p[same].d = d;
    else if (pending_count[v] < kPending) p[pending_count[v]++] = {d, j};
    return true;
  };
  auto popped = [&](uint32_t v, uint32_t j, double d) {  // forgets the record of a popped entry
    Pending* p = &pending[size_t(v) * kPending];
    for (size_t i = 0; i < pending_count[v]; ++i)
      if (p[i].node == j && p[i].d == d) {
        p[i] = p[--pending_count[v]];
        return;
      }
  };
  std::vector<Entry> storage;
  storage.reserve(m.vertex_count() * keep);
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue(std::greater<Entry>(), std::move(storage));
  for (uint32_t j = 0; j < node_vertex.size(); ++j)
    if (worth_pushing(rep[node_vertex[j]], j, 0.0)) queue.push({0.0, j, rep[node_vertex[j]]});
  while (!queue.empty()) {
    const Entry e = queue.top();
    queue.pop();
    popped(e.vertex, e.node, e.d);
    if (!open(e.vertex, e.node)) continue;
    labels.node[e.vertex * keep + labels.count[e.vertex]] = e.node;
    labels.slot[e.vertex * keep + labels.count[e.vertex]++] = {e.d, e.node};
    for (uint32_t k = adj.start[e.vertex]; k < adj.start[e.vertex + 1]; ++k) {
      const uint32_t u = adj.next[k];
      const double d = e.d + adj.length[k];
      if (open(u, e.node) && worth_pushing(u, e.node, d)) queue.push({d, e.node, u});
    }
  }
  for (size_t v = 0; v < rep.size(); ++v)
    if (rep[v] != v) {
      labels.count[v] = labels.count[rep[v]];
      std::copy_n(labels.of(rep[v]), keep, &labels.slot[v * keep]);
    }
  return labels;
}

// Sumner's weights for one vertex into w[0..q) and node[0..q). `near` is sorted, non-empty;
// slots beyond near.size() get weight 0 (and repeat the nearest node).
void SumnerWeights(const std::vector<NodeDistance>& near, size_t q, float* w, uint32_t* node) {
  const size_t used = std::min(near.size(), q);
  const double d_max = near.size() > q ? near[q].d : 1.5 * near[used - 1].d;
  double sum = 0;
  double raw[64];
  for (size_t k = 0; k < used; ++k) {
    const double r = d_max > 0 ? 1.0 - near[k].d / d_max : 0.0;
    raw[k] = r > 0 ? r * r : 0.0;
    sum += raw[k];
  }
  for (size_t k = 0; k < q; ++k) {
    node[k] = near[k < used ? k : 0].node;
    w[k] = k >= used ? 0.0f : sum > 0 ? float(raw[k] / sum) : (k == 0 ? 1.0f : 0.0f);
  }
}

}  // namespace

Binding ComputeBinding(const Mesh& reference, const std::vector<uint32_t>& node_vertices, int q) {
  // Node indices refer to node_vertices; ids out of range are left out.
  std::vector<uint32_t> index_of, valid_vertex;
  std::vector<Vec3> nodes;
  for (uint32_t j = 0; j < node_vertices.size(); ++j)
    if (node_vertices[j] < reference.vertex_count()) {
      index_of.push_back(j);
      valid_vertex.push_back(node_vertices[j]);
      nodes.push_back(reference.positions[node_vertices[j]]);
    }
  Binding b;
  b.q = static_cast<int>(std::min<size_t>(static_cast<size_t>(std::clamp(q, 0, 64)), nodes.size()));
  if (b.q == 0) return b;
  const size_t qq = static_cast<size_t>(b.q);
  const size_t n = reference.vertex_count();
  const Labels labels = NearestNodesGeodesic(reference, valid_vertex, qq + 1);
  b.node.resize(n * qq);
  b.weight.resize(n * qq);
  std::vector<NodeDistance> near;
  for (size_t v = 0; v < n; ++v) {
    near.assign(labels.of(v), labels.of(v) + labels.count[v]);
    // Unreachable along the surface (a component without nodes, an isolated vertex): Euclidean.
    if (near.empty()) NearestNodesEuclidean(reference.positions[v], nodes, qq + 1, near);
    SumnerWeights(near, qq, &b.weight[v * qq], &b.node[v * qq]);
    for (size_t k = 0; k < qq; ++k) b.node[v * qq + k] = index_of[b.node[v * qq + k]];
  }
  return b;
}

void AppendCopiedBinding(Binding* b, uint32_t v) {
  const size_t q = size_t(std::max(b->q, 0));
  if (q == 0) return;
  for (size_t k = 0; k < q; ++k) {  // by index: push_back may reallocate
    b->node.push_back(b->node[v * q + k]);
    b->weight.push_back(b->weight[v * q + k]);
  }
}

void AppendMergedBinding(Binding* b, uint32_t a, uint32_t c) {
  const size_t q = size_t(std::max(b->q, 0));
  if (q == 0) return;
  std::pair<uint32_t, float> pool[2 * 64];  // (node, weight); q <= 64 (ComputeBinding)
  size_t n = 0;
  for (uint32_t v : {a, c})
    for (size_t k = v * q; k < (v + 1) * q; ++k) {
      const float w = 0.5f * b->weight[k];
      size_t i = 0;
      while (i < n && pool[i].first != b->node[k]) ++i;
      if (i == n) pool[n++] = {b->node[k], w}; else pool[i].second += w;
    }
  std::sort(pool, pool + n, [](const auto& x, const auto& y) { return x.second > y.second || (x.second == y.second && x.first < y.first); });
  float sum = 0;
  for (size_t k = 0; k < std::min(n, q); ++k) sum += pool[k].second;
  for (size_t k = 0; k < q; ++k) {
    const bool used = k < n;
    b->node.push_back(pool[used ? k : 0].first);
    b->weight.push_back(!used ? 0.0f : sum > 0 ? pool[k].second / sum : (k == 0 ? 1.0f : 0.0f));
  }
}

Status ValidateDeformationInputs(size_t vertex_count, const std::vector<uint32_t>& node_vertices,
                                 const Binding& binding, size_t transform_count) {
  for (size_t j = 0; j < node_vertices.size(); ++j)
    if (node_vertices[j] >= vertex_count)
      return BadInput("key node " + std::to_string(j) + ": vertex " + std::to_string(node_vertices[j]) +
                      " is out of range (" + std::to_string(vertex_count) + " vertices)");
  if (transform_count != node_vertices.size())
    return BadInput(std::to_string(transform_count) + " node transforms for " +
                    std::to_string(node_vertices.size()) + " key nodes");
  if (binding.q < 0 || binding.node.size() != binding.weight.size() ||
      binding.vertex_count() != vertex_count || (binding.q > 0 && binding.node.size() % binding.q != 0))
    return BadInput("binding does not fit a mesh of " + std::to_string(vertex_count) + " vertices");
  for (size_t k = 0; k < binding.node.size(); ++k)
    if (binding.node[k] >= node_vertices.size())
      return BadInput("binding entry " + std::to_string(k) + ": node " + std::to_string(binding.node[k]) +
                      " is out of range (" + std::to_string(node_vertices.size()) + " nodes)");
  return Status::Ok();
}

std::vector<Eigen::Matrix3f> NodeRotations(const std::vector<NodeTransform>& transforms) {
  std::vector<Eigen::Matrix3f> r(transforms.size());
  for (size_t j = 0; j < transforms.size(); ++j) r[j] = RotationFromVector(transforms[j].rotation);
  return r;
}

Vec3 DeformVertex(size_t vertex, const std::vector<Vec3>& positions, const std::vector<uint32_t>& node_vertices,
                  const Binding& binding, const std::vector<Eigen::Matrix3f>& rotations,
                  const std::vector<NodeTransform>& transforms) {
  const Vec3& x = positions[vertex];
  if (binding.q <= 0 || vertex >= binding.vertex_count()) return x;
  // Summed as x + sum_j w_j ((R_j - I)(x - n_j) + t_j), equal to the formula when the weights sum
  // to 1: identity transforms then return x bit for bit, and float rounding only touches the
  // (small) displacement, not the absolute position.
  const size_t base = vertex * static_cast<size_t>(binding.q);
  Vec3 displacement = Vec3::Zero();
  for (size_t k = base; k < base + static_cast<size_t>(binding.q); ++k) {
    const uint32_t j = binding.node[k];
    if (j >= transforms.size() || j >= rotations.size() || j >= node_vertices.size() ||
        node_vertices[j] >= positions.size())
      continue;
    const Vec3 local = x - positions[node_vertices[j]];
    displacement += binding.weight[k] * Vec3(rotations[j] * local - local + transforms[j].translation);
  }
  return x + displacement;
}

namespace {

// What GT needs of one node in a frame, gathered once per frame so the vertex loop reads one
// record per entry and tests nothing but a flag (DeformVertex tests four bounds per entry).
struct NodeFrame {
  Eigen::Matrix3f rotation;
  Vec3 position, translation;
  bool valid;
};

std::vector<NodeFrame> NodeFrames(const std::vector<Vec3>& positions, const std::vector<uint32_t>& node_vertices,
                                  const std::vector<NodeTransform>& transforms) {
  std::vector<NodeFrame> nodes(std::min(node_vertices.size(), transforms.size()));
  for (size_t j = 0; j < nodes.size(); ++j) {
    nodes[j].valid = node_vertices[j] < positions.size();
    nodes[j].rotation = RotationFromVector(transforms[j].rotation);
    nodes[j].position = nodes[j].valid ? positions[node_vertices[j]] : Vec3::Zero();
    nodes[j].translation = transforms[j].translation;
  }
  return nodes;
}

// DeformVertex's arithmetic, term for term (the same float operations in the same order, so the
// same bits), over vertices [begin, end) of a binding whose node indices were checked.
void DeformRange(const std::vector<Vec3>& positions, const Binding& binding, const std::vector<NodeFrame>& nodes,
                 size_t begin, size_t end, Vec3* out) {
  const size_t q = size_t(binding.q);
  const uint32_t* node = binding.node.data();
  const float* weight = binding.weight.data();
  for (size_t i = begin; i < end; ++i) {
    const Vec3 x = positions[i];
    Vec3 displacement = Vec3::Zero();
    for (size_t k = i * q; k < (i + 1) * q; ++k) {
      const NodeFrame& n = nodes[node[k]];
      if (!n.valid) continue;
      const Vec3 local = x - n.position;
      displacement += weight[k] * Vec3(n.rotation * local - local + n.translation);
    }
    out[i] = x + displacement;
  }
}

}  // namespace

std::vector<Vec3> ApplyDeformation(const std::vector<Vec3>& positions, const std::vector<uint32_t>& node_vertices,
                                   const Binding& binding, const std::vector<NodeTransform>& transforms) {
  std::vector<Vec3> out(positions);  // vertices beyond the binding stay where they are
  if (binding.q <= 0 || binding.weight.size() != binding.node.size()) return out;
  const std::vector<NodeFrame> nodes = NodeFrames(positions, node_vertices, transforms);
  const size_t n = std::min(positions.size(), binding.vertex_count());
  uint32_t max_node = 0;
  for (uint32_t j : binding.node) max_node = std::max(max_node, j);
  if (max_node >= nodes.size()) {  // an entry names a node without a transform: bad input, checked path
    const std::vector<Eigen::Matrix3f> rotations = NodeRotations(transforms);
    for (size_t i = 0; i < n; ++i) out[i] = DeformVertex(i, positions, node_vertices, binding, rotations, transforms);
    return out;
  }
  // Vertices are independent: fixed chunks give the same floats for any thread count.
  ForEachChunk(n, 8192, [&](size_t, size_t begin, size_t end) { DeformRange(positions, binding, nodes, begin, end, out.data()); });
  return out;
}

std::vector<Vec3> DeformNormals(const std::vector<Vec3>& normals, const Binding& binding,
                                const std::vector<NodeTransform>& transforms) {
  const std::vector<Eigen::Matrix3f> rotations = NodeRotations(transforms);
  std::vector<Vec3> out(normals);
  const size_t q = static_cast<size_t>(std::max(binding.q, 0));
  for (size_t i = 0; i < normals.size() && i < binding.vertex_count(); ++i) {
    Vec3 acc = Vec3::Zero();
    for (size_t k = i * q; k < (i + 1) * q; ++k) {
      const uint32_t j = binding.node[k];
      acc += binding.weight[k] * (j < rotations.size() ? Vec3(rotations[j] * normals[i]) : normals[i]);
    }
    const float len = acc.norm();
    out[i] = len > 0 ? Vec3(acc / len) : Vec3::Zero();
  }
  return out;
}

std::vector<std::vector<uint32_t>> ControlRegions(const Binding& binding, size_t node_count) {
  std::vector<std::vector<uint32_t>> regions(node_count);
  const size_t q = static_cast<size_t>(std::max(binding.q, 0));
  for (size_t v = 0; v < binding.vertex_count(); ++v)
    for (size_t k = v * q; k < (v + 1) * q; ++k)
      if (binding.weight[k] > 0 && binding.node[k] < node_count) regions[binding.node[k]].push_back(uint32_t(v));
  return regions;
}

}  // namespace edmc
