// The extractor D (issue 3 item 3, method.md section 4): it must recover a non-rigid motion
// against a target meshed on its own, and handle bad input, cancellation and real captures.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>

#include "codec/geometry/bvh.h"
#include "codec/deform/deformation.h"
#include "codec/deform/solver.h"
#include "codec/io/mesh_io.h"
#include "codec/metrics/metro.h"
#include "codec/deform/node_graph.h"
#include "codec/deform/uniform_nodes.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

// A smooth non-rigid motion of a unit-height capsule: bend about z growing with height, a twist
// about y, and a drift. Tip displacement ~0.15 (15% of the height).
Vec3 Bend(const Vec3& p) {
  const float bend = 0.35f * p.y(), twist = 0.4f * p.y();
  const Vec3 twisted = Eigen::AngleAxisf(twist, Vec3::UnitY()) * p;
  const Vec3 pivot(0, 0.0f, 0);
  return Eigen::AngleAxisf(bend, Vec3::UnitZ()) * (twisted - pivot) + pivot + Vec3(0.02f, 0.01f, -0.015f);
}

Mesh Moved(Mesh m, Vec3 (*f)(const Vec3&)) {
  for (Vec3& p : m.positions) p = f(p);
  return m;
}

struct Model {
  std::vector<uint32_t> nodes;
  Binding binding;
  NodeGraph graph;
};

Model BuildModel(const Mesh& reference, int node_count) {
  Model m;
  m.nodes = SampleUniformNodes(reference, node_count);
  m.binding = ComputeBinding(reference, m.nodes, 4);
  std::vector<Vec3> p;
  for (uint32_t v : m.nodes) p.push_back(reference.positions[v]);
  m.graph = BuildNodeGraphFromBinding(m.binding, p);
  return m;
}

Mesh Deformed(const Mesh& current, const Model& m, const std::vector<NodeTransform>& t) {
  Mesh out = current;
  out.positions = ApplyDeformation(current.positions, m.nodes, m.binding, t);
  return out;
}

double SymmetricRms(const Mesh& target, const Mesh& candidate) {
  MetricOptions o;
  o.samples_per_face = 3;
  return CompareFrames(target, candidate, o).rms_sym;
}

TEST(EdSolver, RecoversBendAndTwistAgainstRetessellatedTarget) {
  const Mesh source = test::MakeCapsule(Vec3(0, 0.15f, 0), Vec3(0, 0.85f, 0), 0.15f, 10, 40);
  const Mesh target = Moved(test::MakeCapsule(Vec3(0, 0.15f, 0), Vec3(0, 0.85f, 0), 0.15f, 7, 29), Bend);
  ASSERT_NE(source.vertex_count(), target.vertex_count());
  const Model m = BuildModel(source, 60);
  auto solved = SolveDeformation(source, m.nodes, m.binding, m.graph, target, SolverOptions{});
  ASSERT_TRUE(solved.ok()) << solved.status().message();
  const double before = SymmetricRms(target, source);
  const double after = SymmetricRms(target, Deformed(source, m, solved->transforms));
  RecordProperty("before", std::to_string(before));
  RecordProperty("after", std::to_string(after));
  std::printf("capsule: rms before %.4g after %.4g (x%.1f), %.3fs, %d rounds, %d solves\n", before, after,
              before / after, solved->stats.seconds, solved->stats.outer_iterations, solved->stats.inner_iterations);
  EXPECT_LT(after, before / 10);
  // The residual left is tessellation: both capsules approximate the same smooth surface.
  EXPECT_LT(after, 3e-3);
  EXPECT_GT(solved->stats.source_matches, source.vertex_count() / 2);
}

TEST(EdSolver, FollowsAWalkingFigureWithChangingTessellation) {
  const Mesh source = test::MakeFigure(0.10f, 2);
  const Mesh target = test::MakeFigure(0.14f, 3);
  ASSERT_NE(source.vertex_count(), target.vertex_count());
  const Model m = BuildModel(source, 80);
  auto solved = SolveDeformation(source, m.nodes, m.binding, m.graph, target, SolverOptions{});
  ASSERT_TRUE(solved.ok()) << solved.status().message();
  const double before = SymmetricRms(target, source);
  const double after = SymmetricRms(target, Deformed(source, m, solved->transforms));
  std::printf("figure: rms before %.4g after %.4g (x%.1f), %.3fs\n", before, after, before / after, solved->stats.seconds);
  EXPECT_LT(after, before / 3);
}

