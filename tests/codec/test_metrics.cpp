// SampleSurface and the METRO-style metrics: analytic cases, determinism, and an independent
// brute-force cross-check on real frames.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "codec/metrics/metro.h"
#include "codec/geometry/surface_sampling.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

using Vec3d = Eigen::Vector3d;


// The square [0,1]^2 at height z, two triangles.
Mesh Square(float z) {
  Mesh m;
  m.positions = {{0, 0, z}, {1, 0, z}, {1, 1, z}, {0, 1, z}};
  m.faces = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// Two triangles far apart: area 1 at z = 0 and area 3 at z = 10.
Mesh TwoTriangles() {
  Mesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 10}, {3, 0, 10}, {0, 2, 10}};
  m.faces = {{0, 1, 2}, {3, 4, 5}};
  return m;
}

// --- An independent point-triangle distance, in double and by another method: project on the
// plane; inside (by signed sub-areas) -> plane distance, else the nearest of the three edges.
double SegmentDistance(const Vec3d& p, const Vec3d& a, const Vec3d& b) {
  Vec3d ab = b - a;
  double len2 = ab.squaredNorm();
  double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double TriangleDistance(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  Vec3d n = (b - a).cross(c - a);
  double n2 = n.squaredNorm();
  if (n2 > 0) {
    Vec3d q = p - (p - a).dot(n) / n2 * n;  // projection on the plane
    bool inside = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
                  (a - c).cross(q - c).dot(n) >= 0;
    if (inside) return std::abs((p - a).dot(n)) / std::sqrt(n2);
  }
  return std::min({SegmentDistance(p, a, b), SegmentDistance(p, b, c), SegmentDistance(p, c, a)});
}

double BruteForceDistance(const Mesh& m, const Vec3& p) {
  double best = INFINITY;
  Vec3d pd = p.cast<double>();
  for (const Face& f : m.faces) {
    best = std::min(best, TriangleDistance(pd, m.positions[f[0]].cast<double>(),
                                           m.positions[f[1]].cast<double>(),
                                           m.positions[f[2]].cast<double>()));
  }
  return best;
}

// --- SampleSurface

TEST(SampleSurface, CountIsSamplesPerFaceTimesFaces) {
  Mesh m = test::MakeIcosphere(2, 1.0f);
  EXPECT_EQ(SampleSurface(m, 3, 1).size(), 3 * m.faces.size());
  EXPECT_EQ(SampleSurface(m, 0, 1).size(), 1u);  // at least one per mesh
  EXPECT_EQ(SampleSurface(m, -5, 1).size(), 1u);
  EXPECT_TRUE(SampleSurface(Mesh{}, 10, 1).empty());
  Mesh flat;
  flat.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  flat.faces = {{0, 1, 2}};
  EXPECT_TRUE(SampleSurface(flat, 10, 1).empty());  // no area
}

TEST(SampleSurface, SameSeedSamePointsOtherSeedOtherPoints) {
  Mesh m = test::MakeIcosphere(2, 1.0f);
  std::vector<Vec3> a = SampleSurface(m, 4, 42), b = SampleSurface(m, 4, 42);
  std::vector<Vec3> c = SampleSurface(m, 4, 43);
  ASSERT_EQ(a.size(), b.size());
  size_t same_as_c = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i], b[i]) << "sample " << i;
    same_as_c += a[i] == c[i];
  }
  EXPECT_LT(same_as_c, a.size() / 100);
}

// Pins the generator and the arithmetic: a change here changes every reported metric.
TEST(SampleSurface, GoldenPointsForSeedOne) {
  std::vector<Vec3> s = SampleSurface(Square(0), 2, 1);
  ASSERT_EQ(s.size(), 4u);
  // Hex floats: exact. Decimal: (0.666531861, 0.508493423) (0.44672814, 0.936668932)
  // (0.11007382, 0.53433013) (0.250842869, 0.635721743); grouped by face, face 0 (x > y) first.
  const Vec3 golden[4] = {{0x1.5543aap-1f, 0x1.04594p-1f, 0},
                          {0x1.c9731ap-2f, 0x1.df9312p-1f, 0},
                          {0x1.c2dcc4p-4f, 0x1.1193b8p-1f, 0},
                          {0x1.00dcf4p-2f, 0x1.457d52p-1f, 0}};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(s[i], golden[i]) << "sample " << i;
}

