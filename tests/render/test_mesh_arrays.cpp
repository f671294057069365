// CPU side of meshes: the icosphere, array validation and vertex normals.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "render/icosphere.h"
#include "render/mesh_renderer.h"

namespace edmc::render {
namespace {

glm::vec3 At(const PlainMesh& m, uint32_t i) { return {m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]}; }

TEST(Icosphere, HasTheExpectedCountsOnTheUnitSphere) {
  for (int s = 0; s <= 3; ++s) {
    const PlainMesh m = MakeIcosphere(s);
    const size_t pow4 = size_t(1) << (2 * s);
    EXPECT_EQ(m.positions.size() / 3, 10 * pow4 + 2) << s;
    EXPECT_EQ(m.indices.size() / 3, 20 * pow4) << s;
    for (size_t i = 0; i < m.positions.size() / 3; ++i) EXPECT_NEAR(glm::length(At(m, uint32_t(i))), 1.0f, 1e-5f);
  }
}

TEST(Icosphere, IsClosedAndWoundOutward) {
  const PlainMesh m = MakeIcosphere(2);
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 a = At(m, m.indices[t]), b = At(m, m.indices[t + 1]), c = At(m, m.indices[t + 2]);
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0f) << "triangle " << t / 3;
    for (int k = 0; k < 3; ++k) ++directed[{m.indices[t + k], m.indices[t + (k + 1) % 3]}];
  }
  // Closed and consistently oriented: every directed edge once, and its reverse once.
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u);
  }
}

TEST(ValidateMeshArrays, AcceptsAValidMesh) {
  const PlainMesh m = MakeIcosphere(1);
  EXPECT_TRUE(ValidateMeshArrays({m.positions.data(), m.positions.size() / 3, m.indices.data(), m.indices.size() / 3}).ok());
  EXPECT_TRUE(ValidateMeshArrays({}).ok()) << "an empty mesh is valid (draws nothing)";
}

TEST(ValidateMeshArrays, NamesTheOffendingElement) {
  PlainMesh m = MakeIcosphere(0);
  m.indices[3 * 7 + 1] = 12;  // one past the last vertex
  Status bad_index = ValidateMeshArrays({m.positions.data(), 12, m.indices.data(), 20});
  ASSERT_FALSE(bad_index.ok());
  EXPECT_NE(bad_index.error().find("triangle 7"), std::string::npos) << bad_index.error();

  m = MakeIcosphere(0);
  m.positions[3 * 5 + 2] = std::numeric_limits<float>::infinity();
  Status bad_pos = ValidateMeshArrays({m.positions.data(), 12, m.indices.data(), 20});
  ASSERT_FALSE(bad_pos.ok());
  EXPECT_NE(bad_pos.error().find("vertex 5"), std::string::npos) << bad_pos.error();

  EXPECT_FALSE(ValidateMeshArrays({nullptr, 12, m.indices.data(), 20}).ok());
  EXPECT_FALSE(ValidateMeshArrays({m.positions.data(), 12, nullptr, 20}).ok());
  EXPECT_FALSE(ValidateMeshArrays({m.positions.data(), size_t(1) << 40, m.indices.data(), 20}).ok());
  std::vector<float> bad_normals(36, 0.0f);
  bad_normals[0] = std::numeric_limits<float>::quiet_NaN();
  const PlainMesh ok = MakeIcosphere(0);
  EXPECT_FALSE(ValidateMeshArrays({ok.positions.data(), 12, ok.indices.data(), 20, bad_normals.data()}).ok());
}

TEST(ComputeVertexNormals, PointOutwardOnASphere) {
  const PlainMesh m = MakeIcosphere(2);
  const std::vector<float> n = ComputeVertexNormals(m.positions.data(), m.positions.size() / 3, m.indices.data(), m.indices.size() / 3);
  ASSERT_EQ(n.size(), m.positions.size());
  for (size_t i = 0; i < n.size() / 3; ++i) {
    const glm::vec3 v(n[3 * i], n[3 * i + 1], n[3 * i + 2]);
    EXPECT_NEAR(glm::length(v), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(v, At(m, uint32_t(i))), 0.99f) << "vertex " << i;
  }
}

TEST(ComputeVertexNormals, WeighsByAreaAndHandlesIsolatedVertices) {
  // Two triangles sharing vertex 0: a large one in the z = 0 plane, a small one in x = 0.
  const std::vector<float> p = {0, 0, 0, 4, 0, 0, 0, 4, 0, 0, 0.1f, 0, 0, 0, 0.1f, 9, 9, 9};
  const std::vector<uint32_t> idx = {0, 1, 2, 0, 3, 4};
  const std::vector<float> n = ComputeVertexNormals(p.data(), 6, idx.data(), 2);
  EXPECT_GT(n[2], 0.99f) << "the big face dominates vertex 0";
  EXPECT_EQ(n[3 * 5 + 2], 1.0f) << "an unreferenced vertex gets +z";
  EXPECT_NEAR(n[3 * 3 + 0], 1.0f, 1e-6f) << "vertex 3 only touches the x = 0 face";
}

}  // namespace
}  // namespace edmc::render
