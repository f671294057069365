// The deformation operator GT and its binding (issue 3 item 2, method.md section 3).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "codec/core/parallel.h"
#include "codec/deform/deformation.h"
#include "codec/deform/uniform_nodes.h"
#include "codec/geometry/rotation.h"

namespace edmc {
namespace {

// A wavy grid (nx * ny vertices) in the xy plane: not symmetric, so nearest-node ties are rare.
Mesh WavyGrid(int nx, int ny) {
  Mesh m;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const float x = float(i) / float(nx - 1), y = float(j) / float(ny - 1);
      m.positions.push_back(Vec3(x, y, 0.1f * std::sin(5 * x) * std::cos(3 * y)));
    }
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const uint32_t a = uint32_t(j * nx + i), b = a + 1, c = a + uint32_t(nx), d = c + 1;
      m.faces.push_back({a, b, d});
      m.faces.push_back({a, d, c});
    }
  return m;
}

TEST(Rotation, ExpLogRoundTrip) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int i = 0; i < 500; ++i) {
    Vec3 axis(u(rng), u(rng), u(rng));
    axis.normalize();
    // Angles from tiny to just below pi, where the log map switches method.
    const float angle = i < 100 ? 1e-7f * float(i) : i < 400 ? 3.1f * float(i - 100) / 300.0f : 3.14159f - 1e-3f * std::abs(u(rng));
    const Vec3 w = axis * angle;
    const Eigen::Matrix3f r = RotationFromVector(w);
    EXPECT_NEAR((r * r.transpose() - Eigen::Matrix3f::Identity()).norm(), 0.0f, 2e-6f) << w.transpose();
    EXPECT_NEAR(r.determinant(), 1.0f, 2e-6f);
    const Vec3 back = VectorFromRotation(r);
    EXPECT_LT((back - w).norm(), 2e-5f) << "angle " << angle;
    EXPECT_TRUE(back.allFinite());
  }
}

TEST(Rotation, ExpMatchesAngleAxisAndIsExactAtZero) {
  EXPECT_EQ(RotationFromVector(Vec3::Zero()), Eigen::Matrix3f::Identity());
  const Vec3 w(0.3f, -0.2f, 0.9f);
  const Eigen::Matrix3f expected = Eigen::AngleAxisf(w.norm(), w.normalized()).toRotationMatrix();
  EXPECT_LT((RotationFromVector(w) - expected).norm(), 1e-6f);
  // Small angles keep their accuracy.
  const Vec3 tiny(3e-4f, 0, 0);
  EXPECT_NEAR(RotationFromVector(tiny)(2, 1), std::sin(3e-4), 1e-10);
  const Eigen::Vector3d wd(1e-9, 2e-9, -1e-9);
  EXPECT_LT((VectorFromRotationD(RotationFromVectorD(wd)) - wd).norm(), 1e-18);
}

// Shortest path lengths along mesh edges from one vertex (plain O(V^2) Dijkstra, independent of
// the binding's multi-front implementation).
std::vector<double> EdgeDistances(const Mesh& m, uint32_t from) {
  const size_t n = m.vertex_count();
  std::vector<std::vector<std::pair<uint32_t, double>>> adj(n);
  for (const Face& f : m.faces)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = f[k], b = f[(k + 1) % 3];
      const double len = (m.positions[a] - m.positions[b]).norm();
      adj[a].emplace_back(b, len);
      adj[b].emplace_back(a, len);
    }
  std::vector<double> d(n, INFINITY);
  std::vector<bool> done(n, false);
  d[from] = 0;
  for (size_t it = 0; it < n; ++it) {
    size_t best = n;
    for (size_t v = 0; v < n; ++v)
      if (!done[v] && (best == n || d[v] < d[best])) best = v;
    if (best == n || d[best] == INFINITY) break;
    done[best] = true;
    for (auto [u, len] : adj[best]) d[u] = std::min(d[u], d[best] + len);
  }
  return d;
}

