// Key-node layouts (method.md 5, issues 8 and 17): the ADMM optimiser's reduced GT, its one-at-a-
// time sweep (re-pricing on the cached fit), its schedule, its stops, its failed-fit guard, its
// determinism and its guard against unbound vertices; the uniform layout's seeds; the
// simplification layout; node-set reuse across GoFs, bit-exact and seekable.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "codec/core/parallel.h"
#include "codec/decoder.h"
#include "codec/deform/admm_internal.h"
#include "codec/deform/admm_nodes.h"
#include "codec/deform/deformation.h"
#include "codec/deform/gof_model.h"
#include "codec/deform/simplify_nodes.h"
#include "codec/deform/uniform_nodes.h"
#include "codec/encoder.h"
#include "codec/geometry/topology.h"
#include "codec/io/frame_source.h"
#include "codec/io/mesh_io.h"
#include "codec/metrics/frame_estimate.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc {
namespace {

// A walking figure: the reference (phase 0) and the key frame a few steps later.
struct FramePair {
  Mesh reference = test::MakeFigure(0.0f, 2);
  Mesh key = test::MakeFigure(0.12f, 2);
};

// Transforms that differ per node: small rotations and translations, deterministic.
std::vector<NodeTransform> SomeTransforms(size_t n) {
  std::vector<NodeTransform> p(n);
  for (size_t j = 0; j < n; ++j) {
    const float a = 0.05f * float(j % 7) - 0.15f;
    p[j].rotation = Vec3(a, -0.5f * a, 0.3f * a);
    p[j].translation = Vec3(0.01f * float(j % 5), -0.02f * float(j % 3), 0.015f * float(j % 4));
  }
  return p;
}

TEST(ReducedGt, EqualsTheFullGtWithTheNodeTakenOut) {
  // Algorithm 2: removing node j re-deforms only its control region, from the cached positions.
  // The full GT with j's weight zeroed and the rest renormalised must agree on every vertex of
  // the region (to float rounding: 1e-5 of the figure's 1.8 units), and nowhere else change.
  const Mesh ref = test::MakeFigure(0.0f, 2);
  const std::vector<uint32_t> nodes = SampleUniformNodes(ref, 40);
  const Binding b = ComputeBinding(ref, nodes, 4);
  const std::vector<NodeTransform> p = SomeTransforms(nodes.size());
  const std::vector<Vec3> deformed = ApplyDeformation(ref.positions, nodes, b, p);
  const std::vector<Eigen::Matrix3f> rotations = NodeRotations(p);
  const std::vector<std::vector<uint32_t>> regions = ControlRegions(b, nodes.size());
  size_t checked = 0;
  for (uint32_t j : {0u, 7u, 19u, 33u}) {
    Binding without = b;
    const size_t q = size_t(b.q);
    for (size_t v = 0; v < b.vertex_count(); ++v) {
      float rest = 0;
      for (size_t k = 0; k < q; ++k) {
        if (without.node[v * q + k] == j) without.weight[v * q + k] = 0;
        rest += without.weight[v * q + k];
      }
      for (size_t k = 0; k < q && rest > 0; ++k) without.weight[v * q + k] /= rest;
    }
    const std::vector<Vec3> full = ApplyDeformation(ref.positions, nodes, without, p);
    std::vector<uint8_t> in_region(ref.vertex_count(), 0);
    for (uint32_t v : regions[j]) {
      in_region[v] = 1;
      float w = 0;
      for (size_t k = 0; k < q; ++k)
        if (b.node[v * q + k] == j) w += b.weight[v * q + k];
      ASSERT_LT(w, 1.0f - 1e-4f) << "vertex " << v << " bound to node " << j << " alone";
      const Vec3 reduced = WithoutNode(deformed[v], ref.positions[v], w, ref.positions[nodes[j]], rotations[j],
                                       p[j].translation);
      EXPECT_LT((reduced - full[v]).norm(), 1e-5f) << "node " << j << " vertex " << v;
      ++checked;
    }
    for (size_t v = 0; v < ref.vertex_count(); ++v) {
      if (in_region[v]) continue;
      EXPECT_LT((full[v] - deformed[v]).norm(), 1e-6f) << "outside node " << j << "'s region";
    }
  }
  EXPECT_GT(checked, 40u);
}

AdmmOptions SmallOptions(int target) {
  AdmmOptions o;
  o.target_nodes = target;
  o.start_nodes = 120;
  return o;
}

Expected<AdmmResult> Optimise(const FramePair& f, const AdmmOptions& o) {
  return OptimiseKeyNodes(f.reference, SurfaceIndex(f.key), o);
}

TEST(AdmmNodes, StopsAtTheTargetWithSortedReferenceVertices) {
  const FramePair f;
  Expected<AdmmResult> r = Optimise(f, SmallOptions(30));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->stopped_by, "target count");
  EXPECT_EQ(r->nodes.size(), 30u);
  EXPECT_TRUE(std::is_sorted(r->nodes.begin(), r->nodes.end()));
  EXPECT_EQ(std::adjacent_find(r->nodes.begin(), r->nodes.end()), r->nodes.end());
  const std::vector<bool> used = ReferencedVertices(f.reference);
  for (uint32_t v : r->nodes) EXPECT_TRUE(used[v]) << v;
  ASSERT_EQ(r->removal_cost.size(), r->nodes.size());
  ASSERT_GE(r->trace.size(), 2u);
  EXPECT_EQ(r->trace.front().nodes, 120);
  for (size_t i = 1; i < r->trace.size(); ++i) EXPECT_LT(r->trace[i].nodes, r->trace[i - 1].nodes);
}