TEST(SampleSurface, PointsLieOnTheSurface) {
  Mesh m = test::MakeIcosphere(2, 1.0f);
  TriangleBvh bvh(m);
  for (const Vec3& p : SampleSurface(m, 5, 3)) ASSERT_LT(bvh.Closest(p).distance, 1e-6f);
}

TEST(SampleSurface, FacesAreChosenInProportionToArea) {
  std::vector<Vec3> s = SampleSurface(TwoTriangles(), 5000, 9);
  ASSERT_EQ(s.size(), 10000u);
  size_t big = 0;
  for (const Vec3& p : s) big += p.z() > 5;
  // Binomial(10000, 3/4): standard deviation 0.0043; this is a 4.6 sigma band.
  EXPECT_NEAR(double(big) / s.size(), 0.75, 0.02);
}

TEST(SampleSurface, PointsAreUniformInsideAFace) {
  // Right triangle (0,0) (1,0) (0,1): the corner triangle x + y < 1/2 has a quarter of its area,
  // and so does the strip x > 1/2 (the triangle (1/2,0) (1,0) (1/2,1/2)).
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}};
  std::vector<Vec3> s = SampleSurface(m, 20000, 5);
  size_t corner = 0, strip = 0;
  for (const Vec3& p : s) {
    ASSERT_GE(p.x(), 0.0f);
    ASSERT_GE(p.y(), 0.0f);
    ASSERT_LE(p.x() + p.y(), 1.0f + 1e-6f);
    corner += p.x() + p.y() < 0.5f;
    strip += p.x() > 0.5f;
  }
  EXPECT_NEAR(double(corner) / s.size(), 0.25, 0.013);  // sd 0.003
  EXPECT_NEAR(double(strip) / s.size(), 0.25, 0.013);
}

TEST(SampleSurface, IgnoresFacesWithBadIndicesOrCorners) {
  Mesh m = Square(0);
  m.positions.push_back({NAN, 5, 5});
  m.faces.push_back({0, 1, 4});
  m.faces.push_back({0, 1, 77});
  std::vector<Vec3> s = SampleSurface(m, 10, 2);
  EXPECT_EQ(s.size(), 40u);
  for (const Vec3& p : s) ASSERT_TRUE(p.allFinite() && p.z() == 0 && p.x() >= 0 && p.x() <= 1);
}

// --- Directed and frame errors

TEST(Metrics, ParallelPlanesAreTheirOffsetApart) {
  TriangleBvh upper(Square(0.25f));
  DirectedError e = DirectedSurfaceError(Square(0), upper, {});
  EXPECT_EQ(e.samples, 20u);
  EXPECT_NEAR(e.rms, 0.25, 1e-7);
  EXPECT_NEAR(e.mean, 0.25, 1e-7);
  EXPECT_NEAR(e.max, 0.25, 1e-7);
  for (float d : VertexDistances(Square(0), upper)) EXPECT_NEAR(d, 0.25f, 1e-7f);
}

TEST(Metrics, ConcentricSpheresAreAboutTheRadiusDifferenceApart) {
  Mesh inner = test::MakeIcosphere(5, 1.0f), outer = test::MakeIcosphere(5, 1.1f);
  MetricOptions o;
  o.samples_per_face = 2;
  FrameError e = CompareFrames(inner, outer, o);
  // The flat faces sit up to ~2e-4 inside the true spheres, so distances are 0.1 +- 3e-4.
  EXPECT_NEAR(e.rms_source_to_decoded, 0.1, 1e-3);
  EXPECT_NEAR(e.rms_decoded_to_source, 0.1, 1e-3);
  EXPECT_EQ(e.rms_sym, std::max(e.rms_source_to_decoded, e.rms_decoded_to_source));
  EXPECT_NEAR(e.hausdorff, 0.1, 1e-3);
  EXPECT_GE(e.hausdorff, e.rms_sym);
}

TEST(Metrics, IdenticalMeshesHaveNoError) {
  Mesh m = test::MakeIcosphere(3, 1.0f);
  FrameError e = CompareFrames(m, m);
  EXPECT_LT(e.rms_sym, 1e-7);
  EXPECT_LT(e.hausdorff, 1e-6);
}

