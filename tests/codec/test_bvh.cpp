// ClosestPointOnTriangle in every Voronoi region, and TriangleBvh against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "codec/geometry/bvh.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

// Uniform in [lo, hi) from the raw mt19937 output (the std:: distributions differ by library).
float Uniform(std::mt19937& rng, float lo, float hi) {
  return lo + (hi - lo) * float(rng() >> 8) * (1.0f / 16777216.0f);
}

Vec3 RandomVec(std::mt19937& rng, float lo, float hi) {
  return Vec3(Uniform(rng, lo, hi), Uniform(rng, lo, hi), Uniform(rng, lo, hi));
}

// test::MakeIcosphere with each vertex's radius scaled by a random factor in [1-noise, 1+noise].
Mesh NoisySphere(int levels, float radius, float noise, uint32_t seed = 7) {
  Mesh m = test::MakeIcosphere(levels, radius);
  std::mt19937 rng(seed);
  for (Vec3& p : m.positions) p *= 1 + Uniform(rng, -noise, noise);
  return m;
}


float BruteForceDistance(const Mesh& m, const Vec3& q) {
  double best = INFINITY;
  for (const Face& f : m.faces) {
    Vec3 c = ClosestPointOnTriangle(q, m.positions[f[0]], m.positions[f[1]], m.positions[f[2]]);
    best = std::min(best, (q.cast<double>() - c.cast<double>()).norm());
  }
  return float(best);
}

// The hit must be self-consistent: the point is on its face with the given weights, and
// `distance` is its distance to the query.
void ExpectConsistentHit(const Mesh& m, const Vec3& q, const ClosestHit& h, float tol) {
  ASSERT_TRUE(h.found());
  ASSERT_LT(h.face, m.faces.size());
  const Face& f = m.faces[h.face];
  Vec3 p = h.barycentric[0] * m.positions[f[0]] + h.barycentric[1] * m.positions[f[1]] +
           h.barycentric[2] * m.positions[f[2]];
  EXPECT_NEAR(h.barycentric.sum(), 1.0f, 1e-6f);
  EXPECT_GE(h.barycentric.minCoeff(), 0.0f);
  EXPECT_LT((p - h.point).norm(), tol);
  EXPECT_NEAR((q - h.point).norm(), h.distance, tol);
}

struct RegionCase {
  const char* region;
  Vec3 query, point, bary;
};

TEST(ClosestPointOnTriangle, EveryVoronoiRegion) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const RegionCase cases[] = {
      {"vertex a", {-1, -2, 0.3f}, {0, 0, 0}, {1, 0, 0}},
      {"vertex b", {2, -0.5f, -1}, {1, 0, 0}, {0, 1, 0}},
      {"vertex c", {-0.5f, 3, 2}, {0, 1, 0}, {0, 0, 1}},
      {"edge ab", {0.25f, -1, 0.5f}, {0.25f, 0, 0}, {0.75f, 0.25f, 0}},
      {"edge ac", {-2, 0.75f, -0.5f}, {0, 0.75f, 0}, {0.25f, 0, 0.75f}},
      {"edge bc", {1, 1, 0.25f}, {0.5f, 0.5f, 0}, {0, 0.5f, 0.5f}},
      {"face", {0.25f, 0.5f, -0.7f}, {0.25f, 0.5f, 0}, {0.25f, 0.25f, 0.5f}},
  };
  for (const RegionCase& rc : cases) {
    Vec3 bary;
    Vec3 p = ClosestPointOnTriangle(rc.query, a, b, c, &bary);
    EXPECT_LT((p - rc.point).norm(), 1e-6f) << rc.region << ": got " << p.transpose();
    EXPECT_LT((bary - rc.bary).norm(), 1e-6f) << rc.region << ": got " << bary.transpose();
  }
}

TEST(ClosestPointOnTriangle, DegenerateTrianglesActLikeTheirEdges) {
  Vec3 bary;
  // Collinear corners: the triangle is the segment from (0,0,0) to (2,0,0).
  Vec3 p = ClosestPointOnTriangle({1.5f, 1, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, &bary);
  EXPECT_TRUE(p.allFinite() && bary.allFinite());
  EXPECT_LT((p - Vec3(1.5f, 0, 0)).norm(), 1e-6f);
  EXPECT_NEAR(bary.sum(), 1.0f, 1e-6f);
  // All corners coincide.
  p = ClosestPointOnTriangle({1, 2, 3}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}, &bary);
  EXPECT_LT((p - Vec3(1, 1, 1)).norm(), 1e-6f);
  EXPECT_TRUE(bary.allFinite());
  // Two corners coincide: the segment from (0,0,0) to (0,0,4).
  p = ClosestPointOnTriangle({3, 0, 1}, {0, 0, 0}, {0, 0, 4}, {0, 0, 0}, &bary);
  EXPECT_LT((p - Vec3(0, 0, 1)).norm(), 1e-6f);
}