TEST(AdmmNodes, LambdaStopsWhenEveryRemovalCostsMore) {
  const FramePair f;
  Expected<AdmmResult> free_run = Optimise(f, SmallOptions(8));
  ASSERT_TRUE(free_run.ok());
  // A price between the first and the last iteration's cheapest removal: the run stops early,
  // and every node it keeps is worth more than the price.
  const double lambda = free_run->trace[free_run->trace.size() / 2].cheapest;
  ASSERT_GT(lambda, 0);
  AdmmOptions o = SmallOptions(8);
  o.lambda = lambda;
  Expected<AdmmResult> priced = Optimise(f, o);
  ASSERT_TRUE(priced.ok());
  EXPECT_EQ(priced->stopped_by, "lambda");
  EXPECT_GT(priced->nodes.size(), 8u);
  EXPECT_LT(priced->nodes.size(), 120u);
  EXPECT_GT(*std::min_element(priced->removal_cost.begin(), priced->removal_cost.end()), lambda);
}

TEST(AdmmNodes, DistortionBoundKeepsTheStartWhenItIsAlreadyPassed) {
  const FramePair f;
  Expected<AdmmResult> free_run = Optimise(f, SmallOptions(8));
  ASSERT_TRUE(free_run.ok());
  AdmmOptions o = SmallOptions(8);
  o.max_distortion = 0.5 * free_run->trace.front().data_rms;  // already passed at the start
  Expected<AdmmResult> bounded = Optimise(f, o);
  ASSERT_TRUE(bounded.ok());
  EXPECT_EQ(bounded->stopped_by, "distortion");
  EXPECT_EQ(bounded->nodes.size(), 120u);
}

TEST(AdmmNodes, ScheduleRemovesFewNodesPerRefitAndNeverPassesTheTarget) {
  using S = AdmmSettings::Schedule;
  EXPECT_EQ(RemovalBatch(S::kBalanced, 600, 150), 150u);  // 25% while more than twice the target
  EXPECT_EQ(RemovalBatch(S::kBalanced, 300, 150), 30u);   // then 10%
  EXPECT_EQ(RemovalBatch(S::kBalanced, 155, 150), 5u);    // never past the target
  EXPECT_EQ(RemovalBatch(S::kFine, 600, 150), 12u);       // 2%
  EXPECT_EQ(RemovalBatch(S::kFine, 160, 150), 3u);
  EXPECT_EQ(RemovalBatch(S::kFine, 151, 150), 1u);        // at least one
  EXPECT_EQ(RemovalBatch(S::kSingle, 600, 150), 1u);
  EXPECT_EQ(RemovalBatch(S::kSingle, 150, 150), 0u);
}

