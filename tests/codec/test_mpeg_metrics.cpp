// MPEG D1/D2 on grid-sampled meshes (codec/metrics/mpeg_metrics.h): the grid sampler on shapes
// whose samples are known, D1/D2 on offsets with a closed form, the two directions, the peak,
// determinism and the guards. scripts/mpeg_check.py cross-checks real frames independently
// (docs/results.md (issue 18)).
#include <gtest/gtest.h>

#include <cmath>

#include "codec/metrics/evaluation.h"
#include "codec/metrics/mpeg_metrics.h"
#include "tests/support/mesh_generators.h"

namespace edmc {
namespace {

// The square [x0, x0 + 1] x [0, 1] at height z, two triangles.
Mesh Square(float x0, float z) {
  Mesh m;
  m.positions = {{x0, 0, z}, {x0 + 1, 0, z}, {x0 + 1, 1, z}, {x0, 1, z}};
  m.faces = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

Aabb Box(Vec3 lo, Vec3 hi) {
  Aabb b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

MpegOptions Options(const Aabb& box, int grid) {
  MpegOptions o;
  o.box = box;
  o.grid_size = grid;
  return o;
}

TEST(MpegMetrics, GridSamplesOfASquareAreItsGridNodes) {
  // Step 1/10 over the unit box: the 11 x 11 nodes, each once (the diagonal's nodes and the
  // corners, which the vertices repeat, are merged), all with the face normal.
  const SamplingGrid grid = MakeSamplingGrid(Box({0, 0, 0}, {1, 1, 0}), 11);
  ASSERT_DOUBLE_EQ(grid.step, 0.1);
  Expected<SampledCloud> c = SampleOnGrid(Square(0, 0), grid);
  ASSERT_TRUE(c.ok()) << c.status().message();
  ASSERT_EQ(c->points.size(), 121u);
  for (size_t p = 0; p < c->points.size(); ++p) {
    EXPECT_FLOAT_EQ(std::abs(c->normals[p].z()), 1.0f);
    const double gx = c->points[p].x() / 0.1, gy = c->points[p].y() / 0.1;
    EXPECT_NEAR(gx, std::round(gx), 1e-5);
    EXPECT_NEAR(gy, std::round(gy), 1e-5);
  }
  EXPECT_TRUE(std::is_sorted(c->points.begin(), c->points.end(), [](const Vec3& a, const Vec3& b) {
    return std::make_tuple(a.x(), a.y(), a.z()) < std::make_tuple(b.x(), b.y(), b.z());
  }));
}

TEST(MpegMetrics, VerticesKeepFacesTheGridMisses) {
  // A triangle between grid lines: no grid point, only its three vertices (when asked).
  Mesh m;
  m.positions = {{0.31f, 0.31f, 0}, {0.38f, 0.31f, 0}, {0.31f, 0.38f, 0}};
  m.faces = {{0, 1, 2}};
  const SamplingGrid grid = MakeSamplingGrid(Box({0, 0, 0}, {1, 1, 1}), 11);
  EXPECT_EQ(SampleOnGrid(m, grid, true)->points.size(), 3u);
  EXPECT_EQ(SampleOnGrid(m, grid, false)->points.size(), 0u);
}

TEST(MpegMetrics, NormalOffsetGivesItsSquareInD1AndD2) {
  // The same square lifted by d: every sample sits d above its twin, so D1 = D2 = d^2 both ways.
  const float d = 0.01f;
  const MpegOptions o = Options(Box({0, 0, 0}, {1, 1, 0}), 11);
  Expected<MpegFrameError> e = CompareFramesMpeg(Square(0, 0), Square(0, d), o);
  ASSERT_TRUE(e.ok()) << e.status().message();
  const double d2 = double(d) * double(d);
  EXPECT_NEAR(e->source_to_decoded.d1, d2, 1e-12);
  EXPECT_NEAR(e->decoded_to_source.d1, d2, 1e-12);
  EXPECT_NEAR(e->d2_mse, d2, 1e-12);
  EXPECT_EQ(e->source_to_decoded.points, 121u);
  EXPECT_NEAR(e->d1_psnr, 10 * std::log10(3.0 / d2), 1e-6);  // peak 1: the box's largest side
}

TEST(MpegMetrics, TangentialErrorCountsInD1NotD2) {
  // Sliding the square within its plane moves samples along the surface only: D1 sees it, D2
  // (the error along the normal) is exactly zero.
  const MpegOptions o = Options(Box({0, 0, 0}, {1, 1, 0}), 11);
  Expected<MpegFrameError> e = CompareFramesMpeg(Square(0, 0), Square(0.05f, 0), o);
  ASSERT_TRUE(e.ok());
  EXPECT_GT(e->d1_mse, 1e-4);
  EXPECT_EQ(e->d2_mse, 0.0);
  EXPECT_EQ(e->d2_psnr, kMaxPsnr);
  EXPECT_LT(e->d1_psnr, 60);
}

TEST(MpegMetrics, IdenticalMeshesAreLossless) {
  const Mesh m = test::MakeFigure(0.3f, 2);
  MpegOptions o = Options(BoundingBox(m), 256);
  Expected<MpegFrameError> e = CompareFramesMpeg(m, m, o);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e->d1_mse, 0.0);
  EXPECT_EQ(e->d2_mse, 0.0);
  EXPECT_EQ(e->d1_psnr, kMaxPsnr);
}

TEST(MpegMetrics, DirectionsShowMissingAndExtraSurface) {
  // The source has two squares, the decoded frame one: source_to_decoded sees the missing one,
  // decoded_to_source nothing (its samples are a subset of the source's on the same grid).
  const Mesh source = test::MergeMeshes({Square(0, 0), Square(2, 0)});
  const MpegOptions o = Options(Box({0, 0, 0}, {3, 1, 0}), 31);
  Expected<MpegFrameError> e = CompareFramesMpeg(source, Square(0, 0), o);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e->decoded_to_source.d1, 0.0);
  EXPECT_GT(e->source_to_decoded.d1, 0.5);
  EXPECT_EQ(e->d1_mse, e->source_to_decoded.d1);
  // Swapped, the extra surface shows in decoded_to_source.
  Expected<MpegFrameError> swapped = CompareFramesMpeg(Square(0, 0), source, o);
  EXPECT_EQ(swapped->source_to_decoded.d1, 0.0);
  EXPECT_EQ(swapped->decoded_to_source.d1, e->source_to_decoded.d1);
}

TEST(MpegMetrics, RadialOffsetOfASphereIsMostlyD2) {
  // A sphere grown by 1%: the error is along the normal, so D2 ~ (r eps)^2 (the grids of the
  // two spheres differ, so D1 adds the tangential spacing); D2 <= D1 point by point.
  const Mesh a = test::MakeIcosphere(4, 1.0f), b = test::MakeIcosphere(4, 1.01f);
  MpegOptions o;
  o.box = BoundingBox(a);
  o.grid_size = 256;
  Expected<MpegFrameError> e = CompareFramesMpeg(a, b, o);
  ASSERT_TRUE(e.ok());
  EXPECT_NEAR(e->d2_mse, 1e-4, 0.3e-4);
  for (const MpegDirected& d : {e->source_to_decoded, e->decoded_to_source}) EXPECT_LE(d.d2, d.d1);
}

TEST(MpegMetrics, PsnrAndPeak) {
  EXPECT_NEAR(GeometryPsnr(1e-6, 1.0), 10 * std::log10(3e6), 1e-12);
  EXPECT_EQ(GeometryPsnr(0, 2.0), kMaxPsnr);
  EXPECT_EQ(GeometryPsnr(1e-6, 0), 0.0);
  MpegOptions o = Options(Box({0, 0, 0}, {3, 4, 0}), 1024);
  EXPECT_DOUBLE_EQ(MpegPeak(o), 4.0);  // V-DMC: the largest side
  o.peak_rule = MpegOptions::PeakRule::kDiagonal;
  EXPECT_DOUBLE_EQ(MpegPeak(o), 5.0);
  o.peak = 2.5;
  EXPECT_DOUBLE_EQ(MpegPeak(o), 2.5);
  // Doubling the peak adds 20 log10(2) dB to every PSNR.
  const Mesh s = test::MakeFigure(0.1f, 1), d = test::MakeFigure(0.15f, 1);
  MpegOptions p = Options(BoundingBox(s), 256);
  Expected<MpegFrameError> e1 = CompareFramesMpeg(s, d, p);
  p.peak = 2 * MpegPeak(p);
  Expected<MpegFrameError> e2 = CompareFramesMpeg(s, d, p);
  EXPECT_NEAR(e2->d1_psnr - e1->d1_psnr, 20 * std::log10(2.0), 1e-9);
}

TEST(MpegMetrics, SameFiguresForAnyThreadCount) {
  const Mesh s = test::MakeFigure(0.2f, 3), d = test::MakeFigure(0.25f, 2);
  MpegOptions o = Options(BoundingBox(s), 256);
  o.threads = 1;
  Expected<MpegFrameError> one = CompareFramesMpeg(s, d, o);
  o.threads = 2;
  Expected<MpegFrameError> two = CompareFramesMpeg(s, d, o);
  ASSERT_TRUE(one.ok() && two.ok());
  EXPECT_EQ(one->d1_mse, two->d1_mse);
  EXPECT_EQ(one->d2_mse, two->d2_mse);
  EXPECT_EQ(one->source_to_decoded.d1, two->source_to_decoded.d1);
}

TEST(MpegMetrics, FacesFarBeyondTheBoxAreRefused) {
  // A decoded frame whose faces span thousands of boxes would need billions of grid tests.
  Mesh huge;
  for (int f = 0; f < 8; ++f) {
    const float z = float(f);
    huge.positions.push_back({-5000, -5000, z});
    huge.positions.push_back({5000, -5000, z});
    huge.positions.push_back({0, 5000, z});
    huge.faces.push_back({uint32_t(3 * f), uint32_t(3 * f + 1), uint32_t(3 * f + 2)});
  }
  MpegOptions o = Options(Box({0, 0, 0}, {1, 1, 1}), 64);
  o.max_grid_tests = 1 << 14;  // the source needs 8450; the default, 2^28, takes a second to reach
  Expected<MpegFrameError> e = CompareFramesMpeg(Square(0, 0), huge, o);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.status().code(), ErrorCode::kBadInput);
  EXPECT_NE(e.status().message().find("decoded"), std::string::npos) << e.status().message();
}

TEST(MpegMetrics, SequenceEvaluationMeansTheFramesPsnr) {
  std::vector<Mesh> source = test::MakeFigureSequence(3, true);
  std::vector<Mesh> decoded = test::MakeFigureSequence(3, false);
  std::vector<const Mesh*> views;
  for (const Mesh& m : decoded) views.push_back(&m);
  MpegOptions m;
  m.grid_size = 256;
  Expected<SequenceEvaluation> e = EvaluateSequence(source, views, {}, 0, {}, nullptr, &m);
  ASSERT_TRUE(e.ok()) << e.status().message();
  ASSERT_TRUE(e->mpeg.has_value());
  double mean = 0;
  for (const FrameEvaluation& f : e->frames) {
    ASSERT_TRUE(f.mpeg.has_value());
    mean += f.mpeg->d1_psnr / 3;
  }
  EXPECT_NEAR(e->mpeg->d1_psnr, mean, 1e-9);
  Aabb box;
  for (const Mesh& s : source) box.extend(BoundingBox(s));
  EXPECT_DOUBLE_EQ(e->mpeg->peak, box.extent().maxCoeff());  // the sequence's box, not a frame's
}

}  // namespace
}  // namespace edmc
