// The studio's plain logic, without GL: playback rules, command line, layout, heatmap range,
// plot ticks, number formats, the run queue, the facing guess and the RD plan (input queue, ETA
// and video plans: test_studio_timing.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include <atomic>
#include <thread>

#include "app/studio/camera_home.h"
#include "app/studio/coding_result.h"
#include "app/studio/eta.h"
#include "app/studio/jobs.h"
#include "app/studio/model_queries.h"
#include "app/studio/options.h"
#include "app/studio/playback.h"
#include "app/studio/run_queue.h"
#include "app/studio/ui/format.h"
#include "app/studio/ui/layout.h"
#include "app/studio/ui/plot.h"
#include "app/studio/platform/input_queue.h"
#include "app/studio/runs.h"
#include "app/studio/ui/keys.h"
#include "app/studio/ui/progress_text.h"
#include "app/studio/video.h"
#include "tests/studio/studio_env.h"
#include "tests/support/mesh_generators.h"

namespace edmc::studio {
namespace {

TEST(Playback, AdvancesWholeFramesAtFpsTimesSpeed) {
  Playback p;
  p.playing = true;
  p.speed = 2.0f;  // 60 frames per second
  EXPECT_FALSE(AdvancePlayback(p, 0.01, 10));  // 0.6 of a frame: not yet
  EXPECT_TRUE(AdvancePlayback(p, 0.01, 10));   // 1.2 frames in all
  EXPECT_EQ(p.frame, 1);
  AdvancePlayback(p, 0.05, 10);  // + 3 frames (0.2 carried + 3.0)
  EXPECT_EQ(p.frame, 4);
}

TEST(Playback, LoopsOrStopsAtTheEnd) {
  Playback p;
  p.playing = true;
  p.frame = 8;
  AdvancePlayback(p, 3.0 / 30, 10);  // 8 + 3 wraps to 1
  EXPECT_EQ(p.frame, 1);
  EXPECT_TRUE(p.playing);
  p.loop = false;
  p.frame = 8;
  AdvancePlayback(p, 3.0 / 30, 10);
  EXPECT_EQ(p.frame, 9);
  EXPECT_FALSE(p.playing);
  TogglePlay(p, 10);  // at the end without loop: restarts
  EXPECT_EQ(p.frame, 0);
  EXPECT_TRUE(p.playing);
}

TEST(Playback, HugeStallDoesNotOverflow) {
  Playback p;
  p.playing = true;
  p.speed = kMaxSpeed;
  AdvancePlayback(p, 1e9, 7);
  EXPECT_GE(p.frame, 0);
  EXPECT_LT(p.frame, 7);
}

TEST(Playback, StepSeekAndSpeedClamp) {
  Playback p;
  p.playing = true;
  StepFrame(p, 3, 5);
  EXPECT_EQ(p.frame, 3);
  EXPECT_FALSE(p.playing);  // stepping pauses
  StepFrame(p, 10, 5);
  EXPECT_EQ(p.frame, 4);
  SeekFrame(p, -3, 5);
  EXPECT_EQ(p.frame, 0);
  SeekFrame(p, 2, 0);  // nothing open
  EXPECT_EQ(p.frame, 0);
  for (int i = 0; i < 50; ++i) ScaleSpeed(p, 2.0f);
  EXPECT_FLOAT_EQ(p.speed, kMaxSpeed);
  for (int i = 0; i < 50; ++i) ScaleSpeed(p, 0.5f);
  EXPECT_FLOAT_EQ(p.speed, kMinSpeed);
}

Expected<StudioOptions> Parse(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return ParseStudioOptions(int(argv.size()), argv.data());
}

TEST(Options, DefaultsToTheBundledSequence) {
  Expected<StudioOptions> o = Parse({});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_EQ(o->input, DefaultSequence());
  EXPECT_FALSE(o->headless);
  EXPECT_EQ(o->width, 1600);
  EXPECT_EQ(o->height, 900);
}

TEST(Options, ReadsHeadlessScreenshotAndTheCliEncoderFlags) {
  Expected<StudioOptions> o = Parse({"seq", "--headless", "--encode", "--gof", "5", "--nodes", "40", "--qp", "9",
                                     "--screenshot", "s.png", "--frame", "3", "--size", "800x450", "--view", "error",
                                     "--rt", "adaptive", "--frames", "2:8"});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_EQ(o->input, "seq");
  EXPECT_TRUE(o->headless && o->encode);
  EXPECT_EQ(o->settings.gof_size, 5);
  EXPECT_EQ(o->settings.nodes, 40);
  EXPECT_EQ(o->settings.iframe.qp, 9);
  EXPECT_EQ(o->settings.rt_coding, format::RtCoding::kQuantizedAdaptive);
  EXPECT_EQ(o->screenshot, "s.png");
  EXPECT_EQ(o->frame, 3);
  EXPECT_EQ(o->width, 800);
  EXPECT_EQ(o->height, 450);
  EXPECT_EQ(o->view_only, int(ViewId::kError));
  EXPECT_EQ(o->range.first, 2);
  EXPECT_EQ(o->range.end, 8);
}

TEST(Options, RejectsBadInputWithTheFlagNamed) {
  struct Case {
    std::vector<std::string> args;
    const char* mentions;
  };
  const Case cases[] = {
      {{"--bogus"}, "--bogus"},       {{"a", "b"}, "argument"},          {{"--size", "80"}, "--size"},
      {{"--size", "10x10"}, "--size"}, {{"--gof", "x"}, "--gof"},         {{"--nodes", "1"}, "--nodes"},
      {{"--view", "top", "--screenshot", "a.png"}, "--view"}, {{"--view", "error"}, "--screenshot"},
      {{"--frame", "-2"}, "--frame"}, {{"--frames", "5:2"}, ""},
  };
  for (const Case& c : cases) {
    Expected<StudioOptions> o = Parse(c.args);
    ASSERT_FALSE(o.ok()) << c.args[0];
    EXPECT_EQ(o.status().code(), ErrorCode::kUsage);
    EXPECT_NE(o.status().message().find(c.mentions), std::string::npos) << o.status().message();
    EXPECT_EQ(o.status().message().find("edmc studio"), std::string::npos) << o.status().message();
  }
}

TEST(Options, HelpListsEveryStudioFlag) {
  const std::string help = StudioHelpText();
  for (const char* f : {"--headless", "--screenshot", "--frame", "--size", "--encode", "--gof", "--nodes", "--qp",
                        "--record", "--quit-after", "--view"})
    EXPECT_NE(help.find(f), std::string::npos) << f;
  EXPECT_NE(help.find("usage: edmc-studio"), std::string::npos);
}

TEST(Layout, TilesTheWindowWithoutOverlap) {
  for (auto [w, h] : {std::pair{1600.0f, 900.0f}, {960.0f, 540.0f}, {2560.0f, 1440.0f}}) {
    const Layout l = ComputeLayout(w, h, 22, 15);
    EXPECT_FLOAT_EQ(l.sidebar.x + l.sidebar.w, l.views[0].x);
    EXPECT_FLOAT_EQ(l.views[2].x + l.views[2].w, w);
    EXPECT_FLOAT_EQ(l.plots[0].y + l.plots[0].h, h);
    EXPECT_FLOAT_EQ(l.views[0].y + l.views[0].h, l.timeline.y);
    EXPECT_FLOAT_EQ(l.timeline.y + l.timeline.h, l.plots[0].y);
    for (int i = 0; i < 3; ++i) {
      const Rect& img = l.images[size_t(i)];
      EXPECT_GT(img.w, 50) << w;
      EXPECT_GT(img.h, 50) << w;
      EXPECT_TRUE(l.views[size_t(i)].Contains(img.x, img.y));
      EXPECT_EQ(img.w, std::floor(img.w));  // whole pixels: the framebuffer maps 1:1
    }
    // The three images share one size, so the shared camera frames them alike.
    EXPECT_NEAR(l.images[0].w, l.images[2].w, 2);
    EXPECT_EQ(l.images[0].h, l.images[1].h);
    EXPECT_FALSE(l.footers[0].empty());
    EXPECT_FLOAT_EQ(l.images[0].y + l.images[0].h, l.footers[0].y);
  }
}

TEST(Layout, SmallWindowsDropTheSidebarAndThePlots) {
  for (auto [w, h] : {std::pair{640.0f, 360.0f}, {480.0f, 270.0f}}) {
    const Layout l = ComputeLayout(w, h, 19, 13);
    EXPECT_TRUE(l.sidebar.empty());
    EXPECT_TRUE(l.plots[0].empty());
    EXPECT_FLOAT_EQ(l.views[0].x, 0);
    EXPECT_FLOAT_EQ(l.timeline.y + l.timeline.h, h);
    EXPECT_GT(l.images[0].h, 60);
    // Tab: the sidebar floats over the views, which keep their place.
    const Layout shown = ComputeLayout(w, h, 19, 13, 1);
    EXPECT_FALSE(shown.sidebar.empty());
    EXPECT_TRUE(shown.sidebar_over_views);
    EXPECT_FLOAT_EQ(shown.views[0].x, 0);
  }
  EXPECT_TRUE(ComputeLayout(1600, 900, 22, 15, 0).sidebar.empty());  // hidden on request
}

TEST(Plot, NiceTicksAreRoundAndCoverTheRange) {
  const std::vector<double> unit = NiceTicks(0, 1, 5), want = {0, 0.2, 0.4, 0.6, 0.8, 1.0};
  ASSERT_EQ(unit.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(unit[i], want[i], 1e-12);
  const std::vector<double> t = NiceTicks(0, 0.0037, 4);
  ASSERT_GE(t.size(), 3u);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 0.001);
  EXPECT_TRUE(NiceTicks(1, 1, 5).empty());
  EXPECT_EQ(TickLabel(0.0025, 0.0005), "0.0025");
  EXPECT_EQ(TickLabel(120, 20), "120");
  EXPECT_EQ(TickLabel(0, 1), "0");
}

TEST(Format, Numbers) {
  EXPECT_EQ(FormatCount(20712), "20,712");
  EXPECT_EQ(FormatCount(7), "7");
  EXPECT_EQ(FormatCount(1000000), "1,000,000");
  EXPECT_EQ(FormatBytes(61234), "61.2 kB");
  EXPECT_EQ(FormatBytes(999), "999 B");
  EXPECT_EQ(FormatBits(489904), "490 kbit");
  EXPECT_EQ(FormatSeconds(0.0123), "12.3 ms");
  EXPECT_EQ(FormatSeconds(83.4), "83.40 s");
  EXPECT_EQ(FormatSeconds(-1), "-");
  EXPECT_EQ(FormatValue(0.00392), "0.00392");
  EXPECT_EQ(FormatPercent(0.00178), "0.178 %");
}

TEST(RunQueue, RunsPostsFromOtherThreadsInOrderOnTheCallingThread) {
  RunQueue q;
  std::vector<int> ran;
  std::thread t([&] {
    for (int i = 0; i < 100; ++i) q.Post([&ran, i] { ran.push_back(i); });
  });
  t.join();
  EXPECT_EQ(q.pending(), 100u);
  EXPECT_EQ(q.RunAll(), 100u);
  ASSERT_EQ(ran.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(ran[size_t(i)], i);
  // A task that posts runs its post on the next call, not in the same one.
  q.Post([&] { q.Post([&] { ran.push_back(-1); }); });
  EXPECT_EQ(q.RunAll(), 1u);
  EXPECT_EQ(q.RunAll(), 1u);
  EXPECT_EQ(ran.back(), -1);
}

// A standing figure whose feet point towards +z (toes ahead of the ankles).
Mesh StandingFigure() {
  std::vector<Mesh> parts = {test::MakeCapsule({0, 0.9f, 0}, {0, 1.5f, 0}, 0.16f, 4, 12),
                             test::MakeUvSphere(8, 12, 0.12f, {0, 1.72f, 0})};
  for (float x : {-0.1f, 0.1f}) {
    parts.push_back(test::MakeCapsule({x, 0.9f, 0}, {x, 0.5f, 0}, 0.07f, 4, 10));  // thigh
    parts.push_back(test::MakeCapsule({x, 0.5f, 0}, {x, 0.16f, 0}, 0.06f, 4, 10));  // shin, ankle
    parts.push_back(test::MakeCapsule({x, 0.05f, -0.02f}, {x, 0.05f, 0.16f}, 0.05f, 4, 10));
  }
  return test::MergeMeshes(parts);
}

TEST(CameraHome, GuessesWhichWayTheFigureFaces) {
  // Mirrored in z the same figure faces -z.
  Mesh m = StandingFigure();
  std::optional<Vec3> f = FacingDirection(m);
  ASSERT_TRUE(f.has_value());
  EXPECT_GT(f->z(), 0.7f);
  for (Vec3& p : m.positions) p.z() = -p.z();
  f = FacingDirection(m);
  ASSERT_TRUE(f.has_value());
  EXPECT_LT(f->z(), -0.7f);
  EXPECT_FALSE(FacingDirection(test::MakeIcosphere(3, 1.0f)).has_value());  // no feet
}

TEST(Coding, RobustMaxIgnoresOutliersAndNonFinite) {
  std::vector<float> v(1000, 1.0f);
  v[3] = 500.0f;  // one stray sliver
  v[7] = std::numeric_limits<float>::infinity();
  v[9] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FLOAT_EQ(RobustMax(v), 1.0f);
  EXPECT_EQ(RobustMax({}), 0.0f);
}

TEST(Coding, HeatRangeModes) {
  Model m;
  auto r = std::make_shared<CodingResult>();
  r->frames.resize(2);
  r->frame_error_scale = {0.5f, 2.0f};
  r->sequence_error_scale = 2.0f;
  m.SetResult(r);
  EXPECT_FLOAT_EQ(CurrentHeatRange(m).max, 2.0f);
  m.view.heat_mode = HeatRangeMode::kFrame;
  EXPECT_FLOAT_EQ(CurrentHeatRange(m).max, 0.5f);
  m.view.heat_mode = HeatRangeMode::kCustom;
  m.view.custom_min = 0.1f;
  m.view.custom_max = 0.3f;
  EXPECT_FLOAT_EQ(CurrentHeatRange(m).min, 0.1f);
  EXPECT_FLOAT_EQ(CurrentHeatRange(m).max, 0.3f);
  m.view.custom_max = 0.1f;  // empty range: still max > min
  EXPECT_GT(CurrentHeatRange(m).max, CurrentHeatRange(m).min);
}

TEST(Rd, PlanSweepsNodeCountsAndTheIntraBaseline) {
  EncoderSettings s;
  s.iframe.qp = 10;
  const std::vector<RdPoint> plan = PlanRdSweep(s, 20000);
  int ed = 0, intra = 0;
  for (const RdPoint& p : plan) {
    if (p.kind == RdPoint::kIntra) ++intra;
    if (p.kind == RdPoint::kDeformation) ++ed;  // the residual points: test_studio_nodes_residuals
  }
  EXPECT_EQ(ed, 5);
  EXPECT_EQ(intra, 3);
  EXPECT_EQ(plan.back().qp, 12);
  // A small mesh gets no node count beyond a quarter of its vertices.
  for (const RdPoint& p : PlanRdSweep(s, 300)) EXPECT_LE(p.nodes, 75);
}

// A result of `frames` frames whose figures are set by hand: bpvf from `bytes`, RMSE `rmse`,
// and a vertex error scale of `scale` (what the heatmap's sequence range would use).
std::shared_ptr<const CodingResult> Figures(int nodes, bool intra, uint64_t bytes, double rmse, float scale) {
  auto r = std::make_shared<CodingResult>();
  r->frames.resize(3);
  r->settings.nodes = nodes;
  r->settings.intra_only = intra;
  r->settings.iframe.qp = 11;
  r->stream_bytes = bytes;
  r->source_vertices = 1000;
  r->evaluated = true;
  r->summary.rmse_seq = rmse;
  r->summary.diag = 2.0;
  r->summary.rmse_seq_over_diag = rmse / 2.0;
  r->sequence_error_scale = scale;
  r->label = "made up";
  return r;
}

TEST(Runs, EveryEncodeIsKeptAndTheLastTwoFormThePair) {
  Model m;
  const int first = m.AddResult(Figures(50, false, 1000, 0.02, 0.04f));
  const int second = m.AddResult(Figures(300, false, 2000, 0.01, 0.02f));
  ASSERT_EQ(m.runs.runs.size(), 2u);
  EXPECT_EQ(m.runs.a, second);  // the newest is shown
  EXPECT_EQ(m.runs.b, first);   // the one before waits as B
  EXPECT_EQ(m.runs.Find(first)->name, "GoF 10, 50 nodes, qp 11");
  EXPECT_DOUBLE_EQ(m.runs.Find(second)->bpvf, 16.0);
  EXPECT_FALSE(m.comparing());
  EXPECT_EQ(m.result_b, nullptr);
  m.SetCompare(true);
  ASSERT_TRUE(m.comparing());
  EXPECT_EQ(m.result, m.runs.Find(second)->result);
  EXPECT_EQ(m.result_b, m.runs.Find(first)->result);
  // While comparing a new encode becomes B against the A kept as the reference.
  const int third = m.AddResult(Figures(100, false, 1500, 0.015, 0.03f));
  EXPECT_EQ(m.runs.a, second);
  EXPECT_EQ(m.runs.b, third);
  // Sweep points are listed, never shown by themselves.
  const int sweep = m.AddResult(Figures(0, true, 9000, 0.001, 0.002f), RunOrigin::kSweep);
  EXPECT_EQ(m.runs.a, second);
  EXPECT_EQ(m.runs.b, third);
  EXPECT_EQ(m.runs.Find(sweep)->name, "Draco, qp 11");
  EXPECT_EQ(RunPointLabel(*m.runs.Find(sweep)), "qp 11");
  EXPECT_EQ(RunPointLabel(*m.runs.Find(third)), "100");
  // Key-node runs of one GoF and qp form one curve; Draco its own.
  EXPECT_EQ(RunSeriesKey(*m.runs.Find(first)), RunSeriesKey(*m.runs.Find(third)));
  EXPECT_NE(RunSeriesKey(*m.runs.Find(first)), RunSeriesKey(*m.runs.Find(sweep)));
}

TEST(Runs, KeepDiscardClearAndDropOldReconstructions) {
  RunList list;
  std::vector<int> ids;
  for (int i = 0; i < 6; ++i) ids.push_back(AddRun(list, Figures(10 + i, false, 100, 0.1, 0.1f), RunOrigin::kEncode));
  list.a = ids[5], list.b = ids[4];
  list.Find(ids[0])->kept = true;
  DropOldReconstructions(list, 2);
  EXPECT_NE(list.Find(ids[0])->result, nullptr);  // kept
  EXPECT_EQ(list.Find(ids[1])->result, nullptr);  // old: figures only
  EXPECT_NE(list.Find(ids[5])->result, nullptr);  // A
  EXPECT_DOUBLE_EQ(list.Find(ids[1])->bpvf, 0.8);
  EXPECT_TRUE(DiscardRun(list, ids[4]));
  EXPECT_EQ(list.b, -1);
  EXPECT_FALSE(DiscardRun(list, 999));
  EXPECT_EQ(ClearUnkept(list), 3);  // ids 1..3 go; 0 is kept, 5 is A
  ASSERT_EQ(list.runs.size(), 2u);
  EXPECT_EQ(list.runs[0].id, ids[0]);
  EXPECT_EQ(list.runs[1].id, ids[5]);
}

TEST(Runs, CsvHasAHeaderAndOneQuotedRowPerRun) {
  RunList list;
  AddRun(list, Figures(50, false, 1000, 0.02, 0.04f), RunOrigin::kEncode);
  AddRun(list, Figures(0, true, 9000, 0.001, 0.002f), RunOrigin::kSweep);
  const std::string csv = RunsCsv(list);
  std::vector<std::string> lines;
  for (size_t at = 0, nl; (nl = csv.find('\n', at)) != std::string::npos; at = nl + 1) lines.push_back(csv.substr(at, nl - at));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].rfind("id,name,origin,intra,gof,nodes,qp", 0), 0u);
  EXPECT_EQ(lines[1].rfind("1,\"GoF 10, 50 nodes, qp 11\",encode,0,10,50,11,", 0), 0u) << lines[1];
  EXPECT_NE(lines[1].find(",8,0.02,0.01,"), std::string::npos) << lines[1];  // bpvf 8, RMSE, RMSE/diag
  EXPECT_EQ(lines[2].rfind("2,\"Draco, qp 11\",sweep,1,10,,11,", 0), 0u) << lines[2];  // no node count
}

TEST(HeatLock, ChosenFromTheFirstRunAndTheSameForEveryRun) {
  Model m;
  m.AddResult(Figures(50, false, 1000, 0.02, 0.0072f));  // 0.36 % of the diagonal 2
  EXPECT_DOUBLE_EQ(m.view.lock_fraction, 0.005);           // the nearest round value: 0.5 %
  EXPECT_FALSE(HeatLocked(m));                             // one run: its own range
  EXPECT_FLOAT_EQ(CurrentHeatRange(m).max, 0.0072f);
  m.AddResult(Figures(300, false, 2000, 0.01, 0.0010f));
  ASSERT_TRUE(HeatLocked(m)) << "two runs to switch between: one scale";
  EXPECT_FLOAT_EQ(CurrentHeatRange(m).max, 0.01f);  // 0.5 % of the diagonal 2, whatever the run
  m.SetPair(m.runs.b, m.runs.a);                    // switching A keeps it
  EXPECT_FLOAT_EQ(CurrentHeatRange(m).max, 0.01f);
  EXPECT_DOUBLE_EQ(LockedTop(m), 0.01);
  m.SetCompare(true);
  ASSERT_TRUE(HeatLocked(m));
  m.view.heat_lock = HeatLock::kOff;
  EXPECT_FALSE(HeatLocked(m));
  EXPECT_FLOAT_EQ(CurrentHeatRange(m).max, 0.0072f);  // comparing unlocked: the larger of the two
  m.view.signed_error = true;
  EXPECT_FLOAT_EQ(CurrentHeatRange(m).min, -0.0072f);  // signed: symmetric
}

TEST(Drift, RegionErrorsWorstFrameAndNextWorseRegion) {
  // One topology for all frames, as a GoF's reconstructions have.
  auto seq = std::make_shared<const LoadedSequence>(
      MakeLoadedSequence(test::MakeFigureSequence(8, /*changing_topology=*/false), "generated", "figure"));
  Model m;
  m.SetSequence(seq);
  m.SetResult(SyntheticResult(*seq, 4));
  SeekFrame(m.playback, 2, m.frame_count());
  const std::vector<RegionError> e = RegionErrors(m);
  ASSERT_EQ(e.size(), 24u);
  // The synthetic drift grows along the GoF: every region is worst in the GoF's last frame.
  for (const RegionError& r : e) {
    EXPECT_EQ(r.worst_frame, 3) << r.node;
    EXPECT_GE(r.worst_rms, r.rms);
    EXPECT_GT(r.vertices, 0u);
  }
  // The RMS over region 0 by hand.
  const EncodedFrame& f = m.result->frames[2];
  double sq = 0;
  for (uint32_t v : m.overlay()->regions[0]) sq += double(f.vertex_error[v]) * f.vertex_error[v];
  EXPECT_NEAR(e[0].rms, std::sqrt(sq / double(m.overlay()->regions[0].size())), 1e-6);
  // Next worse region: the worst first, then strictly in order of decreasing error.
  int node = NextWorseRegion(m, -1);
  float last = 1e9f;
  for (int i = 0; i < 24; ++i) {
    ASSERT_GE(node, 0);
    EXPECT_LE(e[size_t(node)].rms, last);
    last = e[size_t(node)].rms;
    node = NextWorseRegion(m, node);
  }
  EXPECT_EQ(node, NextWorseRegion(m, -1));  // wraps to the worst
  EXPECT_EQ(WorstFrame(*m.result, 0, 8), 3);  // GoF 0's last frame (GoF 1 repeats its pattern)
  int first = 0, end = 0;
  GofRange(*m.result, 5, &first, &end);
  EXPECT_EQ(first, 4);
  EXPECT_EQ(end, 8);
  EXPECT_EQ(WorstFrame(*m.result, first, end), 7);
}

// A key tap and a double click shorter than a frame: the queue hands ImGui the press and the
// release in consecutive frames, and recognises the double click by the events' times.
// A drag faster than a frame (press, 13 moves, release within 0.4 s): the moves reach ImGui with
// the button still down, the release a frame later.
TEST(Options, CompareVideoAndDemoFlags) {
  Expected<StudioOptions> o = Parse({"seq", "--compare", "a.edm", "b.edm", "--headless", "--video", "v.mp4",
                                     "--turntable", "--fps", "12", "--present", "--camera", "side", "--colormap",
                                     "viridis", "--lock", "0.2%"});
  ASSERT_TRUE(o.ok()) << o.status().message();
  EXPECT_EQ(o->compare_a, "a.edm");
  EXPECT_EQ(o->compare_b, "b.edm");
  EXPECT_EQ(o->source, "seq");  // SEQ is the streams' source
  EXPECT_TRUE(o->input.empty());
  EXPECT_EQ(o->video, "v.mp4");
  EXPECT_TRUE(o->turntable && o->present);
  EXPECT_EQ(o->fps, 12);
  EXPECT_EQ(o->camera, int(CameraPreset::kSide));
  EXPECT_EQ(o->colormap, int(render::Colormap::kViridis));
  EXPECT_DOUBLE_EQ(o->lock, 0.002);
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {"--compare", "a.edm"}, {"--camera", "back"}, {"--colormap", "jet"}, {"--lock", "-1"}, {"--fps", "0"},
           {"s", "--source", "t", "--compare", "a.edm", "b.edm"}}) {
    Expected<StudioOptions> e = Parse(bad);
    EXPECT_FALSE(e.ok()) << bad[0] << " " << bad[1];
    if (!e.ok()) {
      EXPECT_EQ(e.status().code(), ErrorCode::kUsage);
    }
  }
}