TEST(AdmmSweep, RemovesOneAtATimeAndRepricesOnTheUpdatedFit) {
  // After the sweep, its cached deformation must equal GT with the updated binding, and the
  // costs it kept must equal a fresh pricing of that state: every removal saw the current fit.
  const FramePair f;
  const std::vector<uint32_t> nodes = SampleUniformNodes(f.reference, 60);
  GofModel model = BuildGofModel(f.reference, nodes, 4, /*with_graph=*/true);
  const std::vector<NodeTransform> p = SomeTransforms(nodes.size());
  const SurfaceIndex key(f.key);
  const std::vector<float> weight = admm_internal::VertexWeights(f.reference, true);
  admm_internal::DataTerm d = admm_internal::FindData(
      f.reference, ApplyDeformation(f.reference.positions, model.node_vertices, model.binding, p), key, weight, 1.0f, 0.0);
  std::vector<double> cost = admm_internal::RemovalCosts(f.reference, model, p, d);
  const size_t cheapest = size_t(std::min_element(cost.begin(), cost.end()) - cost.begin());
  const admm_internal::Sweep sweep = admm_internal::SweepRemovals(f.reference, model, p, d, cost, 10, 0, 0);
  ASSERT_EQ(sweep.removed.size(), 10u);
  EXPECT_EQ(sweep.removed.front(), cheapest);
  EXPECT_EQ(sweep.stop, admm_internal::Sweep::kCount);
  const std::vector<Vec3> full = ApplyDeformation(f.reference.positions, model.node_vertices, model.binding, p);
  for (size_t v = 0; v < full.size(); ++v) ASSERT_LT((full[v] - d.deformed[v]).norm(), 1e-5f) << v;
  const std::vector<double> fresh = admm_internal::RemovalCosts(f.reference, model, p, d);
  for (size_t j = 0; j < cost.size(); ++j) {
    if (std::find(sweep.removed.begin(), sweep.removed.end(), j) != sweep.removed.end()) continue;
    if (std::isinf(fresh[j])) EXPECT_TRUE(std::isinf(cost[j])) << "node " << j;
    else EXPECT_NEAR(cost[j], fresh[j], 1e-6 * std::max(1.0, std::abs(fresh[j]))) << "node " << j;
  }
}

// A sweep's starting state: 60 uniform nodes fitted by the solver from the reference to the key.
struct SweepState {
  GofModel model;
  std::vector<NodeTransform> p;
  admm_internal::DataTerm d;
  std::vector<double> cost;
};

SweepState FittedState(const FramePair& f, const SurfaceIndex& key) {
  SweepState s;
  s.model = BuildGofModel(f.reference, SampleUniformNodes(f.reference, 60), 4, /*with_graph=*/true);
  Expected<SolveResult> r = SolveDeformation(f.reference, s.model.node_vertices, s.model.binding, s.model.graph, f.key, {});
  EXPECT_TRUE(r.ok());
  s.p = r->transforms;
  s.d = admm_internal::FindData(f.reference,
                                ApplyDeformation(f.reference.positions, s.model.node_vertices, s.model.binding, s.p), key,
                                admm_internal::VertexWeights(f.reference, true), 1.0f, 0.0);
  s.cost = admm_internal::RemovalCosts(f.reference, s.model, s.p, s.d);
  return s;
}

TEST(AdmmSweep, DistortionBoundStopsAtTheLastSetWithinIt) {
  // One removal at a time without a bound gives the error after each; a bound between the
  // largest error up to removal k-1 and the error after k must stop the bounded sweep after
  // exactly k-1 removals, within the bound: the last set within it, not the first one past it.
  const FramePair f;
  const SurfaceIndex key(f.key);
  SweepState free_run = FittedState(f, key);
  std::vector<double> rms{admm_internal::DataRms(free_run.d)};
  for (int k = 0; k < 40; ++k) {
    admm_internal::SweepRemovals(f.reference, free_run.model, free_run.p, free_run.d, free_run.cost, 1, 0, 0);
    rms.push_back(admm_internal::DataRms(free_run.d));
  }
  size_t k = 1;
  double before = rms[0];
  while (k < rms.size() && rms[k] <= 1.0001 * before) before = std::max(before, rms[k]), ++k;
  ASSERT_LT(k, rms.size()) << "no removal raised the error";
  ASSERT_GT(k, 1u);
  const double bound = 0.5 * (before + rms[k]);
  SweepState bounded = FittedState(f, key);
  const admm_internal::Sweep sweep =
      admm_internal::SweepRemovals(f.reference, bounded.model, bounded.p, bounded.d, bounded.cost, 40, 0, bound);
  EXPECT_EQ(sweep.stop, admm_internal::Sweep::kDistortion);
  EXPECT_EQ(sweep.removed.size(), k - 1);
  EXPECT_LE(admm_internal::DataRms(bounded.d), bound);
  EXPECT_NEAR(admm_internal::DataRms(bounded.d), rms[k - 1], 1e-9);
}