TEST(EdSolver, IdenticalTargetGivesNearIdentity) {
  const Mesh source = test::MakeCapsule(Vec3(0, 0, 0), Vec3(0, 1, 0), 0.2f, 8, 24);
  const Model m = BuildModel(source, 30);
  auto solved = SolveDeformation(source, m.nodes, m.binding, m.graph, source, SolverOptions{});
  ASSERT_TRUE(solved.ok()) << solved.status().message();
  for (const NodeTransform& t : solved->transforms) {
    EXPECT_LT(t.rotation.norm(), 1e-3f);
    EXPECT_LT(t.translation.norm(), 1e-4f);
  }
}

TEST(EdSolver, IsDeterministic) {
  const Mesh source = test::MakeFigure(0.3f, 1);
  const Mesh target = test::MakeFigure(0.33f, 2);
  const Model m = BuildModel(source, 40);
  auto a = SolveDeformation(source, m.nodes, m.binding, m.graph, target, SolverOptions{});
  auto b = SolveDeformation(source, m.nodes, m.binding, m.graph, target, SolverOptions{});
  ASSERT_TRUE(a.ok() && b.ok());
  for (size_t j = 0; j < m.nodes.size(); ++j) {
    EXPECT_EQ(a->transforms[j].rotation, b->transforms[j].rotation);
    EXPECT_EQ(a->transforms[j].translation, b->transforms[j].translation);
  }
}

TEST(EdSolver, ScaleInvariant) {
  // The same problem in units 10x larger gives the same rotations and 10x the translations:
  // every threshold is relative to the mesh size.
  const Mesh source = test::MakeFigure(0.5f, 1);
  const Mesh target = test::MakeFigure(0.53f, 2);
  auto scaled = [](Mesh m) {
    for (Vec3& p : m.positions) p *= 10.0f;
    return m;
  };
  const Model m = BuildModel(source, 40);
  auto a = SolveDeformation(source, m.nodes, m.binding, m.graph, target, SolverOptions{});
  auto b = SolveDeformation(scaled(source), m.nodes, m.binding, m.graph, scaled(target), SolverOptions{});
  ASSERT_TRUE(a.ok() && b.ok());
  double rot = 0, trans = 0;
  for (size_t j = 0; j < m.nodes.size(); ++j) {
    rot = std::max(rot, double((a->transforms[j].rotation - b->transforms[j].rotation).norm()));
    trans = std::max(trans, double((10.0f * a->transforms[j].translation - b->transforms[j].translation).norm()));
  }
  EXPECT_LT(rot, 1e-2);
  EXPECT_LT(trans, 1e-2);
}

TEST(EdSolver, RejectsBadInputWithoutNaN) {
  const Mesh source = test::MakeCapsule(Vec3(0, 0, 0), Vec3(0, 1, 0), 0.2f, 6, 16);
  const Model m = BuildModel(source, 20);
  Mesh nan_source = source;
  nan_source.positions[5].x() = NAN;
  auto r = SolveDeformation(nan_source, m.nodes, m.binding, m.graph, source, SolverOptions{});
  EXPECT_EQ(r.status().code(), ErrorCode::kBadInput);
  EXPECT_NE(r.status().message().find("vertex 5"), std::string::npos) << r.status().message();
  Mesh inf_target = source;
  inf_target.positions[2].y() = INFINITY;
  EXPECT_EQ(SolveDeformation(source, m.nodes, m.binding, m.graph, inf_target, SolverOptions{}).status().code(),
            ErrorCode::kBadInput);
  NodeGraph small = m.graph;
  small.neighbours.pop_back();
  EXPECT_EQ(SolveDeformation(source, m.nodes, m.binding, small, source, SolverOptions{}).status().code(),
            ErrorCode::kBadInput);
  std::vector<uint32_t> bad_nodes = m.nodes;
  bad_nodes[0] = 1000000;
  EXPECT_EQ(SolveDeformation(source, bad_nodes, m.binding, m.graph, source, SolverOptions{}).status().code(),
            ErrorCode::kBadInput);
  // A GoF's solver refuses a frame without the GoF's topology.
  auto solver = DeformationSolver::Create(source, m.nodes, m.binding, m.graph, SolverOptions{});
  ASSERT_TRUE(solver.ok());
  const Mesh other = test::MakeIcosphere(1, 1.0f);
  EXPECT_EQ(solver->Solve(other, SurfaceIndex(source)).status().code(), ErrorCode::kBadInput);
  SolverOptions bad;
  bad.initial.resize(3);
  EXPECT_EQ(SolveDeformation(source, m.nodes, m.binding, m.graph, source, bad).status().code(), ErrorCode::kUsage);
  bad = SolverOptions{};
  bad.reg_schedule = {1.0, NAN};
  EXPECT_EQ(SolveDeformation(source, m.nodes, m.binding, m.graph, source, bad).status().code(), ErrorCode::kUsage);
}

