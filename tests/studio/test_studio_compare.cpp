// Runs that compare (no GL): the heatmap lock from the pair's own data, B's error carried onto
// A's surface and A - B, which run wins per region and body part, what each image shows, the
// GoF structure of a run, fixed GoFs, and the equal-rate search's probes.
#include <gtest/gtest.h>

#include <cmath>

#include "app/studio/ab_compare.h"
#include "app/studio/image_content.h"
#include "app/studio/jobs.h"
#include "app/studio/model.h"
#include "app/studio/model_queries.h"
#include "app/studio/runs.h"
#include "codec/geometry/bvh.h"
#include "codec/metrics/metro.h"
#include "tests/studio/studio_env.h"
#include "tests/support/mesh_generators.h"

namespace edmc::studio {
namespace {

// A result whose vertex errors are `scale` times SyntheticResult's.
std::shared_ptr<const CodingResult> Scaled(const LoadedSequence& seq, int gof, float scale) {
  auto r = std::make_shared<CodingResult>(*SyntheticResult(seq, gof));
  for (EncodedFrame& f : r->frames)
    for (float& e : f.vertex_error) e *= scale;
  for (auto& e : r->source_error)
    for (float& v : e) v *= scale;
  PrepareDerivedData(r.get(), &seq.frames);
  return r;
}

// SyntheticResult's frames pushed `scale` times as far off the source, with their true errors in
// both directions (A - B measures the surfaces, not the numbers a result carries).
std::shared_ptr<const CodingResult> Displaced(const LoadedSequence& seq, int gof, float scale) {
  auto r = std::make_shared<CodingResult>(*SyntheticResult(seq, gof));
  for (size_t t = 0; t < r->frames.size(); ++t) {
    Mesh& m = r->frames[t].mesh;
    for (size_t v = 0; v < m.vertex_count(); ++v)
      m.positions[v] = seq.frames[t].positions[v] + scale * (m.positions[v] - seq.frames[t].positions[v]);
    r->frames[t].vertex_error = VertexDistances(m, TriangleBvh(seq.frames[t]), 1);
    r->source_error[t] = VertexDistances(seq.frames[t], TriangleBvh(m), 1);
  }
  PrepareDerivedData(r.get(), &seq.frames);
  return r;
}

TEST(Lock, NearestOneTwoFiveStep) {
  EXPECT_DOUBLE_EQ(NiceNearest(0.0011), 0.001);   // not rounded up to 0.002
  EXPECT_DOUBLE_EQ(NiceNearest(0.0015), 0.002);
  EXPECT_DOUBLE_EQ(NiceNearest(0.0034), 0.005);
  EXPECT_DOUBLE_EQ(NiceNearest(0.0031), 0.002);   // log-nearest: 3.1 is nearer 2 than 5
  EXPECT_DOUBLE_EQ(NiceNearest(0.008), 0.01);
  EXPECT_EQ(NiceNearest(0), 0);
  EXPECT_EQ(NiceNearest(-1), 0);
}

// The lock of a comparison comes from the pair's own errors and stays while A or B change.
TEST(Lock, ChosenFromThePairWhenComparingStarts) {
  auto seq = StillFigure(8);
  Model m;
  m.SetSequence(seq);
  m.AddResult(Scaled(*seq, 4, 1.0f));
  m.AddResult(Scaled(*seq, 2, 1.0f));
  const double first = m.view.lock_fraction;
  ASSERT_GT(first, 0);
  m.SetCompare(true);
  std::vector<float> all;
  for (const CodingResult* r : {m.result.get(), m.result_b.get()}) {
    for (const EncodedFrame& f : r->frames) all.insert(all.end(), f.vertex_error.begin(), f.vertex_error.end());
    for (const auto& e : r->source_error) all.insert(all.end(), e.begin(), e.end());
  }
  const double expected = NiceNearest(RobustMax(all) / m.diag());
  EXPECT_DOUBLE_EQ(m.view.lock_fraction, expected);
  EXPECT_LE(m.view.lock_fraction, 1.6 * RobustMax(all) / m.diag()) << "not far above the data";
  EXPECT_GE(m.view.lock_fraction, RobustMax(all) / m.diag() / 1.6);
  // A third run much worse: switching B to it keeps the scale (the runs compare by colour).
  m.AddResult(Scaled(*seq, 4, 8.0f));
  EXPECT_DOUBLE_EQ(m.view.lock_fraction, expected);
  // Starting the comparison again fits the new pair.
  m.SetCompare(false);
  m.SetCompare(true);
  EXPECT_GT(m.view.lock_fraction, expected);
  // A typed lock is never re-chosen.
  m.view.lock_typed = true;
  m.view.lock_fraction = 0.0123;
  m.SetCompare(false);
  m.SetCompare(true);
  EXPECT_DOUBLE_EQ(m.view.lock_fraction, 0.0123);
}

TEST(AbCompare, NearestVerticesAndCarryOnto) {
  const Mesh a = test::MakeIcosphere(2, 1.0f), b = test::MakeIcosphere(3, 1.0f);
  const std::vector<uint32_t> b_to_a = NearestVertices(b, a);
  ASSERT_EQ(b_to_a.size(), b.vertex_count());
  for (size_t u = 0; u < b.vertex_count(); ++u) ASSERT_LT(b_to_a[u], a.vertex_count());
  // Values 2 on B: every A vertex gets 2, chosen or not.
  const std::vector<float> on_a = CarryOnto(a, b, b_to_a, std::vector<float>(b.vertex_count(), 2.0f));
  for (float v : on_a) EXPECT_FLOAT_EQ(v, 2.0f);
  // B coarser than A: A vertices nobody chose take their nearest B vertex's value.
  const std::vector<float> back = CarryOnto(b, a, NearestVertices(a, b), std::vector<float>(a.vertex_count(), 3.0f));
  for (float v : back) EXPECT_FLOAT_EQ(v, 3.0f);
}

// A run with a flap off the surface (surface that should not be there) loses to one without,
// whichever of the two is A: each run is measured over its own vertices, B's matched to A's by
// the nearest A vertex. (Sampling B at A's vertices never saw B's flap.)
TEST(AbCompare, ARunWithAFlapLosesWhicheverIsA) {
  const Mesh source = test::MakeIcosphere(3, 1.0f);
  Mesh clean = source, flapped = source;
  const Mesh flap = test::MakeIcosphere(1, 0.1f, Vec3(1.3f, 0, 0));  // a stray bit 0.2 outside
  flapped = test::MergeMeshes({flapped, flap});
  const TriangleBvh s(source);
  for (bool flap_is_a : {true, false}) {
    const Mesh& a = flap_is_a ? flapped : clean;
    const Mesh& b = flap_is_a ? clean : flapped;
    const std::vector<float> ea = VertexDistances(a, s, 1), eb = VertexDistances(b, s, 1);
    const std::vector<Versus> whole =
        RegionsVersus(std::vector<int32_t>(a.vertex_count(), 0), 1, ea, NearestVertices(b, a), eb);
    EXPECT_EQ(whole[0].winner(), flap_is_a ? 'B' : 'A') << whole[0].rms_a << " vs " << whole[0].rms_b;
    EXPECT_EQ(whole[0].vertices_b, b.vertex_count()) << "every B vertex counts, the flap's too";
  }
}

TEST(AbCompare, SmoothingKeepsAConstantAndSpreadsASpike) {
  const Mesh m = test::MakeIcosphere(2, 1.0f);
  const std::vector<float> flat = SmoothOverRings(m, std::vector<float>(m.vertex_count(), 0.3f), 4);
  for (float v : flat) EXPECT_FLOAT_EQ(v, 0.3f);
  std::vector<float> spike(m.vertex_count(), 0.0f);
  spike[0] = 1;
  const std::vector<float> spread = SmoothOverRings(m, spike, 2);
  EXPECT_LT(spread[0], 1.0f);
  EXPECT_GT(spread[0], 0.0f);
  EXPECT_GT(std::count_if(spread.begin(), spread.end(), [](float v) { return v > 0; }), 6);
}

// A twice as good as B everywhere: the difference is negative (blue) on both surfaces and A
// wins every region and part.
TEST(AbCompare, ABetterEverywhereIsNegativeAndWinsEveryRegion) {
  auto seq = StillFigure(8);
  auto a = Displaced(*seq, 4, 0.5f), b = Displaced(*seq, 4, 1.0f);
  AbFrame ab;
  UpdateAbFrame(a.get(), b.get(), 3, 7, &seq->frames, &ab);
  ASSERT_TRUE(ab.valid());
  ASSERT_EQ(ab.diff_decoded.size(), a->frames[3].mesh.vertex_count());
  ASSERT_EQ(ab.diff_source.size(), seq->frames[3].vertex_count());
  const auto share_below = [](const std::vector<float>& v) {
    return double(std::count_if(v.begin(), v.end(), [](float d) { return d <= 1e-7f; })) / double(v.size());
  };
  EXPECT_GT(share_below(ab.diff_decoded), 0.97) << "blue nearly everywhere";
  EXPECT_GT(share_below(ab.diff_source), 0.97);
  EXPECT_GT(ab.range_decoded, 0);
  const std::vector<Versus> regions =
      RegionsVersus(a->overlay[3]->dominant, 24, a->frames[3].vertex_error, ab.b_to_a, b->frames[3].vertex_error);
  ASSERT_EQ(regions.size(), 24u);
  for (const Versus& v : regions) {
    if (v.rms_b > 0) {  // braces: EXPECT_EQ is an if-else inside (-Wdangling-else)
      EXPECT_EQ(v.winner(), 'A') << v.name;
    }
  }
  const BodyPartRule rule = BodyPartRule::Of(seq->frames[3]);
  const std::vector<Versus> parts =
      BodyPartsVersus(rule, a->frames[3].mesh, a->frames[3].vertex_error, b->frames[3].mesh, b->frames[3].vertex_error);
  ASSERT_EQ(parts.size(), 3u);
  for (const Versus& v : parts) {
    EXPECT_EQ(v.winner(), 'A') << v.name;
    EXPECT_NEAR(v.margin(), 0.5f, 0.1f) << v.name;  // about half the error
  }
  // Cached: the same pair and frame is not recomputed; another frame is.
  const float* before = ab.diff_decoded.data();
  UpdateAbFrame(a.get(), b.get(), 3, 7, &seq->frames, &ab);
  EXPECT_EQ(ab.diff_decoded.data(), before);
  UpdateAbFrame(a.get(), b.get(), 2, 7, &seq->frames, &ab);
  EXPECT_EQ(ab.frame, 2);
  // An I-frame of the synthetic runs has no error: nothing to tell, no winner.
  UpdateAbFrame(a.get(), b.get(), 0, 7, &seq->frames, &ab);
  EXPECT_EQ(RegionsVersus(a->overlay[0]->dominant, 24, a->frames[0].vertex_error, ab.b_to_a, b->frames[0].vertex_error)[0]
                .winner(),
            '=');
}

TEST(AbCompare, BodyPartsOfTheWalkingFigure) {
  const Mesh fig = test::MakeFigure(0.0f, 2);
  const std::vector<int> part = BodyParts(BodyPartRule::Of(fig), fig);
  const Aabb box = BoundingBox(fig);
  const float h = box.max.y() - box.min.y();
  size_t counts[3] = {};
  for (size_t v = 0; v < part.size(); ++v) {
    ++counts[size_t(part[v])];
    const Vec3& p = fig.positions[v];
    // Braces: EXPECT_EQ is an if-else inside (-Wdangling-else).
    if (p.y() < box.min.y() + 0.4f * h) {
      EXPECT_EQ(part[v], 2) << "legs below the hips";
    }
    if (p.y() > box.min.y() + 0.9f * h) {
      EXPECT_EQ(part[v], 0) << "the head";
    }
    if (std::abs(p.x()) > 0.3f && p.y() > box.min.y() + 0.5f * h) {
      EXPECT_EQ(part[v], 1) << "arms out at the side";
    }
  }
  for (size_t k = 0; k < 3; ++k) EXPECT_GT(counts[k], 50u) << kBodyPartNames[k];
}

TEST(Images, WhatEachImageShows) {
  auto seq = StillFigure(8);
  Model m;
  m.SetSequence(seq);
  m.AddResult(SyntheticResult(*seq, 4));
  // One run: both directions side by side, the missing surface (on the source) first.
  ASSERT_EQ(m.view.error_side, ErrorSide::kBoth);
  EXPECT_TRUE(SplitError(m));
  EXPECT_FALSE(SplitDecoded(m));
  EXPECT_EQ(ContentOf(m, ViewId::kError).kind, ImageKind::kErrorSource);
  EXPECT_EQ(ContentOf(m, ViewId::kErrorB).kind, ImageKind::kErrorDecoded);
  EXPECT_EQ(ContentOf(m, ViewId::kDecodedB).kind, ImageKind::kNone);
  m.view.error_side = ErrorSide::kSource;
  EXPECT_FALSE(SplitError(m));
  EXPECT_EQ(ContentOf(m, ViewId::kError).kind, ImageKind::kErrorSource);
  // Comparing: A | B in one direction, B's replaced by A - B on demand.
  m.view.error_side = ErrorSide::kBoth;
  m.AddResult(SyntheticResult(*seq, 2));
  m.SetCompare(true);
  EXPECT_TRUE(SplitDecoded(m));
  EXPECT_EQ(ContentOf(m, ViewId::kError).kind, ImageKind::kErrorDecoded);
  EXPECT_EQ(ContentOf(m, ViewId::kErrorB).side, 1);
  m.view.ab_diff = true;
  EXPECT_EQ(ContentOf(m, ViewId::kErrorB).kind, ImageKind::kDiff);
  EXPECT_FALSE(ContentOf(m, ViewId::kErrorB).diff_on_source);
  m.view.error_side = ErrorSide::kSource;
  EXPECT_TRUE(ContentOf(m, ViewId::kErrorB).diff_on_source);
  EXPECT_EQ(ContentOf(m, ViewId::kError).kind, ImageKind::kErrorSource);
  // Flipped: one image, each run's own heatmap (A - B is a side-by-side view).
  m.compare.flip = true;
  EXPECT_FALSE(SplitError(m));
  EXPECT_EQ(ContentOf(m, ViewId::kError).kind, ImageKind::kErrorSource);
  m.compare.show_b = true;
  EXPECT_EQ(ContentOf(m, ViewId::kError).side, 1);
  EXPECT_EQ(ContentOf(m, ViewId::kDecoded).side, 1);
}

studio::Run RunOf(std::vector<uint8_t> intra) {
  studio::Run r;
  r.intra_frames = std::move(intra);
  return r;
}

TEST(Runs, GofStructureAndFrameTypes) {
  const studio::Run a = RunOf({1, 0, 0, 1, 0, 1, 0, 0, 0, 0});
  EXPECT_EQ(a.iframes(), 3);
  EXPECT_EQ(a.pframes(), 7);
  EXPECT_EQ(FrameTypesText(a), "3 I, 7 P");
  EXPECT_EQ(GofStructureText(a), "3+2+5");
  EXPECT_EQ(GofStructureText(RunOf({1, 0, 0, 0})), "4");
  EXPECT_TRUE(SameStructure(a, RunOf({1, 0, 0, 1, 0, 1, 0, 0, 0, 0})));
  EXPECT_FALSE(SameStructure(a, RunOf({1, 0, 0, 0, 0, 1, 0, 0, 0, 0})));
  // Filled from the result when a run is added, and in the CSV.
  auto seq = StillFigure(8);
  RunList list;
  AddRun(list, SyntheticResult(*seq, 3), RunOrigin::kEncode);
  EXPECT_EQ(GofStructureText(list.runs[0]), "3+3+2");
  const std::string csv = RunsCsv(list);
  EXPECT_NE(csv.find(",iframes,pframes,gof_lengths,mode_decision,job_s,"), std::string::npos);
  EXPECT_NE(csv.find(",3,5,3+3+2,"), std::string::npos) << csv;
}

TEST(Runs, FixedGofsHaveTheirOwnNameAndCurve) {
  EncoderSettings s;
  EXPECT_FALSE(FixedGofs(s));
  const EncoderSettings f = WithFixedGofs(s);
  EXPECT_TRUE(FixedGofs(f));
  EXPECT_FALSE(f.mode_decision);
  EXPECT_EQ(f.max_drift_over_diag, 0);
  EXPECT_EQ(DescribeSettings(f), "GoF 10, 150 nodes, qp 11, fixed GoFs");
  s.mode_decision = false;
  EXPECT_EQ(DescribeSettings(s), "GoF 10, 150 nodes, qp 11, no I/P decision");
  studio::Run a, b;
  a.settings = EncoderSettings{};
  b.settings = f;
  EXPECT_NE(RunSeriesKey(a), RunSeriesKey(b));
}

// A search run to its end (at most 6 probes): `next` picks the qp to try from the probes so
// far, `value` is what a made-up Draco gives at it.
template <typename Next, typename Value>
std::vector<std::pair<int, double>> Search(Next next, Value value) {
  std::vector<std::pair<int, double>> probes;
  for (int i = 0; i < 6; ++i) {
    const int qp = next(probes);
    if (qp < 0) break;
    probes.push_back({qp, value(qp)});
  }
  return probes;
}

// The equal-rate search on a made-up Draco whose rate is 1.2 + 0.9 qp bits per vertex: it ends
// on the qp nearest the target in a few probes, starting where it is told.
TEST(EqualRate, ProbesFindTheNearestQp) {
  auto rate = [](int qp) { return 1.2 + 0.9 * qp; };
  for (double target : {3.27, 7.68, 9.99, 14.0}) {
    const auto probes = Search([&](const auto& p) { return NextRateProbe(p, target, 8, 1, 20); }, rate);
    EXPECT_LE(probes.size(), 5u) << target;
    const auto best = *std::min_element(probes.begin(), probes.end(), [&](const auto& x, const auto& y) {
      return std::abs(x.second - target) < std::abs(y.second - target);
    });
    int nearest = 1;
    for (int q = 1; q <= 20; ++q)
      if (std::abs(rate(q) - target) < std::abs(rate(nearest) - target)) nearest = q;
    EXPECT_EQ(best.first, nearest) << "target " << target;
  }
  // Probes already made (listed Draco runs) are used: the first guess comes from them.
  EXPECT_EQ(NextRateProbe({{11, 11.1}}, 11.1 - 2 * kDracoBpvfPerQp, 8, 1, 20), 9);
  EXPECT_EQ(NextRateProbe({{1, 2.1}}, 1.0, 8, 1, 20), -1) << "at the lowest qp already";
}

// The default lock sits above the I-frames' own error (their quantisation noise) so drift reads
// as the colours warming: the noise stays in the lower 40 % of the scale. An all-intra run (no
// drift) sets no such floor.
TEST(Lock, SitsAboveTheIFramesOwnNoise) {
  auto seq = StillFigure(8);
  auto noisy = std::make_shared<CodingResult>(*Displaced(*seq, 4, 1.0f));
  std::vector<float> p_errors;
  for (const EncodedFrame& f : noisy->frames)
    if (f.info.type != format::FrameType::kIntra) p_errors.insert(p_errors.end(), f.vertex_error.begin(), f.vertex_error.end());
  const float noise = RobustMax(p_errors);  // I-frames as noisy as the P-frames' drift
  ASSERT_GT(noise, 0);
  for (EncodedFrame& f : noisy->frames)
    if (f.info.type == format::FrameType::kIntra) std::fill(f.vertex_error.begin(), f.vertex_error.end(), noise);
  const double diag = seq->diag;
  const double lock = PairLockFraction(noisy.get(), nullptr, diag) * diag;
  EXPECT_LE(noise, 0.4 * lock) << "the I-frames' noise in the cool part of the scale";
  auto intra = std::make_shared<CodingResult>(*noisy);
  for (EncodedFrame& f : intra->frames) f.info.type = format::FrameType::kIntra;
  std::vector<float> all;
  for (const EncodedFrame& f : intra->frames) all.insert(all.end(), f.vertex_error.begin(), f.vertex_error.end());
  for (const auto& e : intra->source_error) all.insert(all.end(), e.begin(), e.end());
  EXPECT_DOUBLE_EQ(PairLockFraction(intra.get(), nullptr, diag), NiceNearest(RobustMax(all) / diag));
}

// The A - B range is chosen once per pair (from its worst frames) and kept on every frame, so a
// growing difference reads as growing colours; a new pair chooses again.
TEST(AbCompare, RangeIsFixedForThePair) {
  auto seq = StillFigure(8);
  auto a = Displaced(*seq, 4, 0.5f), b = Displaced(*seq, 4, 1.0f), c = Displaced(*seq, 4, 3.0f);
  const int worst = PairWorstPFrame(*a, *b);
  ASSERT_GE(worst, 0);
  EXPECT_NE(a->frames[size_t(worst)].info.type, format::FrameType::kIntra);
  AbFrame ab;
  float range = 0;
  for (int t : {1, 2, 3, 5, 7}) {
    UpdateAbFrame(a.get(), b.get(), t, 7, &seq->frames, &ab);
    ASSERT_TRUE(ab.valid()) << t;
    EXPECT_TRUE(ab.range_fixed);
    if (range == 0) range = ab.range_decoded;
    EXPECT_EQ(ab.range_decoded, range) << "frame " << t;
  }
  UpdateAbFrame(a.get(), b.get(), worst, 7, &seq->frames, &ab);
  EXPECT_GE(range, DiffRange(ab.diff_decoded)) << "covers the worst frame's own difference";
  UpdateAbFrame(a.get(), c.get(), 3, 8, &seq->frames, &ab);
  EXPECT_GT(ab.range_decoded, range) << "a pair that differs more gets a wider range";
}

// The worst P-frame of a pair: a frame both runs predict, where the larger of their errors is
// largest (never an I-frame they share).
TEST(AbCompare, WorstPFrameOfThePair) {
  auto seq = StillFigure(8);
  auto a = Displaced(*seq, 4, 1.0f), b = Displaced(*seq, 2, 1.0f);
  const int t = PairWorstPFrame(*a, *b);
  ASSERT_GE(t, 0);
  EXPECT_NE(a->frames[size_t(t)].info.type, format::FrameType::kIntra);
  EXPECT_NE(b->frames[size_t(t)].info.type, format::FrameType::kIntra);
  for (int u = 0; u < a->frame_count(); ++u)
    if (a->frames[size_t(u)].info.type != format::FrameType::kIntra && b->frames[size_t(u)].info.type != format::FrameType::kIntra) {
      EXPECT_GE(std::max(FrameErrorOf(*a, t), FrameErrorOf(*b, t)), std::max(FrameErrorOf(*a, u), FrameErrorOf(*b, u))) << u;
    }
  Model m;
  m.SetSequence(seq);
  m.AddResult(a);
  m.AddResult(b);
  ASSERT_EQ(m.frame(), 0);
  m.SetCompare(true);
  EXPECT_EQ(m.frame(), PairWorstPFrame(*m.result, *m.result_b)) << "a comparison opens on it";
}

// The equal-quality search on a made-up Draco whose RMSE halves per qp bit (with a wobble): it
// ends on the qp whose RMSE is nearest the target on a log scale, in a few measured probes.
TEST(EqualQuality, ProbesFindTheNearestQp) {
  auto rmse = [](int qp) { return 0.02 * std::pow(2.0, -qp) * (1 + 0.15 * std::sin(qp)); };
  for (double target : {2e-6, 7e-6, 3e-5, 1.1e-4}) {
    const auto probes = Search([&](const auto& p) { return NextQualityProbe(p, target, 10, 1, 20); }, rmse);
    EXPECT_LE(probes.size(), 5u) << target;
    int nearest = 1;
    for (int q = 1; q <= 20; ++q)
      if (std::abs(std::log(rmse(q) / target)) < std::abs(std::log(rmse(nearest) / target))) nearest = q;
    EXPECT_EQ(NearestProbe(probes, target, true).first, nearest) << "target " << target;
  }
  EXPECT_EQ(NextQualityProbe({}, 0, 10, 1, 20), -1) << "no target, no search";
}

// The GoF banner says exactly what differs.
TEST(Runs, StructureDifferenceSaysWhatDiffers) {
  studio::Run a, b;
  a.intra_frames = {1, 0, 0, 0, 0, 0, 1, 0, 0, 0};
  b.intra_frames = {1, 0, 0, 0, 1, 0, 0, 0, 0, 0};
  EXPECT_EQ(StructureDifference(a, b),
            "Both have 2 I, 8 P, but the I-frames sit at frames 0, 6 in A and 0, 4 in B: the GoFs differ, not only the settings.");
  b.intra_frames = {1, 0, 0, 1, 0, 0, 1, 0, 0, 0};
  EXPECT_EQ(StructureDifference(a, b), "A has 2 I, 8 P, B 3 I, 7 P: the GoF structure differs, not only the settings.");
  EXPECT_EQ(StructureDifference(a, a), "");
}

}  // namespace
}  // namespace edmc::studio