TEST(AdmmSweep, AreaWeightsAverageOneAndFollowTheArea) {
  // Two spheres of one radius, one meshed 4x as densely: their vertices share the same area,
  // so a vertex of the coarse one weighs about 4x a vertex of the fine one.
  const Mesh fine = test::MakeIcosphere(3, 1.0f), coarse = test::MakeIcosphere(2, 1.0f, Vec3(3, 0, 0));
  const Mesh both = test::MergeMeshes({fine, coarse});
  const std::vector<float> w = admm_internal::VertexWeights(both, true);
  double sum = 0, fine_sum = 0, coarse_sum = 0;
  for (size_t v = 0; v < w.size(); ++v) sum += w[v], (v < fine.vertex_count() ? fine_sum : coarse_sum) += w[v];
  EXPECT_NEAR(sum / double(w.size()), 1.0, 1e-4);
  const double ratio = (coarse_sum / double(coarse.vertex_count())) / (fine_sum / double(fine.vertex_count()));
  EXPECT_NEAR(ratio, 4.0, 0.4);
  for (float x : admm_internal::VertexWeights(both, false)) EXPECT_EQ(x, 1.0f);
}

TEST(AdmmNodes, AFailedKeyFrameFitFallsBackToANearerFrame) {
  // The first key is the figure moved far beyond the solver's pair distances: no fit can follow
  // it. The guard fits the second, nearer key instead, and says so.
  const FramePair f;
  Mesh far = f.key;
  for (Vec3& p : far.positions) p += Vec3(1.5f, 0, 0);
  const SurfaceIndex far_index(far), near_index(f.key);
  Expected<AdmmResult> r = OptimiseKeyNodes(f.reference, {&far_index, &near_index}, SmallOptions(30));
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->key_used, 1u);
  EXPECT_LT(r->key_fit_over_diag, AdmmOptions().failed_fit_over_diag);
  Expected<AdmmResult> direct = Optimise(f, SmallOptions(30));
  ASSERT_TRUE(direct.ok());
  EXPECT_EQ(r->nodes, direct->nodes);  // the same as fitting the near key alone
  Expected<AdmmResult> only_far = OptimiseKeyNodes(f.reference, {&far_index}, SmallOptions(30));
  ASSERT_TRUE(only_far.ok());  // with no nearer frame the failed fit is still used
  EXPECT_EQ(only_far->key_used, 0u);
  EXPECT_GT(only_far->key_fit_over_diag, AdmmOptions().failed_fit_over_diag);
}

TEST(AdmmNodes, SameNodesForAnyThreadCount) {
  const FramePair f;
  AdmmResult one, two;
  RunWithThreads(1, [&] { one = *Optimise(f, SmallOptions(30)); });
  RunWithThreads(2, [&] { two = *Optimise(f, SmallOptions(30)); });
  EXPECT_EQ(one.nodes, two.nodes);
  ASSERT_EQ(one.removal_cost.size(), two.removal_cost.size());
  EXPECT_EQ(std::memcmp(one.removal_cost.data(), two.removal_cost.data(), one.removal_cost.size() * sizeof(double)), 0);
}