TEST(EdSolver, WarmStartFromTheAnswerStaysThere) {
  const Mesh source = test::MakeCapsule(Vec3(0, 0.15f, 0), Vec3(0, 0.85f, 0), 0.15f, 8, 30);
  const Mesh target = Moved(test::MakeCapsule(Vec3(0, 0.15f, 0), Vec3(0, 0.85f, 0), 0.15f, 6, 23), Bend);
  const Model m = BuildModel(source, 40);
  auto cold = SolveDeformation(source, m.nodes, m.binding, m.graph, target, SolverOptions{});
  ASSERT_TRUE(cold.ok());
  SolverOptions warm_options;
  warm_options.initial = cold->transforms;
  warm_options.reg_schedule = {0.001};  // only the soft stage: it must not walk away
  auto warm = SolveDeformation(source, m.nodes, m.binding, m.graph, target, warm_options);
  ASSERT_TRUE(warm.ok());
  const double cold_error = SymmetricRms(target, Deformed(source, m, cold->transforms));
  const double warm_error = SymmetricRms(target, Deformed(source, m, warm->transforms));
  EXPECT_LT(warm_error, 1.2 * cold_error);
  // Without the warm start, the soft stage alone from the identity does worse on this motion.
  SolverOptions soft_only;
  soft_only.reg_schedule = {0.001};
  auto soft = SolveDeformation(source, m.nodes, m.binding, m.graph, target, soft_only);
  ASSERT_TRUE(soft.ok());
  EXPECT_GT(SymmetricRms(target, Deformed(source, m, soft->transforms)), 1.5 * warm_error);
}

TEST(EdSolver, FarTargetLeavesTheMeshInPlace) {
  // Nothing within the rejection distance: no data, so the regulariser keeps the identity.
  const Mesh source = test::MakeCapsule(Vec3(0, 0, 0), Vec3(0, 1, 0), 0.2f, 6, 16);
  Mesh far = source;
  for (Vec3& p : far.positions) p += Vec3(50, 0, 0);
  const Model m = BuildModel(source, 20);
  auto r = SolveDeformation(source, m.nodes, m.binding, m.graph, far, SolverOptions{});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->stats.source_matches, 0u);
  for (const NodeTransform& t : r->transforms) {
    EXPECT_TRUE(t.rotation.allFinite() && t.translation.allFinite());
    EXPECT_LT(t.translation.norm(), 1e-6f);
  }
}

TEST(EdSolver, Cancels) {
  const Mesh source = test::MakeFigure(0.1f, 1);
  const Mesh target = test::MakeFigure(0.15f, 1);
  const Model m = BuildModel(source, 30);
  std::atomic<bool> cancel{true};
  EXPECT_EQ(SolveDeformation(source, m.nodes, m.binding, m.graph, target, SolverOptions{}, &cancel).status().code(),
            ErrorCode::kCancelled);
}

TEST(EdSolver, DancerFrame5To6) {
  EDMC_REQUIRE_SHARED_DATA("tvm/dancer");
  auto frame = [](int i) {
    char name[64];
    std::snprintf(name, sizeof name, "tvm/dancer/dancer_fr%04d.obj", i);
    return ReadMesh(test::SharedData(name));
  };
  auto current = frame(5), target = frame(6);
  ASSERT_TRUE(current.ok()) << current.status().message();
  ASSERT_TRUE(target.ok()) << target.status().message();
  const Model m = BuildModel(*current, 150);
  auto solved = SolveDeformation(*current, m.nodes, m.binding, m.graph, *target, SolverOptions{});
  ASSERT_TRUE(solved.ok()) << solved.status().message();
  const double before = SymmetricRms(*target, *current);
  const double after = SymmetricRms(*target, Deformed(*current, m, solved->transforms));
  std::printf("dancer 5->6: rms before %.4g after %.4g (ratio %.3f), %.3fs, %d rounds, %d solves\n", before, after,
              after / before, solved->stats.seconds, solved->stats.outer_iterations, solved->stats.inner_iterations);
  EXPECT_LE(after, before / 3);
}

}  // namespace
}  // namespace edmc
