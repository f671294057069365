// Key-node sampling and the node graph (issue 3 item 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "codec/deform/deformation.h"
#include "codec/deform/node_graph.h"
#include "codec/deform/uniform_nodes.h"

namespace edmc {
namespace {

// Unit icosphere: an icosahedron subdivided `levels` times, vertices pushed onto the sphere.
Mesh Icosphere(int levels) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  Mesh m;
  for (Vec3 p : {Vec3(-1, t, 0), Vec3(1, t, 0), Vec3(-1, -t, 0), Vec3(1, -t, 0), Vec3(0, -1, t), Vec3(0, 1, t),
                 Vec3(0, -1, -t), Vec3(0, 1, -t), Vec3(t, 0, -1), Vec3(t, 0, 1), Vec3(-t, 0, -1), Vec3(-t, 0, 1)})
    m.positions.push_back(p.normalized());
  m.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.positions.push_back((m.positions[a] + m.positions[b]).normalized());
      return mid[key] = uint32_t(m.positions.size() - 1);
    };
    std::vector<Face> next;
    for (const Face& f : m.faces) {
      uint32_t a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.insert(next.end(), {Face{f[0], a, c}, Face{f[1], b, a}, Face{f[2], c, b}, Face{a, b, c}});
    }
    m.faces = next;
  }
  return m;
}

float CoveringRadius(const Mesh& m, const std::vector<uint32_t>& nodes) {
  float worst = 0;
  for (const Vec3& p : m.positions) {
    float best = INFINITY;
    for (uint32_t n : nodes) best = std::min(best, (p - m.positions[n]).norm());
    worst = std::max(worst, best);
  }
  return worst;
}

// Covering radius of N points in a hexagonal layout on the unit sphere (area 4 pi).
float IdealCoveringRadius(int n) { return std::sqrt(8.0f * float(M_PI) / (3.0f * std::sqrt(3.0f) * n)); }

TEST(NodeSampling, SpreadsEvenlyOnSphere) {
  const Mesh sphere = Icosphere(4);  // 2562 vertices
  for (int n : {20, 100, 300}) {
    const std::vector<uint32_t> nodes = SampleUniformNodes(sphere, n);
    ASSERT_EQ(nodes.size(), size_t(n));
    const float ratio = CoveringRadius(sphere, nodes) / IdealCoveringRadius(n);
    EXPECT_LT(ratio, 1.5f) << n << " nodes";
    // A random choice of the same size covers far worse: the bound above is a real constraint.
    std::vector<uint32_t> random_nodes;
    std::mt19937 rng(1);
    for (int i = 0; i < n; ++i) random_nodes.push_back(rng() % sphere.vertex_count());
    const float random_ratio = CoveringRadius(sphere, random_nodes) / IdealCoveringRadius(n);
    EXPECT_GT(random_ratio, 1.5f);
    std::printf("%d nodes: covering radius / hexagonal ideal = %.2f (random choice %.2f)\n", n, ratio, random_ratio);
  }
}

TEST(NodeSampling, SortedUniqueDeterministicAndClamped) {
  const Mesh sphere = Icosphere(3);
  const auto a = SampleUniformNodes(sphere, 77);
  const auto b = SampleUniformNodes(sphere, 77);
  EXPECT_EQ(a, b);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  EXPECT_EQ(std::adjacent_find(a.begin(), a.end()), a.end());
  EXPECT_EQ(SampleUniformNodes(sphere, 100000).size(), sphere.vertex_count());
  EXPECT_TRUE(SampleUniformNodes(sphere, 0).empty());
  EXPECT_TRUE(SampleUniformNodes(sphere, -3).empty());
  EXPECT_TRUE(SampleUniformNodes(Mesh{}, 10).empty());
}

TEST(NodeSampling, NeverChoosesIsolatedVertices) {
  Mesh m = Icosphere(2);
  const uint32_t first_isolated = uint32_t(m.vertex_count());
  // Isolated vertices far away: farthest-point sampling would pick them first if allowed.
  for (int i = 0; i < 5; ++i) m.positions.push_back(Vec3(10.0f + i, 0, 0));
  const auto all = SampleUniformNodes(m, 100000);
  EXPECT_EQ(all.size(), size_t(first_isolated));
  for (uint32_t v : SampleUniformNodes(m, 30)) EXPECT_LT(v, first_isolated);
}

TEST(NodeGraph, KnnIsSymmetricWithoutSelfEdges) {
  const Mesh sphere = Icosphere(3);
  const auto nodes = SampleUniformNodes(sphere, 60);
  std::vector<Vec3> p;
  for (uint32_t v : nodes) p.push_back(sphere.positions[v]);
  const NodeGraph g = BuildNodeGraph(p, 6);
  ASSERT_EQ(g.node_count(), p.size());
  for (uint32_t a = 0; a < g.node_count(); ++a) {
    EXPECT_GE(g.neighbours[a].size(), 6u);
    EXPECT_TRUE(std::is_sorted(g.neighbours[a].begin(), g.neighbours[a].end()));
    for (uint32_t b : g.neighbours[a]) {
      EXPECT_NE(a, b);
      EXPECT_TRUE(std::binary_search(g.neighbours[b].begin(), g.neighbours[b].end(), a));
    }
    // The nearest other node is always a neighbour.
    uint32_t nearest = a == 0 ? 1 : 0;
    for (uint32_t b = 0; b < p.size(); ++b)
      if (b != a && (p[b] - p[a]).norm() < (p[nearest] - p[a]).norm()) nearest = b;
    EXPECT_TRUE(std::binary_search(g.neighbours[a].begin(), g.neighbours[a].end(), nearest));
  }
  EXPECT_EQ(BuildNodeGraph(p, 0).edge_count(), 0u);
  EXPECT_EQ(BuildNodeGraph({Vec3::Zero()}, 6).edge_count(), 0u);
}

TEST(NodeGraph, SharedInfluenceLinksCoInfluencingNodes) {
  const Mesh sphere = Icosphere(3);
  const auto nodes = SampleUniformNodes(sphere, 40);
  std::vector<Vec3> p;
  for (uint32_t v : nodes) p.push_back(sphere.positions[v]);
  const Binding b = ComputeBinding(sphere, nodes, 4);
  const NodeGraph g = BuildNodeGraphFromBinding(b, p);
  size_t linked_pairs = 0;
  for (size_t v = 0; v < b.vertex_count(); ++v)
    for (int i = 0; i < b.q; ++i)
      for (int j = 0; j < b.q; ++j) {
        const uint32_t x = b.node[v * 4 + i], y = b.node[v * 4 + j];
        if (x == y || b.weight[v * 4 + i] == 0 || b.weight[v * 4 + j] == 0) continue;
        EXPECT_TRUE(std::binary_search(g.neighbours[x].begin(), g.neighbours[x].end(), y));
        ++linked_pairs;
      }
  EXPECT_GT(linked_pairs, 0u);
  for (const auto& list : g.neighbours) EXPECT_FALSE(list.empty());
}

}  // namespace
}  // namespace edmc