// Optimality against a dense set of points on random triangles: no sample may be closer.
TEST(ClosestPointOnTriangle, NoPointOfTheTriangleIsCloser) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    Vec3 a = RandomVec(rng, -1, 1), b = RandomVec(rng, -1, 1), c = RandomVec(rng, -1, 1);
    Vec3 q = RandomVec(rng, -2, 2);
    Vec3 bary;
    Vec3 p = ClosestPointOnTriangle(q, a, b, c, &bary);
    EXPECT_NEAR(bary.sum(), 1.0f, 1e-6f);
    EXPECT_GE(bary.minCoeff(), 0.0f);
    EXPECT_LT((bary[0] * a + bary[1] * b + bary[2] * c - p).norm(), 1e-5f);
    float d = (q - p).norm();
    const int n = 40;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        Vec3 s = a + (float(i) / n) * (b - a) + (float(j) / n) * (c - a);
        ASSERT_LE(d, (q - s).norm() + 1e-5f) << "trial " << trial;
      }
    }
  }
}

TEST(TriangleBvh, MatchesBruteForceOnNoisySphere) {
  Mesh m = NoisySphere(3, 1.0f, 0.05f);
  TriangleBvh bvh(m);
  EXPECT_EQ(bvh.face_count(), m.faces.size());
  std::mt19937 rng(11);
  for (int i = 0; i < 2000; ++i) {
    Vec3 dir = RandomVec(rng, -1, 1);
    if (dir.norm() < 1e-3f) continue;
    Vec3 q = dir.normalized() * Uniform(rng, 0.0f, 3.0f);
    ClosestHit h = bvh.Closest(q);
    ExpectConsistentHit(m, q, h, 1e-5f);
    ASSERT_NEAR(h.distance, BruteForceDistance(m, q), 1e-6f) << "query " << i;
  }
}

TEST(TriangleBvh, MatchesBruteForceOnDancer) {
  EDMC_REQUIRE_SHARED_DATA("tvm/dancer/dancer_fr0005.obj");
  Mesh m = test::ReadMeshOrEmpty(test::SharedData("tvm/dancer/dancer_fr0005.obj"));
  ASSERT_GT(m.faces.size(), 10000u);
  TriangleBvh bvh(m);
  std::mt19937 rng(5);
  float diag = BoundingBox(m).diagonal();
  for (int i = 0; i < 300; ++i) {
    // Mostly near the surface, as the solver and the metrics query; every tenth far away.
    const Vec3& v = m.positions[rng() % m.positions.size()];
    float spread = i % 10 == 0 ? diag : 0.02f * diag;
    Vec3 q = v + RandomVec(rng, -spread, spread);
    ClosestHit h = bvh.Closest(q);
    ExpectConsistentHit(m, q, h, 1e-5f);
    ASSERT_NEAR(h.distance, BruteForceDistance(m, q), 1e-6f) << "query " << i;
  }
}

Mesh UnitSquare() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TEST(TriangleBvh, MaxDistancePrunes) {
  TriangleBvh bvh(UnitSquare());
  const Vec3 q(0.25f, 0.5f, 0.5f);
  EXPECT_FALSE(bvh.Closest(q, 0.4f).found());
  ClosestHit at_limit = bvh.Closest(q, 0.5f);  // inclusive
  ASSERT_TRUE(at_limit.found());
  EXPECT_FLOAT_EQ(at_limit.distance, 0.5f);
  ClosestHit h = bvh.Closest(q, 0.6f);
  ASSERT_TRUE(h.found());
  EXPECT_FLOAT_EQ(h.distance, 0.5f);
  EXPECT_LT((h.point - Vec3(0.25f, 0.5f, 0)).norm(), 1e-6f);
  EXPECT_EQ(h.face, 1u);  // x < y: the triangle (0, 2, 3)
  EXPECT_TRUE(bvh.Closest({0.5f, 0.5f, 0}, 0.0f).found());
  EXPECT_FALSE(bvh.Closest(q, -1.0f).found());
  EXPECT_FALSE(bvh.Closest(q, NAN).found());
}

