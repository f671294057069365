// The studio's plain logic, without GL: playback rules, command line, layout, heatmap range,
// plot ticks, number formats, the run queue, the facing guess and the RD plan.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "app/studio/camera_home.h"
#include "app/studio/coding_result.h"
#include "app/studio/jobs.h"
#include "app/studio/model_queries.h"
#include "app/studio/options.h"
#include "app/studio/playback.h"
#include "app/studio/run_queue.h"
#include "app/studio/ui/format.h"
#include "app/studio/ui/layout.h"
#include "app/studio/ui/plot.h"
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
  for (const RdPoint& p : plan) (p.kind == RdPoint::kIntra ? intra : ed) += 1;
  EXPECT_EQ(ed, 5);
  EXPECT_EQ(intra, 3);
  EXPECT_EQ(plan.back().qp, 12);
  // A small mesh gets no node count beyond a quarter of its vertices.
  for (const RdPoint& p : PlanRdSweep(s, 300)) EXPECT_LE(p.nodes, 75);
}

}  // namespace
}  // namespace edmc::studio