TEST(Metrics, ForwardAndBackwardDifferWhenOneSurfaceCoversMore) {
  // A unit square against its left half: left -> full is 0, full -> left is not.
  Mesh half;
  half.positions = {{0, 0, 0}, {0.5f, 0, 0}, {0.5f, 1, 0}, {0, 1, 0}};
  half.faces = {{0, 1, 2}, {0, 2, 3}};
  MetricOptions o;
  o.samples_per_face = 2000;
  FrameError e = CompareFrames(Square(0), half, o);
  EXPECT_LT(e.rms_decoded_to_source, 1e-7);
  // full -> half: half the samples at distance U(0, 1/2): rms = sqrt(1/2 * 1/12) = 0.2041.
  EXPECT_NEAR(e.rms_source_to_decoded, std::sqrt(1.0 / 24), 0.01);
  EXPECT_NEAR(e.hausdorff, 0.5, 0.01);
  EXPECT_EQ(e.rms_sym, e.rms_source_to_decoded);
}

TEST(Metrics, ResultsDoNotDependOnTheThreadCount) {
  Mesh a = test::MakeIcosphere(3, 1.0f), b = test::MakeIcosphere(2, 1.05f, Vec3(0.02f, 0, 0));
  MetricOptions o1, o2, o3;
  o1.threads = 1;
  o2.threads = 2;
  o3.threads = 5;
  TriangleBvh tb(b);
  DirectedError d1 = DirectedSurfaceError(a, tb, o1), d2 = DirectedSurfaceError(a, tb, o2);
  DirectedError d3 = DirectedSurfaceError(a, tb, o3);
  ASSERT_GT(d1.samples, 3 * 4096u);  // several chunks
  EXPECT_EQ(d1.rms, d2.rms);
  EXPECT_EQ(d1.mean, d2.mean);
  EXPECT_EQ(d1.max, d2.max);
  EXPECT_EQ(d1.rms, d3.rms);
  EXPECT_EQ(d1.mean, d3.mean);
  FrameError f1 = CompareFrames(a, b, o1), f2 = CompareFrames(a, b, o2);
  EXPECT_EQ(f1.rms_source_to_decoded, f2.rms_source_to_decoded);
  EXPECT_EQ(f1.rms_decoded_to_source, f2.rms_decoded_to_source);
  EXPECT_EQ(f1.hausdorff, f2.hausdorff);
  EXPECT_EQ(VertexDistances(a, tb, 1), VertexDistances(a, tb, 2));
}

TEST(Metrics, EmptyMeshes) {
  DirectedError none = DirectedSurfaceError(Mesh{}, TriangleBvh(Square(0)));
  EXPECT_EQ(none.samples, 0u);
  EXPECT_EQ(none.rms, 0);
  DirectedError to_empty = DirectedSurfaceError(Square(0), TriangleBvh(Mesh{}));
  EXPECT_EQ(to_empty.samples, 20u);
  EXPECT_TRUE(std::isinf(to_empty.rms) && std::isinf(to_empty.max));
  std::vector<float> d = VertexDistances(Square(0), TriangleBvh());
  ASSERT_EQ(d.size(), 4u);
  EXPECT_TRUE(std::isinf(d[0]));
}

TEST(Metrics, SummarizeSequenceFollowsThePaperFormula) {
  std::vector<FrameError> frames(3);
  frames[0] = {1.0, 2.0, 2.0, 5.0};
  frames[1] = {2.0, 2.0, 2.0, 7.0};
  frames[2] = {3.0, 2.5, 3.0, 4.0};
  // sum fwd = 6, sum bwd = 6.5 -> rmse = 6.5 / 3. (Not the mean of per-frame maxima, 7/3.)
  SequenceError s = SummarizeSequence(frames, 2.0);
  EXPECT_DOUBLE_EQ(s.rmse_seq, 6.5 / 3);
  EXPECT_DOUBLE_EQ(s.hausdorff, 7.0);
  EXPECT_DOUBLE_EQ(s.diag, 2.0);
  EXPECT_DOUBLE_EQ(s.rmse_seq_over_diag, 6.5 / 6);
  EXPECT_DOUBLE_EQ(s.hausdorff_over_diag, 3.5);
  frames[2].rms_source_to_decoded = 10;  // now the forward sum, 13, dominates
  EXPECT_DOUBLE_EQ(SummarizeSequence(frames, 2.0).rmse_seq, 13.0 / 3);
  SequenceError empty = SummarizeSequence({}, 3.0);
  EXPECT_EQ(empty.rmse_seq, 0);
  EXPECT_EQ(empty.diag, 3.0);
  EXPECT_EQ(SummarizeSequence(frames, 0).rmse_seq_over_diag, 0);
}