TEST(AdmmNodes, NeverRemovesTheLastNodeOfAPart) {
  // A small sphere far from a large one: the farthest-point start gives it a few nodes. Removing
  // its last node would leave its vertices unbound (weight 1 on that node): that cost is infinite,
  // so even a target of 4 keeps one there.
  const Mesh big = test::MakeIcosphere(3, 1.0f);
  const Mesh small = test::MakeIcosphere(2, 0.1f, Vec3(3, 0, 0));
  FramePair f;
  f.reference = test::MergeMeshes({big, small});
  Mesh moved_big = big, moved_small = small;
  for (Vec3& p : moved_big.positions) p += Vec3(0.02f, 0, 0);
  for (Vec3& p : moved_small.positions) p = Vec3(3, 0, 0) + 1.2f * (p - Vec3(3, 0, 0));
  f.key = test::MergeMeshes({moved_big, moved_small});
  AdmmOptions o = SmallOptions(4);
  o.start_nodes = 60;
  Expected<AdmmResult> r = Optimise(f, o);
  ASSERT_TRUE(r.ok()) << r.status().message();
  size_t on_small = 0;
  for (uint32_t v : r->nodes) on_small += v >= big.vertex_count();
  EXPECT_GE(on_small, 1u);
  EXPECT_LT(on_small, r->nodes.size());
}

// The key frame's symmetric RMS error predicted from the reference with `nodes`.
double KeyFrameRms(const FramePair& f, const std::vector<uint32_t>& nodes) {
  const GofModel m = BuildGofModel(f.reference, nodes, 4, /*with_graph=*/true);
  const SurfaceIndex key(f.key);
  Expected<SolveResult> r = SolveDeformation(f.reference, m.node_vertices, m.binding, m.graph, f.key, {});
  EXPECT_TRUE(r.ok());
  return EstimateFrameError(PredictFrame(f.reference, m, r->transforms), key).rms_sym();
}

TEST(AdmmNodes, PredictTheKeyFrameBetterThanUniformAtTheSameCount) {
  // The paper's claim (its Fig. 6) on a frame pair where the limbs move and the torso does not,
  // and that the solver can follow (at phase 0.12 every layout's fit fails, 3-4% of the height:
  // removals priced on a failed fit are noise, which is what the failed-fit guard is for).
  FramePair f;
  f.key = test::MakeFigure(0.06f, 2);
  Expected<AdmmResult> r = Optimise(f, SmallOptions(24));
  ASSERT_TRUE(r.ok());
  const double admm = KeyFrameRms(f, r->nodes);
  const double uniform = KeyFrameRms(f, SampleUniformNodes(f.reference, 24));
  EXPECT_LT(admm, uniform);
}

TEST(UniformNodes, SeedZeroIsTheCentreSeedAndOtherSeedsAreOtherEvenLayouts) {
  const Mesh figure = test::MakeFigure(0.0f, 2);
  const std::vector<uint32_t> seed0 = SampleUniformNodes(figure, 40);
  EXPECT_EQ(SampleUniformNodes(figure, 40, 0), seed0);
  // Seed 0 starts at the referenced vertex nearest the bbox centre, as before seeds existed.
  const Vec3 centre = BoundingBox(figure).center();
  const std::vector<bool> used = ReferencedVertices(figure);
  uint32_t nearest = 0;
  for (uint32_t v = 0; v < figure.vertex_count(); ++v)
    if (used[v] && (figure.positions[v] - centre).squaredNorm() < (figure.positions[nearest] - centre).squaredNorm())
      nearest = v;
  EXPECT_TRUE(std::binary_search(seed0.begin(), seed0.end(), nearest));
  // Other seeds: other layouts, each as evenly spread (the largest gap within 1.5x seed 0's).
  auto largest_gap = [&](const std::vector<uint32_t>& nodes) {
    float worst = 0;
    for (uint32_t v = 0; v < figure.vertex_count(); ++v) {
      if (!used[v]) continue;
      float d = 1e9f;
      for (uint32_t n : nodes) d = std::min(d, (figure.positions[v] - figure.positions[n]).norm());
      worst = std::max(worst, d);
    }
    return worst;
  };
  const float gap0 = largest_gap(seed0);
  for (int seed = 1; seed <= 3; ++seed) {
    const std::vector<uint32_t> other = SampleUniformNodes(figure, 40, seed);
    EXPECT_EQ(other.size(), 40u);
    EXPECT_NE(other, seed0) << seed;
    EXPECT_EQ(SampleUniformNodes(figure, 40, seed), other);  // deterministic
    EXPECT_LT(largest_gap(other), 1.5f * gap0) << seed;
  }
}

