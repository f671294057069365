// Key-node graph for the regularisers (method.md section 4; Sumner, Schmid, Pauly 2007).
#include "codec/deform/node_graph.h"

#include <algorithm>
#include <utility>

#include "codec/deform/deformation.h"

namespace edmc {

size_t NodeGraph::edge_count() const {
  size_t twice = 0;
  for (const auto& list : neighbours) twice += list.size();
  return twice / 2;
}

namespace {

// Adds a -> b and b -> a; lists are sorted and deduplicated afterwards by Finish().
void AddEdge(NodeGraph& g, uint32_t a, uint32_t b) {
  if (a == b) return;
  g.neighbours[a].push_back(b);
  g.neighbours[b].push_back(a);
}

void Finish(NodeGraph& g) {
  for (auto& list : g.neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
}

// The k nearest other nodes of node a, nearest first (distance, then index: a total order).
std::vector<uint32_t> NearestOthers(const std::vector<Vec3>& p, uint32_t a, size_t k) {
  std::vector<std::pair<float, uint32_t>> cand;
  for (uint32_t b = 0; b < p.size(); ++b)
    if (b != a) cand.emplace_back((p[a] - p[b]).squaredNorm(), b);
  k = std::min(k, cand.size());
  std::partial_sort(cand.begin(), cand.begin() + k, cand.end());
  std::vector<uint32_t> out;
  for (size_t i = 0; i < k; ++i) out.push_back(cand[i].second);
  return out;
}

void AddKnnEdges(NodeGraph& g, const std::vector<Vec3>& p, int k) {
  if (k <= 0) return;
  for (uint32_t a = 0; a < p.size(); ++a)
    for (uint32_t b : NearestOthers(p, a, size_t(k))) AddEdge(g, a, b);
}

}  // namespace

NodeGraph BuildNodeGraph(const std::vector<Vec3>& node_positions, int k) {
  NodeGraph g;
  g.neighbours.resize(node_positions.size());
  AddKnnEdges(g, node_positions, k);
  Finish(g);
  return g;
}

NodeGraph BuildNodeGraphFromBinding(const Binding& binding, const std::vector<Vec3>& node_positions,
                                    int min_neighbours) {
  NodeGraph g;
  g.neighbours.resize(node_positions.size());
  const size_t q = static_cast<size_t>(binding.q);
  const size_t n = node_positions.size();
  for (size_t v = 0; v < binding.vertex_count(); ++v) {
    const uint32_t* nodes = &binding.node[v * q];
    const float* w = &binding.weight[v * q];
    for (size_t a = 0; a < q; ++a)
      for (size_t b = a + 1; b < q; ++b)
        if (w[a] > 0 && w[b] > 0 && nodes[a] < n && nodes[b] < n) AddEdge(g, nodes[a], nodes[b]);
  }
  Finish(g);
  // Top up nodes with too few links, in index order; each added link is at once symmetric.
  const size_t want = size_t(std::max(min_neighbours, 0));
  for (uint32_t a = 0; a < n; ++a) {
    if (g.neighbours[a].size() >= want) continue;
    for (uint32_t b : NearestOthers(node_positions, a, n)) {
      if (g.neighbours[a].size() >= want) break;
      auto& list = g.neighbours[a];
      if (std::binary_search(list.begin(), list.end(), b)) continue;
      list.insert(std::lower_bound(list.begin(), list.end(), b), b);
      auto& other = g.neighbours[b];
      other.insert(std::lower_bound(other.begin(), other.end(), a), a);
    }
  }
  return g;
}

}  // namespace edmc