TEST(Metrics, SequenceDiagonalSpansAllFrames) {
  std::vector<Mesh> frames = {Square(0), Square(0)};
  for (Vec3& p : frames[1].positions) p += Vec3(2, 0, 2);  // second frame spans x 2..3, z 2
  EXPECT_NEAR(SequenceDiagonal(frames), std::sqrt(9.0 + 1.0 + 4.0), 1e-6);
  EXPECT_EQ(SequenceDiagonal({}), 0);
}

// --- Real frames: the BVH path against an independent brute force.

TEST(Metrics, DancerMatchesIndependentBruteForce) {
  EDMC_REQUIRE_SHARED_DATA("tvm/dancer/dancer_fr0006.obj");
  Mesh from = test::ReadMeshOrEmpty(test::SharedData("tvm/dancer/dancer_fr0005.obj"));
  Mesh to = test::ReadMeshOrEmpty(test::SharedData("tvm/dancer/dancer_fr0006.obj"));
  ASSERT_GT(from.faces.size(), 10000u);
  ASSERT_GT(to.faces.size(), 10000u);
  TriangleBvh bvh(to);
  MetricOptions o;
  DirectedError e = DirectedSurfaceError(from, bvh, o);
  std::vector<Vec3> samples = SampleSurface(from, o.samples_per_face, o.seed);
  ASSERT_EQ(e.samples, samples.size());

  // The aggregate is what the per-sample queries say (only the summation order differs).
  double sum2 = 0, maxd = 0;
  for (const Vec3& p : samples) {
    double d = bvh.Closest(p).distance;
    sum2 += d * d;
    maxd = std::max(maxd, d);
  }
  EXPECT_NEAR(e.rms, std::sqrt(sum2 / samples.size()), 1e-12 * e.rms);
  EXPECT_EQ(e.max, maxd);
  EXPECT_GT(e.rms, 1e-4);  // consecutive frames of a dancer do differ

  // Every 701st sample against all triangles, in double, without the BVH.
  double bvh2 = 0, brute2 = 0, worst = 0;
  size_t n = 0;
  for (size_t i = 0; i < samples.size(); i += 701, ++n) {
    double d_bvh = bvh.Closest(samples[i]).distance;
    double d_brute = BruteForceDistance(to, samples[i]);
    bvh2 += d_bvh * d_bvh;
    brute2 += d_brute * d_brute;
    worst = std::max(worst, std::abs(d_bvh - d_brute) / std::max(d_brute, 1e-6));
  }
  ASSERT_GT(n, 500u);
  std::printf("dancer fr5->fr6: rms %.6g, %zu brute-force samples, worst relative diff %.3g\n",
              e.rms, n, worst);
  EXPECT_NEAR(std::sqrt(bvh2 / n), std::sqrt(brute2 / n), 1e-6 * std::sqrt(brute2 / n));
  EXPECT_LT(worst, 1e-6) << "worst per-sample relative difference";
}

TEST(Metrics, DancerFrameAgainstItselfIsZero) {
  EDMC_REQUIRE_SHARED_DATA("tvm/dancer/dancer_fr0005.obj");
  Mesh m = test::ReadMeshOrEmpty(test::SharedData("tvm/dancer/dancer_fr0005.obj"));
  MetricOptions o;
  o.samples_per_face = 2;
  FrameError e = CompareFrames(m, m, o);
  EXPECT_LT(e.rms_sym, 1e-7);
  EXPECT_LT(e.hausdorff, 1e-6);
}

}  // namespace
}  // namespace edmc