TEST(SimplifyNodes, ExactCountOfSpreadReferenceVerticesDeterministically) {
  const Mesh sphere = test::MakeUvSphere(24, 48, 1.0f);  // seams and poles: welding matters
  const std::vector<uint32_t> nodes = SimplificationNodes(sphere, 50);
  ASSERT_EQ(nodes.size(), 50u);
  EXPECT_TRUE(std::is_sorted(nodes.begin(), nodes.end()));
  EXPECT_EQ(std::adjacent_find(nodes.begin(), nodes.end()), nodes.end());
  EXPECT_EQ(SimplificationNodes(sphere, 50), nodes);
  // Spread over the sphere: no two nodes at one position (welded seam copies count once), and
  // every point of the sphere within 0.6 of a node (50 evenly spread nodes are ~0.5 apart).
  for (size_t a = 0; a < nodes.size(); ++a)
    for (size_t b = a + 1; b < nodes.size(); ++b)
      EXPECT_GT((sphere.positions[nodes[a]] - sphere.positions[nodes[b]]).norm(), 1e-4f);
  float worst = 0;
  for (const Vec3& p : sphere.positions) {
    float nearest = 1e9f;
    for (uint32_t v : nodes) nearest = std::min(nearest, (p - sphere.positions[v]).norm());
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 0.6f);
}

// ---- node-set reuse across GoFs -------------------------------------------------------------------

EncoderSettings ReuseSettings() {
  EncoderSettings s;
  s.gof_size = 3;
  s.nodes = 24;
  s.node_reuse = 3;  // a fresh set, then two carried
  s.segment_frames = 9;
  s.rt_coding = format::RtCoding::kQuantizedAdaptive;
  s.vertex_errors = false;
  s.mode_decision = false;  // GoFs exactly where --gof puts them
  s.max_drift_over_diag = 0;
  s.patches = false;        // the I-frame's connectivity in every GoF: only the node sets differ
  s.refine_levels = 0;
  return s;
}

TEST(NodeReuse, CarriedSetsDecodeBitExactAndSeek) {
  const std::vector<Mesh> seq = test::MakeFigureSequence(15, /*changing_topology=*/true);
  Expected<EncodeResult> e = EncodeSequence(seq, ReuseSettings());
  ASSERT_TRUE(e.ok()) << e.status().message();
  Expected<ParsedStream> parsed = ParseStream(e->stream.data(), e->stream.size());
  ASSERT_TRUE(parsed.ok()) << parsed.status().message();
  // GoFs start at 0, 3, 6 | 9, 12 (segment at 9): fresh, carried, carried | fresh, carried.
  std::vector<format::NodeLayout> layouts;
  for (const NodeSet& n : parsed->content.node_sets) layouts.push_back(n.layout);
  using L = format::NodeLayout;
  EXPECT_EQ(layouts, (std::vector<L>{L::kUniform, L::kCarried, L::kCarried, L::kUniform, L::kCarried}));
  for (const NodeSet& n : parsed->content.node_sets) {
    EXPECT_TRUE(n.layout != L::kCarried || n.vertices.empty()) << "set " << n.id;
  }

  Expected<DecodeResult> d = DecodeSequence(e->stream);
  ASSERT_TRUE(d.ok()) << d.status().message();
  ASSERT_EQ(d->frames.size(), seq.size());
  for (size_t t = 0; t < seq.size(); ++t) {
    const Mesh& a = e->frames[t].mesh;
    const Mesh& b = d->frames[t].mesh;
    ASSERT_EQ(a.positions.size(), b.positions.size()) << t;
    EXPECT_EQ(std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(Vec3)), 0) << t;
  }
  // Seeking into the second carried GoF decodes the chain it depends on and the same floats.
  std::vector<ReconstructedFrame> sought;
  ASSERT_TRUE(DecodeFrames(*parsed, 7, 9, [&](ReconstructedFrame&& f) {
                sought.push_back(std::move(f));
                return Status::Ok();
              }).ok());
  ASSERT_EQ(sought.size(), 2u);
  for (size_t i = 0; i < 2; ++i)
    EXPECT_EQ(std::memcmp(sought[i].mesh.positions.data(), d->frames[7 + i].mesh.positions.data(),
                          sought[i].mesh.positions.size() * sizeof(Vec3)),
              0);
  // Reuse saves the node indices of every carried GoF.
  EncoderSettings fresh = ReuseSettings();
  fresh.node_reuse = 0;
  Expected<EncodeResult> no_reuse = EncodeSequence(seq, fresh);
  ASSERT_TRUE(no_reuse.ok());
  EXPECT_LT(e->stream_bytes, no_reuse->stream_bytes);
  EXPECT_EQ(EncodeSequence(seq, ReuseSettings())->stream, e->stream);  // deterministic bytes
}