TEST(Binding, WeightsSumToOneOverTheQNearestNodesAlongTheSurface) {
  const Mesh m = WavyGrid(16, 14);
  const auto nodes = SampleUniformNodes(m, 12);
  const Binding b = ComputeBinding(m, nodes, 4);
  ASSERT_EQ(b.q, 4);
  ASSERT_EQ(b.vertex_count(), m.vertex_count());
  std::vector<std::vector<double>> dist;
  for (uint32_t v : nodes) dist.push_back(EdgeDistances(m, v));
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    float sum = 0;
    for (int k = 0; k < 4; ++k) {
      EXPECT_GE(b.weight[v * 4 + k], 0.0f);
      sum += b.weight[v * 4 + k];
    }
    EXPECT_NEAR(sum, 1.0f, 1e-6f);
    std::vector<std::pair<double, uint32_t>> d;
    for (uint32_t j = 0; j < nodes.size(); ++j) d.emplace_back(dist[j][v], j);
    std::sort(d.begin(), d.end());
    // The bound nodes are the 4 nearest along the surface, nearest first.
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(dist[b.node[v * 4 + k]][v], d[k].first, 1e-9) << "vertex " << v;
    EXPECT_EQ(b.DominantNode(v), d[0].second);
    // Sumner: w ~ (1 - d/d_max)^2, d_max the 5th nearest distance.
    const double dmax = d[4].first;
    const double r0 = std::pow(1 - d[0].first / dmax, 2.0), r1 = std::pow(1 - d[1].first / dmax, 2.0);
    if (r1 > 1e-3) {
      EXPECT_NEAR(b.weight[v * 4] / b.weight[v * 4 + 1], r0 / r1, 1e-3 * r0 / r1);
    }
  }
  // A node's own vertex is dominated by it.
  for (uint32_t j = 0; j < nodes.size(); ++j) EXPECT_EQ(b.DominantNode(nodes[j]), j);
}

TEST(Binding, NearbySurfacesThatAreFarAlongTheMeshStayApart) {
  // A hairpin: two long strips joined at one end, 0.02 apart, nodes 0.1 apart along each strip.
  // In Euclidean terms the nodes of the other strip are the nearest; along the surface they are
  // ~2 units away, so each vertex is moved only by nodes of its own strip (except at the bend).
  Mesh m = WavyGrid(60, 3);
  for (Vec3& p : m.positions) p = Vec3(2.0f * p.x(), 0.02f * p.y(), 0);
  const size_t half = m.vertex_count();
  Mesh lower = m;
  for (Vec3& p : lower.positions) p.z() = -0.02f;
  for (const Vec3& p : lower.positions) m.positions.push_back(p);
  for (const Face& f : lower.faces) m.faces.push_back({f[0] + uint32_t(half), f[2] + uint32_t(half), f[1] + uint32_t(half)});
  for (uint32_t j = 0; j < 2; ++j) {  // join the strips at x = 2 (the last column)
    const uint32_t u0 = j * 60 + 59, u1 = u0 + 60, l0 = uint32_t(half) + u0, l1 = l0 + 60;
    m.faces.push_back({u0, l0, u1});
    m.faces.push_back({u1, l0, l1});
  }
  std::vector<uint32_t> nodes;
  for (uint32_t i = 0; i < 60; i += 3) nodes.push_back(60 + i), nodes.push_back(uint32_t(half) + 60 + i);
  std::sort(nodes.begin(), nodes.end());
  const Binding b = ComputeBinding(m, nodes, 4);
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    if (m.positions[v].x() > 1.5f) continue;  // near the bend both strips are legitimately close
    const bool upper = v < half;
    for (int k = 0; k < 4; ++k) {
      const bool moved_by_upper = nodes[b.node[v * 4 + k]] < half;
      EXPECT_TRUE(b.weight[v * 4 + k] == 0 || moved_by_upper == upper) << "vertex " << v;
    }
  }
}

TEST(Binding, ComponentsWithoutNodesFallBackToEuclidean) {
  Mesh m = WavyGrid(10, 10);
  const uint32_t base = uint32_t(m.vertex_count());
  for (const Vec3& p : WavyGrid(4, 4).positions) m.positions.push_back(p + Vec3(0, 0, 1));
  for (const Face& f : WavyGrid(4, 4).faces) m.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
  m.positions.push_back(Vec3(5, 5, 5));  // isolated
  const std::vector<uint32_t> nodes = {0, 9, 90, 99, 45};
  const Binding b = ComputeBinding(m, nodes, 4);
  for (size_t v = base; v < m.vertex_count(); ++v) {
    float sum = 0;
    for (int k = 0; k < 4; ++k) sum += b.weight[v * 4 + k];
    EXPECT_NEAR(sum, 1.0f, 1e-6f) << v;
  }
}

TEST(Binding, FewerNodesThanQAndNoNodes) {
  const Mesh m = WavyGrid(10, 10);
  const Binding two = ComputeBinding(m, {0, 99}, 4);
  EXPECT_EQ(two.q, 2);
  for (size_t v = 0; v < m.vertex_count(); ++v) EXPECT_NEAR(two.weight[v * 2] + two.weight[v * 2 + 1], 1.0f, 1e-6f);
  const Binding none = ComputeBinding(m, {}, 4);
  EXPECT_EQ(none.q, 0);
  EXPECT_EQ(ApplyDeformation(m.positions, {}, none, {}), m.positions);
}

