// The generated test meshes: counts, closedness, orientation, figure size and motion, and the
// changing topology of the generated sequence that the codec tests rely on.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "codec/io/clean.h"
#include "tests/support/mesh_generators.h"

namespace edmc::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Every directed edge exactly once and its reverse exactly once: closed, manifold, and
// consistently oriented.
::testing::AssertionResult IsClosedOriented(const Mesh& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (const Face& f : mesh.faces)
    for (int k = 0; k < 3; ++k) ++directed[{f[k], f[(k + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    if (count != 1) return ::testing::AssertionFailure() << "edge " << edge.first << "-" << edge.second << " used " << count << " times";
    auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end())
      return ::testing::AssertionFailure() << "edge " << edge.first << "-" << edge.second << " is a border";
  }
  return ::testing::AssertionSuccess();
}

double SignedVolume(const Mesh& mesh) {
  double volume = 0;
  for (const Face& f : mesh.faces) {
    Eigen::Vector3d a = mesh.positions[f[0]].cast<double>(), b = mesh.positions[f[1]].cast<double>(),
                    c = mesh.positions[f[2]].cast<double>();
    volume += a.dot(b.cross(c)) / 6;
  }
  return volume;
}

size_t DroppedByCleaning(const Mesh& mesh) {
  MeshCleanReport report;
  CleanMesh(mesh, &report);
  return report.dropped();
}

TEST(Generators, IcosphereCountsRadiusAndOrientation) {
  const Vec3 center(1, 2, 3);
  for (int s = 0; s <= 3; ++s) {
    Mesh m = MakeIcosphere(s, 0.5f, center);
    const size_t faces = 20u << (2 * s);
    EXPECT_EQ(m.vertex_count(), faces / 2 + 2);
    EXPECT_EQ(m.face_count(), faces);
    for (const Vec3& p : m.positions) EXPECT_NEAR((p - center).norm(), 0.5f, 1e-5f);
    EXPECT_TRUE(IsClosedOriented(m));
    EXPECT_EQ(DroppedByCleaning(m), 0u);
  }
  // Outward faces: positive volume, converging to the sphere's.
  const double sphere = 4.0 / 3.0 * kPi * 0.125;
  EXPECT_GT(SignedVolume(MakeIcosphere(0, 0.5f)), 0.5 * sphere);
  EXPECT_NEAR(SignedVolume(MakeIcosphere(3, 0.5f, center)), sphere, 0.02 * sphere);
  // The checker itself: one flipped face, or one missing face, is caught.
  Mesh flipped = MakeIcosphere(1, 1.0f);
  std::swap(flipped.faces[7][1], flipped.faces[7][2]);
  EXPECT_FALSE(IsClosedOriented(flipped));
  Mesh open = MakeIcosphere(1, 1.0f);
  open.faces.pop_back();
  EXPECT_FALSE(IsClosedOriented(open));
}

TEST(Generators, UvSphereCountsAndOrientation) {
  Mesh m = MakeUvSphere(8, 12, 2.0f);
  EXPECT_EQ(m.vertex_count(), 2u + 7u * 12u);
  EXPECT_EQ(m.face_count(), 2u * 12u * 7u);
  EXPECT_TRUE(IsClosedOriented(m));
  EXPECT_EQ(DroppedByCleaning(m), 0u);
  const double sphere = 4.0 / 3.0 * kPi * 8.0;
  EXPECT_NEAR(SignedVolume(m), sphere, 0.1 * sphere);
  EXPECT_LT(SignedVolume(m), sphere);  // inscribed polyhedron
  // Clamped arguments still give a closed mesh.
  EXPECT_TRUE(IsClosedOriented(MakeUvSphere(0, 0, 1.0f)));
}

TEST(Generators, CapsuleIsClosedAroundItsSegment) {
  const Vec3 a(0.1f, -0.2f, 0.3f), b(0.5f, 0.7f, -0.4f);
  const float r = 0.2f;
  Mesh m = MakeCapsule(a, b, r, 6, 24);
  EXPECT_TRUE(IsClosedOriented(m));
  EXPECT_EQ(DroppedByCleaning(m), 0u);
  const Vec3 axis = (b - a).normalized();
  const float length = (b - a).norm();
  for (const Vec3& p : m.positions) {
    const float t = std::clamp((p - a).dot(axis), 0.0f, length);
    EXPECT_NEAR((p - (a + t * axis)).norm(), r, 1e-5f);
  }
  const double expected = kPi * r * r * length + 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(SignedVolume(m), expected, 0.05 * expected);
  // Degenerate segment: a sphere, still closed and without zero-area faces.
  Mesh sphere = MakeCapsule(a, a, r, 4, 10);
  EXPECT_TRUE(IsClosedOriented(sphere));
  EXPECT_EQ(DroppedByCleaning(sphere), 0u);
  // Along each axis direction (basis choice differs for x-aligned axes).
  EXPECT_TRUE(IsClosedOriented(MakeCapsule(Vec3::Zero(), Vec3::UnitX(), 0.1f, 2, 6)));
  EXPECT_GT(SignedVolume(MakeCapsule(Vec3::Zero(), Vec3::UnitX(), 0.1f, 2, 6)), 0);
}

TEST(Generators, MergeOffsetsIndices) {
  Mesh a = MakeIcosphere(0, 1.0f), b = MakeIcosphere(1, 1.0f, Vec3(3, 0, 0));
  Mesh m = MergeMeshes({a, b});
  ASSERT_EQ(m.vertex_count(), a.vertex_count() + b.vertex_count());
  ASSERT_EQ(m.face_count(), a.face_count() + b.face_count());
  const Face& first_b = m.faces[a.face_count()];
  for (int k = 0; k < 3; ++k) EXPECT_EQ(first_b[k], b.faces[0][k] + a.vertex_count());
  EXPECT_EQ(m.positions[a.vertex_count()], b.positions[0]);
  EXPECT_TRUE(IsClosedOriented(m));
}

TEST(Generators, FigureIsAboutHumanSizedAndClean) {
  for (int resolution = 1; resolution <= 4; ++resolution) {
    Mesh m = MakeFigure(0.3f, resolution);
    Aabb box = BoundingBox(m);
    EXPECT_GT(box.extent().y(), 1.7f);
    EXPECT_LT(box.extent().y(), 1.9f);
    EXPECT_GT(box.min.y(), -0.05f);
    EXPECT_LT(box.min.y(), 0.1f);
    EXPECT_GT(box.extent().y(), 2 * box.extent().x());  // standing, y up
    EXPECT_GT(box.extent().y(), 2 * box.extent().z());
    EXPECT_GE(m.vertex_count(), 900u);
    EXPECT_LE(m.vertex_count(), 4000u);
    EXPECT_EQ(DroppedByCleaning(m), 0u);
    EXPECT_GT(SignedVolume(m), 0);
  }
  EXPECT_LT(MakeFigure(0, 1).vertex_count(), MakeFigure(0, 2).vertex_count());
  EXPECT_LT(MakeFigure(0, 3).vertex_count(), MakeFigure(0, 4).vertex_count());
}

float MaxDisplacement(const Mesh& a, const Mesh& b) {
  float d = 0;
  for (size_t i = 0; i < a.positions.size(); ++i) d = std::max(d, (a.positions[i] - b.positions[i]).norm());
  return d;
}

TEST(Generators, FigureWalksSmoothlyAndPeriodically) {
  Mesh start = MakeFigure(0, 2);
  Mesh again = MakeFigure(0, 2);
  EXPECT_EQ(start.positions, again.positions);  // deterministic
  Mesh quarter = MakeFigure(0.25f, 2);
  ASSERT_EQ(quarter.faces, start.faces);  // same resolution, same connectivity
  EXPECT_GT(MaxDisplacement(start, quarter), 0.1f);
  EXPECT_LT(MaxDisplacement(start, MakeFigure(0.01f, 2)), 0.03f);   // smooth
  EXPECT_LT(MaxDisplacement(start, MakeFigure(0.999f, 2)), 0.01f);  // loops
  // Limbs swing forward and back: the figure is longer front to back mid-stride.
  EXPECT_GT(BoundingBox(quarter).extent().z(), BoundingBox(start).extent().z() + 0.1f);
}

TEST(Generators, SequenceChangesTopologyFrameToFrame) {
  std::vector<Mesh> changing = MakeFigureSequence(8, true);
  ASSERT_EQ(changing.size(), 8u);
  for (size_t t = 1; t < changing.size(); ++t) {
    EXPECT_NE(changing[t].vertex_count(), changing[t - 1].vertex_count()) << "frame " << t;
    EXPECT_NE(changing[t].face_count(), changing[t - 1].face_count()) << "frame " << t;
  }
  std::vector<Mesh> fixed = MakeFigureSequence(5, false);
  ASSERT_EQ(fixed.size(), 5u);
  for (size_t t = 1; t < fixed.size(); ++t) {
    EXPECT_EQ(fixed[t].faces, fixed[0].faces);
    EXPECT_GT(MaxDisplacement(fixed[t], fixed[t - 1]), 1e-3f) << "frame " << t << " does not move";
  }
  EXPECT_TRUE(MakeFigureSequence(0, true).empty());
}

}  // namespace
}  // namespace edmc::test