TEST(Plot, LogTicksArePowersOfTenAndTheirHalvesAndFifths) {
  const std::vector<double> t = LogTicks(0.8, 30);
  EXPECT_EQ(t, (std::vector<double>{1, 2, 5, 10, 20}));
  EXPECT_EQ(LogTicks(1e-5, 1e2).size(), 8u);  // seven decades: powers only
  EXPECT_GE(LogTicks(7, 11).size(), 2u);      // under a decade: linear round ticks
  EXPECT_TRUE(LogTicks(0, 1).empty());
}

TEST(Jobs, FrameFilesNumbers) {
  EXPECT_EQ(FileNumber("dir/cesiumman_0010.obj"), 10);
  EXPECT_EQ(FileNumber("frame2.ply"), 2);
  EXPECT_EQ(FileNumber("mesh.obj"), -1);
}

TEST(Layout, SplitGivesBTheRightHalvesAndPresentationACaption) {
  const Layout l = ComputeLayout(1600, 900, 22, 15, LayoutOptions{-1, /*split=*/true, /*split_error=*/true});
  EXPECT_TRUE(l.split);
  for (int i : {1, 2}) {
    const Rect &a = l.images[size_t(i)], &b = l.images[size_t(i + 2)];
    EXPECT_NEAR(a.w, b.w, 2);
    EXPECT_EQ(a.y, b.y);
    EXPECT_GE(b.x, a.x + a.w);  // side by side, no overlap
    EXPECT_LE(b.x + b.w, l.views[size_t(i)].x + l.views[size_t(i)].w);
  }
  // One run with both error directions: only the error column splits.
  const Layout both = ComputeLayout(1600, 900, 22, 15, LayoutOptions{-1, false, /*split_error=*/true});
  EXPECT_TRUE(both.images[3].empty());
  EXPECT_FALSE(both.images[4].empty());
  EXPECT_NEAR(both.images[2].w, both.images[4].w, 2);
  LayoutOptions present;
  present.present = true;
  present.caption_line = 30;
  const Layout p = ComputeLayout(1600, 900, 0, 15, present);
  EXPECT_TRUE(p.sidebar.empty());
  EXPECT_TRUE(p.timeline.empty());
  EXPECT_TRUE(p.plots[0].empty());
  EXPECT_FALSE(p.caption.empty());
  EXPECT_FLOAT_EQ(p.caption.y + p.caption.h, 900);
  EXPECT_FLOAT_EQ(p.views[0].y + p.views[0].h, p.caption.y);
}

// Axis labels never repeat: a log axis under a decade falls back to linear ticks, which its own
// per-tick precision labelled "3 4 4".
TEST(Plot, TickLabelsNeverRepeat) {
  EXPECT_EQ(TickLabels({3.5, 4.0, 4.5}, true), (std::vector<std::string>{"3.5", "4.0", "4.5"}));
  EXPECT_EQ(TickLabels({1, 2, 5, 10}, true), (std::vector<std::string>{"1", "2", "5", "10"})) << "decades keep their own";
  EXPECT_EQ(TickLabels({0.0, 0.2, 0.4}, false), (std::vector<std::string>{"0", "0.2", "0.4"}));
}

}  // namespace
}  // namespace edmc::studio
