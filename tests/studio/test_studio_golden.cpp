// Headless golden images of the studio (small, with tolerance): the whole UI showing a coded
// sequence with P-frames (960x540: the full layout), the compact layout of a small window
// (480x270: views and timeline), and the decoded view with control regions and a selected node.
// The coded sequence is made up in code (SyntheticResult), so the pictures pin the studio and the
// renderer, not the solver; test_studio_smoke runs the real encoder. Regenerate after an
// intended change with EDMC_UPDATE_GOLDEN=1 and look at tests/golden/studio_*.png.
#include <gtest/gtest.h>

#include "tests/studio/studio_env.h"

namespace edmc::studio {
namespace {

// The walking figure with one topology for all frames (a GoF's reconstructions share one).
std::shared_ptr<const LoadedSequence> StillFigure(int frames) {
  return std::make_shared<const LoadedSequence>(
      MakeLoadedSequence(test::MakeFigureSequence(frames, /*changing_topology=*/false), "generated", "figure"));
}

TEST(StudioGolden, WholeUiAfterEncodeAndDecodedViewWithRegions) {
  StudioEnv env;
  MakeEnv(&env, 960, 540);
  if (IsSkipped() || HasFatalFailure()) return;
  StudioApp& app = *env.app;
  Model& m = app.model();
  SmallEncoderSettings(m.settings);
  m.SetSequence(StillFigure(8));
  m.SetResult(SyntheticResult(*m.sequence, 4));
  m.view.show_timings = false;  // the only thing that would differ from run to run
  SeekFrame(m.playback, 3, m.frame_count());  // the last P-frame of the first GoF: most drift
  env.Frames(2);
  const std::string dir = test::TempDir("studio_golden");
  app.RequestCapture(dir + "/ui.png");
  env.Frames(1);
  auto ui = render::ReadPng(dir + "/ui.png");
  ASSERT_TRUE(ui.ok()) << ui.error();
  ExpectGolden(*ui, "studio_ui_encoded");

  m.view.show_regions = true;
  glm::vec2 px;
  m.selected_node = VisibleNode(m, app.scene().size(ViewId::kDecoded), &px);  // its region in view
  ASSERT_GE(m.selected_node, 0);
  env.Frames(1);
  ExpectGolden(app.scene().ReadView(ViewId::kDecoded), "studio_view_regions");
}

TEST(StudioGolden, CompactLayoutOfASmallWindow) {
  StudioEnv env;
  MakeEnv(&env, 480, 270);
  if (IsSkipped() || HasFatalFailure()) return;
  StudioApp& app = *env.app;
  Model& m = app.model();
  SmallEncoderSettings(m.settings);
  m.SetSequence(StillFigure(3));
  m.SetResult(SyntheticResult(*m.sequence, 3));
  SeekFrame(m.playback, 2, m.frame_count());
  env.Frames(2);
  EXPECT_TRUE(app.layout().sidebar.empty());
  EXPECT_TRUE(app.layout().plots[0].empty());
  const std::string dir = test::TempDir("studio_golden_small");
  app.RequestCapture(dir + "/ui.png");
  env.Frames(1);
  auto ui = render::ReadPng(dir + "/ui.png");
  ASSERT_TRUE(ui.ok()) << ui.error();
  ExpectGolden(*ui, "studio_ui_small");
}

// Two runs of the figure compared: A drifts along GoFs of 4, B along GoFs of 2 (so it drifts
// less), on one locked scale.
void CompareTwoRuns(StudioEnv& env, int frame) {
  Model& m = env.app->model();
  SmallEncoderSettings(m.settings);
  m.SetSequence(StillFigure(8));
  m.AddResult(SyntheticResult(*m.sequence, 4));
  m.AddResult(SyntheticResult(*m.sequence, 2));
  m.SetPair(m.runs.b, m.runs.a);  // A: GoF 4, B: GoF 2
  m.SetCompare(true);
  m.view.show_timings = false;
  SeekFrame(m.playback, frame, m.frame_count());
}

render::Image CaptureUi(StudioEnv& env, const std::string& name) {
  const std::string path = test::TempDir("studio_golden_" + name) + "/ui.png";
  env.app->RequestCapture(path);
  env.Frames(1);
  auto ui = render::ReadPng(path);
  EXPECT_TRUE(ui.ok()) << ui.error();
  return ui.ok() ? *ui : render::Image{};
}

render::Image Crop(const render::Image& img, const Rect& r) {
  render::Image out{int(r.w), int(r.h), std::vector<uint8_t>(size_t(r.w) * size_t(r.h) * 4)};
  for (int y = 0; y < out.height; ++y)
    std::copy_n(&img.rgba[(size_t(r.y) + size_t(y)) * size_t(img.width) * 4 + size_t(r.x) * 4], size_t(out.width) * 4,
                &out.rgba[size_t(y) * size_t(out.width) * 4]);
  return out;
}

// The A/B layout: decoded and error columns split, one locked legend, both runs on the RD plot,
// the stats side by side. The legend strip on its own is the locked-legend golden.
TEST(StudioGolden, AbLayoutOnOneLockedScale) {
  StudioEnv env;
  MakeEnv(&env, 960, 540);
  if (IsSkipped() || HasFatalFailure()) return;
  CompareTwoRuns(env, 3);
  env.Frames(2);
  ASSERT_TRUE(env.app->layout().split);
  ASSERT_TRUE(HeatLocked(env.app->model()));
  const render::Image ui = CaptureUi(env, "ab");
  ExpectGolden(ui, "studio_ab");
  ExpectGolden(Crop(ui, env.app->layout().footers[2]), "studio_legend_locked");
  EXPECT_EQ(OverlappingText(), std::vector<std::string>{});
}

// The smallest supported window: everything shown, no text over text, the legend with its ticks.
TEST(StudioGolden, Window1024x600) {
  StudioEnv env;
  MakeEnv(&env, 1024, 600);
  if (IsSkipped() || HasFatalFailure()) return;
  CompareTwoRuns(env, 3);
  env.Frames(1);  // a selection belongs to the GoF shown: show it first
  SelectNextWorseRegion(env.app->model());  // the worst region: tinted in decoded A, outlined in error A
  ASSERT_GE(env.app->model().selected_node, 0);
  env.Frames(2);
  EXPECT_FALSE(env.app->layout().sidebar.empty());
  EXPECT_FALSE(env.app->layout().plots[0].empty());
  EXPECT_FALSE(env.app->layout().footers[2].empty());
  ExpectGolden(CaptureUi(env, "1024"), "studio_ui_1024x600");
  EXPECT_EQ(OverlappingText(), std::vector<std::string>{});
}

// The overlap check itself: text drawn over text is found, text beside text is not.
TEST(StudioText, DetectorFindsTextOverText) {
  if (!render::HeadlessContext::DisplayAvailable()) GTEST_SKIP() << "no EGL display on this machine";
  auto p = HeadlessPlatform::Create(PlatformOptions{320, 200, false});
  ASSERT_TRUE(p.ok()) << p.error();
  for (bool overlap : {false, true}) {
    (*p)->NewFrame();
    ImGui::SetNextWindowPos({0, 0});
    ImGui::SetNextWindowSize({320, 200});
    ImGui::Begin("t");
    ImDrawList* d = ImGui::GetWindowDrawList();
    d->AddText({20, 40}, IM_COL32_WHITE, "bpvf 12.4");
    d->AddText({overlap ? 44.0f : 140.0f, overlap ? 44.0f : 40.0f}, IM_COL32_WHITE, "RMSE");
    ImGui::End();
    ImGui::Render();
    EXPECT_EQ(OverlappingText().empty(), !overlap);
  }
}

// No text is drawn over other text at any window size from 1024x600 up, single run or compared,
// with the built-in font (the goldens') and with the UI's TrueType font.
TEST(StudioText, NeverOverlapsFrom1024x600Up) {
  for (bool ttf : {false, true})
    for (auto [w, h] : {std::pair{1024, 600}, {1280, 720}, {1600, 900}, {1920, 1080}}) {
      StudioEnv env;
      if (!render::HeadlessContext::DisplayAvailable()) GTEST_SKIP() << "no EGL display on this machine";
      auto p = HeadlessPlatform::Create(PlatformOptions{w, h, ttf});
      ASSERT_TRUE(p.ok()) << p.error();
      env.platform = std::move(*p);
      StudioOptions o;
      o.input.clear();
      auto app = StudioApp::Create(o);
      ASSERT_TRUE(app.ok());
      env.app = std::move(*app);
      for (bool compare : {false, true}) {
        CompareTwoRuns(env, 3);
        env.app->model().SetCompare(compare);
        env.Frames(3);
        EXPECT_EQ(OverlappingText(), std::vector<std::string>{})
            << w << "x" << h << (ttf ? " DejaVu" : " built-in font") << (compare ? ", A/B" : "");
      }
    }
}

}  // namespace
}  // namespace edmc::studio