TEST(NodeReuse, AdmmKeysTheFreshSetToItsKeyFrameAndDecodes) {
  const std::vector<Mesh> seq = test::MakeFigureSequence(6, /*changing_topology=*/false);
  EncoderSettings s = ReuseSettings();
  s.node_layout = EncoderSettings::NodeLayout::kAdmm;
  s.node_reuse = 0;
  s.nodes = 20;
  Expected<EncodeResult> e = EncodeSequence(seq, s);
  ASSERT_TRUE(e.ok()) << e.status().message();
  Expected<ParsedStream> parsed = ParseStream(e->stream.data(), e->stream.size());
  ASSERT_TRUE(parsed.ok());
  ASSERT_EQ(parsed->content.node_sets.size(), 2u);
  EXPECT_EQ(parsed->content.node_sets[0].layout, format::NodeLayout::kAdmm);
  EXPECT_EQ(parsed->content.node_sets[0].key_frame, 1u);  // the middle of frames 0..2
  EXPECT_EQ(parsed->content.node_sets[1].key_frame, 4u);
  Expected<DecodeResult> d = DecodeSequence(e->stream);
  ASSERT_TRUE(d.ok()) << d.status().message();
  for (size_t t = 0; t < seq.size(); ++t)
    EXPECT_EQ(std::memcmp(e->frames[t].mesh.positions.data(), d->frames[t].mesh.positions.data(),
                          e->frames[t].mesh.positions.size() * sizeof(Vec3)),
              0)
        << t;
}

TEST(NodeReuse, AdmmFromFilesKeepsTheIFrameSourceWhileItReadsItsKeyFrames) {
  // A file source holds a window of frames and drops the ones before a miss: laying admm nodes
  // reads the key frame (and the guard's nearer frames) ahead of the I-frame, which must not
  // leave the encoder reading a dropped I-frame source (found as a header whose vertex total did
  // not add up; a use after free under ASan). Files must give the stream that memory gives.
  const std::vector<Mesh> seq = test::MakeFigureSequence(9, /*changing_topology=*/true);
  const std::string dir = test::TempDir("admm_files");
  std::vector<std::string> paths;
  for (size_t t = 0; t < seq.size(); ++t) {
    paths.push_back(dir + "/f" + std::to_string(t) + ".obj");
    ASSERT_TRUE(WriteMesh(paths.back(), seq[t], true).ok());
  }
  EncoderSettings s = ReuseSettings();
  s.node_layout = EncoderSettings::NodeLayout::kAdmm;
  s.node_reuse = 0;
  s.nodes = 20;
  s.gof_size = 4;  // GoFs at 0, 4, 8; the window as the CLI's (gof + 1) ends before the next key
  std::vector<Mesh> read;  // the frames as the file source reads them (OBJ rounding)
  for (const std::string& p : paths) read.push_back(*ReadMesh(p));
  Expected<EncodeResult> from_memory = EncodeSequence(read, s);
  ASSERT_TRUE(from_memory.ok()) << from_memory.status().message();
  FileFrames files(paths, size_t(s.gof_size) + 1);
  Expected<EncodeResult> from_files = EncodeSequence(files, s);
  ASSERT_TRUE(from_files.ok()) << from_files.status().message();
  EXPECT_EQ(from_files->stream, from_memory->stream);
  Expected<DecodeResult> d = DecodeSequence(from_files->stream);
  ASSERT_TRUE(d.ok()) << d.status().message();
}

}  // namespace
}  // namespace edmc