TEST(Deformation, IdentityTransformsReturnPositionsExactly) {
  const Mesh m = WavyGrid(30, 30);
  const auto nodes = SampleUniformNodes(m, 20);
  const Binding b = ComputeBinding(m, nodes, 4);
  const std::vector<NodeTransform> identity(nodes.size());
  EXPECT_EQ(ApplyDeformation(m.positions, nodes, b, identity), m.positions);  // bit for bit
  const auto normals = VertexNormals(m);
  const auto moved = DeformNormals(normals, b, identity);
  for (size_t i = 0; i < normals.size(); ++i) EXPECT_LT((moved[i] - normals[i]).norm(), 1e-6f);
}

TEST(Deformation, RigidMotionOfAllNodesMovesTheMeshRigidly) {
  const Mesh m = WavyGrid(30, 30);
  const auto nodes = SampleUniformNodes(m, 20);
  const Binding b = ComputeBinding(m, nodes, 4);
  const Vec3 w(0.4f, -0.7f, 0.25f), big_t(1.5f, -0.3f, 2.0f);
  const Eigen::Matrix3f r = RotationFromVector(w);
  // x -> R x + T is, for node j, R (x - n_j) + n_j + t_j with t_j = T + R n_j - n_j.
  std::vector<NodeTransform> rigid(nodes.size());
  for (size_t j = 0; j < nodes.size(); ++j) {
    const Vec3& n = m.positions[nodes[j]];
    rigid[j] = {w, big_t + r * n - n};
  }
  const auto moved = ApplyDeformation(m.positions, nodes, b, rigid);
  for (size_t i = 0; i < m.vertex_count(); ++i)
    EXPECT_LT((moved[i] - (r * m.positions[i] + big_t)).norm(), 2e-6f) << i;
  const auto normals = VertexNormals(m);
  const auto turned = DeformNormals(normals, b, rigid);
  for (size_t i = 0; i < normals.size(); ++i) EXPECT_LT((turned[i] - r * normals[i]).norm(), 1e-6f);
}

TEST(Deformation, OneNodeMovesOnlyItsControlRegion) {
  const Mesh m = WavyGrid(30, 30);
  const auto nodes = SampleUniformNodes(m, 20);
  const Binding b = ComputeBinding(m, nodes, 4);
  std::vector<NodeTransform> t(nodes.size());
  t[7].translation = Vec3(0, 0, 0.2f);
  const auto moved = ApplyDeformation(m.positions, nodes, b, t);
  const auto regions = ControlRegions(b, nodes.size());
  std::vector<bool> in_region(m.vertex_count(), false);
  for (uint32_t v : regions[7]) in_region[v] = true;
  EXPECT_FALSE(regions[7].empty());
  for (size_t i = 0; i < m.vertex_count(); ++i) {
    if (in_region[i]) {
      EXPECT_GT(moved[i].z() - m.positions[i].z(), 0.0f);
      EXPECT_LE(moved[i].z() - m.positions[i].z(), 0.2f + 1e-6f);
    } else {
      EXPECT_EQ(moved[i], m.positions[i]);
    }
  }
  EXPECT_NEAR(moved[nodes[7]].z() - m.positions[nodes[7]].z(), 0.2f * b.weight[nodes[7] * 4], 1e-6f);
}

TEST(Deformation, NodePositionsAreReadFromTheFrameBeingDeformed) {
  // The same rotation about each node's *current* position: shifting the whole frame shifts the
  // result by the same amount.
  const Mesh m = WavyGrid(20, 20);
  const auto nodes = SampleUniformNodes(m, 12);
  const Binding b = ComputeBinding(m, nodes, 4);
  std::vector<NodeTransform> t(nodes.size(), NodeTransform{Vec3(0.1f, 0.2f, -0.3f), Vec3(0.01f, 0, 0)});
  std::vector<Vec3> shifted = m.positions;
  for (Vec3& p : shifted) p += Vec3(3, -2, 1);
  const auto a = ApplyDeformation(m.positions, nodes, b, t);
  const auto c = ApplyDeformation(shifted, nodes, b, t);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_LT((c[i] - a[i] - Vec3(3, -2, 1)).norm(), 1e-5f);
}