TEST(TriangleBvh, EmptyAndNonFiniteInputsGiveNoHit) {
  TriangleBvh none;
  EXPECT_EQ(none.face_count(), 0u);
  EXPECT_FALSE(none.Closest({0, 0, 0}).found());
  TriangleBvh empty{Mesh{}};
  EXPECT_FALSE(empty.Closest({0, 0, 0}).found());
  TriangleBvh square(UnitSquare());
  EXPECT_FALSE(square.Closest({NAN, 0, 0}).found());
  EXPECT_FALSE(square.Closest({INFINITY, 0, 0}).found());
}

TEST(TriangleBvh, SkipsFacesWithBadIndicesOrNonFiniteCorners) {
  Mesh m = UnitSquare();
  m.positions.push_back({NAN, 0, 5});
  m.faces.push_back({0, 1, 99});  // out of range
  m.faces.push_back({0, 1, 4});   // non-finite corner
  m.faces.push_back({0, 1, 4000000000u});
  TriangleBvh bvh(m);
  EXPECT_EQ(bvh.face_count(), 5u);
  ClosestHit h = bvh.Closest({0.5f, 0.1f, 3});
  ASSERT_TRUE(h.found());
  EXPECT_LT(h.face, 2u);
  EXPECT_FLOAT_EQ(h.distance, 3.0f);
  Mesh only_bad;
  only_bad.positions = {{0, 0, 0}};
  only_bad.faces = {{0, 1, 2}};
  EXPECT_FALSE(TriangleBvh(only_bad).Closest({0, 0, 0}).found());
}

// Identical triangles all share one centroid, which SAH binning cannot split.
TEST(TriangleBvh, HandlesStackedIdenticalTriangles) {
  Mesh m = UnitSquare();
  for (int i = 0; i < 500; ++i) m.faces.push_back({0, 1, 2});
  m.positions.push_back({5, 5, 5});
  m.positions.push_back({6, 5, 5});
  m.positions.push_back({5, 6, 5});
  m.faces.push_back({4, 5, 6});
  TriangleBvh bvh(m);
  ClosestHit h = bvh.Closest({5.1f, 5.1f, 6});
  ASSERT_TRUE(h.found());
  EXPECT_EQ(h.face, m.faces.size() - 1);
  EXPECT_FLOAT_EQ(h.distance, 1.0f);
  EXPECT_NEAR(bvh.Closest({0.9f, 0.1f, -2}).distance, 2.0f, 1e-6f);
}

// Ties go to the lower face index whatever the tree's shape (Embree's builder may change it): a
// copy of the mesh's faces stacked after shuffled ones and queried near each face's interior
// must name the first copy, and the distance must not change.
TEST(TriangleBvh, TiesGoToTheLowerFaceIndex) {
  const Mesh base = NoisySphere(2, 1.0f, 0.05f);
  Mesh m = base;
  std::vector<Face> shuffled = base.faces;
  std::mt19937 rng(5);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  m.faces = shuffled;
  m.faces.insert(m.faces.end(), base.faces.begin(), base.faces.end());  // each face twice
  const TriangleBvh bvh(m), once(base);
  for (size_t i = 0; i < base.faces.size(); i += 7) {
    const Face& f = base.faces[i];
    const Vec3 q = 1.2f * (base.positions[f[0]] + base.positions[f[1]] + base.positions[f[2]]) / 3.0f;
    const ClosestHit h = bvh.Closest(q), o = once.Closest(q);
    ASSERT_TRUE(h.found() && o.found());
    ASSERT_LT(h.face, shuffled.size()) << "the later copy of a face won a tie";
    EXPECT_EQ(h.distance, o.distance);
  }
}

TEST(TriangleBvh, ConcurrentQueriesMatchSequentialOnes) {
  Mesh m = NoisySphere(3, 1.0f, 0.1f);
  TriangleBvh bvh(m);
  std::mt19937 rng(2);
  std::vector<Vec3> queries(4000);
  for (Vec3& q : queries) q = RandomVec(rng, -1.5f, 1.5f);
  std::vector<ClosestHit> seq(queries.size()), par(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) seq[i] = bvh.Closest(queries[i]);
  auto run = [&](size_t begin) {
    for (size_t i = begin; i < queries.size(); i += 2) par[i] = bvh.Closest(queries[i]);
  };
  std::thread t0(run, 0), t1(run, 1);
  t0.join();
  t1.join();
  for (size_t i = 0; i < queries.size(); ++i) {
    ASSERT_EQ(seq[i].face, par[i].face);
    ASSERT_EQ(seq[i].distance, par[i].distance);
  }
}

}  // namespace
}  // namespace edmc