TEST(Deformation, IsBitReproducibleAndMatchesTheFormula) {
  const Mesh m = WavyGrid(25, 25);
  const auto nodes = SampleUniformNodes(m, 15);
  const Binding b = ComputeBinding(m, nodes, 4);
  EXPECT_EQ(ComputeBinding(m, nodes, 4).weight, b.weight);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.3f, 0.3f);
  std::vector<NodeTransform> t(nodes.size());
  for (auto& x : t) x = {Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng))};
  const auto first = ApplyDeformation(m.positions, nodes, b, t);
  EXPECT_EQ(ApplyDeformation(m.positions, nodes, b, t), first);
  // Equation of method.md section 3, evaluated independently in double.
  for (size_t i = 0; i < m.vertex_count(); ++i) {
    Eigen::Vector3d expect = Eigen::Vector3d::Zero();
    for (int k = 0; k < b.q; ++k) {
      const uint32_t j = b.node[i * 4 + k];
      const Eigen::Vector3d x = m.positions[i].cast<double>(), n = m.positions[nodes[j]].cast<double>();
      const Eigen::Matrix3d r = Eigen::AngleAxisd(t[j].rotation.cast<double>().norm(), t[j].rotation.cast<double>().normalized()).toRotationMatrix();
      expect += double(b.weight[i * 4 + k]) * (r * (x - n) + n + t[j].translation.cast<double>());
    }
    EXPECT_LT((first[i].cast<double>() - expect).norm(), 1e-5) << i;
  }
}

// The whole-frame blend (issue 24's fast path: node records gathered once per frame, chunked over
// threads) must give DeformVertex's floats bit for bit, bad entries included: the solver and
// the node optimiser deform vertex by vertex and the decoder frame by frame. First a node vertex
// out of range (the fast path's invalid record), then entries naming a node without a transform
// (the checked path).
TEST(Deformation, FrameBlendEqualsDeformVertexBitForBit) {
  const Mesh m = WavyGrid(120, 90);  // more vertices than one chunk of the blend
  const auto nodes = SampleUniformNodes(m, 40);
  for (const bool missing_transform : {false, true}) {
    Binding b = ComputeBinding(m, nodes, 4);
    std::vector<uint32_t> node_vertices = nodes;
    node_vertices[7] = uint32_t(m.vertex_count() + 3);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-0.3f, 0.3f);
    std::vector<NodeTransform> t(missing_transform ? nodes.size() - 1 : nodes.size());
    for (auto& x : t) x = {Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng))};
    if (missing_transform) b.node[5] = b.node[4001] = 39;  // the last node, whose transform is missing
    const std::vector<Eigen::Matrix3f> rotations = NodeRotations(t);
    std::vector<Vec3> out, single;
    RunWithThreads(2, [&] { out = ApplyDeformation(m.positions, node_vertices, b, t); });
    RunWithThreads(1, [&] { single = ApplyDeformation(m.positions, node_vertices, b, t); });
    ASSERT_EQ(out.size(), m.vertex_count());
    for (size_t i = 0; i < m.vertex_count(); ++i) {
      const Vec3 one = DeformVertex(i, m.positions, node_vertices, b, rotations, t);
      ASSERT_EQ(std::memcmp(one.data(), out[i].data(), sizeof(Vec3)), 0) << "vertex " << i << " " << missing_transform;
    }
    EXPECT_EQ(std::memcmp(single.data(), out.data(), out.size() * sizeof(Vec3)), 0);
  }
}

TEST(Deformation, ValidationNamesTheBadElement) {
  const Mesh m = WavyGrid(10, 10);
  const std::vector<uint32_t> nodes = {3, 50, 97};
  const Binding b = ComputeBinding(m, nodes, 4);
  EXPECT_TRUE(ValidateDeformationInputs(m.vertex_count(), nodes, b, 3).ok());
  Status bad_node = ValidateDeformationInputs(m.vertex_count(), {3, 500, 97}, b, 3);
  EXPECT_EQ(bad_node.code(), ErrorCode::kBadInput);
  EXPECT_NE(bad_node.message().find("key node 1"), std::string::npos) << bad_node.message();
  EXPECT_FALSE(ValidateDeformationInputs(m.vertex_count(), nodes, b, 2).ok());
  EXPECT_FALSE(ValidateDeformationInputs(m.vertex_count() + 1, nodes, b, 3).ok());
  Binding corrupt = b;
  corrupt.node[17] = 9;
  EXPECT_NE(ValidateDeformationInputs(m.vertex_count(), nodes, corrupt, 3).message().find("entry 17"), std::string::npos);
  // Unvalidated bad input still cannot read out of bounds: the bad entry just contributes nothing.
  std::vector<NodeTransform> t(3, NodeTransform{Vec3::Zero(), Vec3(0, 0, 1)});
  const auto out = ApplyDeformation(m.positions, nodes, corrupt, t);
  EXPECT_EQ(out.size(), m.vertex_count());
}

}  // namespace
}  // namespace edmc
