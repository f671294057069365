// Headless golden images of the studio (small, with tolerance): the whole UI showing a coded
// sequence with P-frames (960x540: the full layout), the compact layout of a small window
// (480x270: views and timeline), and the decoded view with control regions and a selected node.
// The coded sequence is made up in code (SyntheticResult), so the pictures pin the studio and the
// renderer, not the solver; test_studio_smoke runs the real encoder. Regenerate after an
// intended change with EDMC_UPDATE_GOLDEN=1 and look at tests/golden/studio_*.png.
#include <gtest/gtest.h>

#include "app/studio/focus.h"
#include "app/studio/frame_queries.h"
#include "app/studio/eta.h"

#include <atomic>
#include <thread>
#include "tests/studio/studio_env.h"

namespace edmc::studio {
namespace {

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

// The error column of the A/B pair with A - B in B's place: A (GoF 4) drifts more than B (GoF 2)
// at frame 3, so the difference is red where B is better; and the legends of both under it.
// The "visible A/B difference".
TEST(StudioGolden, AMinusBView) {
  StudioEnv env;
  MakeEnv(&env, 960, 540);
  if (IsSkipped() || HasFatalFailure()) return;
  CompareTwoRuns(env, 3);
  env.app->model().view.ab_diff = true;
  env.Frames(3);
  const render::Image diff = env.app->scene().ReadView(ViewId::kErrorB);
  ExpectGolden(diff, "studio_ab_diff");
  // Mostly red: B is better nearly everywhere in this frame (A - B > 0).
  size_t red = 0, blue = 0;
  for (size_t i = 0; i + 3 < diff.rgba.size(); i += 4) {
    const int r = diff.rgba[i], b = diff.rgba[i + 2];
    red += r > b + 40, blue += b > r + 40;
  }
  EXPECT_GT(red, 4 * blue + 200) << red << " red, " << blue << " blue";
  const render::Image ui = CaptureUi(env, "ab_diff");
  ExpectGolden(Crop(ui, env.app->layout().footers[2]), "studio_legend_diff");
}

// One run with both directions side by side (source -> decoded on M_t, decoded -> source on
// M'_t), the worst point marked, then the camera on it (Z, --focus worst).
TEST(StudioGolden, BothDirectionsAndTheWorstPoint) {
  StudioEnv env;
  MakeEnv(&env, 960, 540);
  if (IsSkipped() || HasFatalFailure()) return;
  Model& m = env.app->model();
  SmallEncoderSettings(m.settings);
  m.SetSequence(StillFigure(8));
  m.SetResult(SyntheticResult(*m.sequence, 4));
  m.view.show_timings = false;
  SeekFrame(m.playback, 3, m.frame_count());
  env.Frames(2);
  ASSERT_TRUE(env.app->layout().split_error);
  const render::Image source_side = env.app->scene().ReadView(ViewId::kError);
  ExpectGolden(source_side, "studio_error_source_side");
  EXPECT_GT(render::CompareImages(source_side, env.app->scene().ReadView(ViewId::kErrorB), 10).pixels_over, 200)
      << "the two directions differ on the figure's left";
  ASSERT_TRUE(FocusWorstPoint(m));
  env.Frames(2);
  ExpectGolden(env.app->scene().ReadView(ViewId::kDecoded), "studio_focus_worst");
}

// SyntheticResult with what an ADMM layout and residuals add: a key frame in the middle of each
// GoF, a removal cost per node (rising away from the figure's vertical centre line, as an
// optimised layout's limbs do), and per P-frame a prediction 1.8x as far off the source as
// M'_t (the residual took the rest back), with its residual bits.
std::shared_ptr<const CodingResult> AdmmResidualResult(const LoadedSequence& seq, int gof) {
  auto r = std::make_shared<CodingResult>(*SyntheticResult(seq, gof));
  r->settings.node_layout = EncoderSettings::NodeLayout::kAdmm;
  r->predicted_error.assign(r->frames.size(), {});
  const Vec3 centre = seq.box.center();
  for (size_t t = 0; t < r->frames.size(); ++t) {
    EncodedFrame& f = r->frames[t];
    const Mesh& src = seq.frames[t];
    if (f.info.type == format::FrameType::kIntra) {
      f.key_frame = uint32_t(std::min(t + size_t(gof) / 2, r->frames.size() - 1));
      for (uint32_t v : f.model->node_vertices) {
        const Vec3 d = src.positions[v] - centre;
        f.node_cost.push_back(1e-6 * std::exp(12.0 * std::hypot(d.x(), d.z()) / seq.diag));
      }
      continue;
    }
    f.predicted.resize(src.vertex_count());
    for (size_t v = 0; v < src.vertex_count(); ++v) {
      f.predicted[v] = src.positions[v] + 1.8f * (f.mesh.positions[v] - src.positions[v]);
      r->predicted_error[t].push_back(1.8f * f.vertex_error[v]);
    }
    f.info.residual_bits = 3000 + 400 * (t % size_t(gof));
    f.info.bits += f.info.residual_bits;
    r->stream_bytes += f.info.residual_bits / 8;
  }
  PrepareDerivedData(r.get());
  return r;
}

// Nodes coloured by their removal cost, and the decoded and error views before the residual
// (X), which differ from the views after it.
TEST(StudioGolden, NodeCostColoursAndTheViewsBeforeTheResidual) {
  StudioEnv env;
  MakeEnv(&env, 960, 540);
  if (IsSkipped() || HasFatalFailure()) return;
  StudioApp& app = *env.app;
  Model& m = app.model();
  SmallEncoderSettings(m.settings);
  m.SetSequence(StillFigure(8));
  m.SetResult(AdmmResidualResult(*m.sequence, 4));
  m.view.show_timings = false;
  m.view.node_scale = 2.5f;  // big enough to read the colours at this size
  SeekFrame(m.playback, 3, m.frame_count());
  env.Frames(2);
  ASSERT_FALSE(NodeCosts(m).empty());
  ExpectGolden(app.scene().ReadView(ViewId::kDecoded), "studio_view_node_cost");
  const render::Image decoded_after = app.scene().ReadView(ViewId::kDecoded);
  const render::Image error_after = app.scene().ReadView(ViewId::kError);
  ToggleBeforeResidual(m.view);
  env.Frames(2);
  const render::Image decoded_before = app.scene().ReadView(ViewId::kDecoded);
  const render::Image error_before = app.scene().ReadView(ViewId::kError);
  ExpectGolden(decoded_before, "studio_view_before_residual");
  ExpectGolden(error_before, "studio_error_before_residual");
  // The prediction before the residual is another surface, and it is further off: warmer colours.
  EXPECT_GT(render::CompareImages(decoded_after, decoded_before, 10).pixels_over, 200);
  EXPECT_GT(render::CompareImages(error_after, error_before, 10).pixels_over, 200);
}

// The smallest window with the ADMM and residual extras: node-cost legend, key-frame marks on
// the timeline, bits split into motion and residual; no text over text.
TEST(StudioGolden, AdmmAndResidualsAt1024x600) {
  StudioEnv env;
  MakeEnv(&env, 1024, 600);
  if (IsSkipped() || HasFatalFailure()) return;
  Model& m = env.app->model();
  SmallEncoderSettings(m.settings);
  m.settings.node_layout = EncoderSettings::NodeLayout::kAdmm;
  m.settings.residual = EncoderSettings::Residual::kStep;
  m.settings.residual_step_over_diag = 0.0005f;
  m.SetSequence(StillFigure(8));
  m.SetResult(AdmmResidualResult(*m.sequence, 4));
  m.view.show_timings = false;
  SeekFrame(m.playback, 2, m.frame_count());  // a key frame
  env.Frames(3);
  ASSERT_TRUE(IsKeyFrame(*m.result, 2));
  ExpectGolden(CaptureUi(env, "admm1024"), "studio_ui_admm_1024x600");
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

// A job that holds the worker at "P-frame 9 of 10" until released: the progress texts of the
// menu bar and the encoder panel at their longest.
struct HeldJob {
  std::atomic<bool> release{false};
  void Start(Worker& w, const char* label, Stage stage) {
    JobPlan plan = JobPlan::Of({JobPart::kCode, JobPart::kDecode, JobPart::kMeasure, JobPart::kHeatmaps});
    plan.frames = 10;
    w.Start(label, [this, stage](Progress& p, RunQueue&) {
      p.Set(stage, 8, 10);
      while (!release.load()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }, {}, plan);
  }
  ~HeldJob() { release.store(true); }
};

// No text is drawn over other text, and no label is cut short, at any window size from
// 1024x600 up, single run or compared (with A - B and a region selected), with the built-in
// font (the goldens') and with the UI's TrueType font; at 1024x600 and 1600x900 also while a
// job runs (its progress and ETA texts) and while a sequence loads.
TEST(StudioText, NeverOverlapsNorCutFrom1024x600Up) {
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
      const std::string where = std::to_string(w) + "x" + std::to_string(h) + (ttf ? " DejaVu" : " built-in font");
      for (bool compare : {false, true}) {
        CompareTwoRuns(env, 3);
        Model& m = env.app->model();
        m.SetCompare(compare);
        m.view.ab_diff = compare;
        env.Frames(1);
        if (compare) SelectNextWorseRegion(m);
        env.Frames(2);
        EXPECT_EQ(OverlappingText(), std::vector<std::string>{}) << where << (compare ? ", A/B" : "");
        EXPECT_EQ(CutText(), std::vector<std::string>{}) << where << (compare ? ", A/B" : "");
      }
      if (w != 1024 && w != 1600) continue;
      {
        HeldJob job;
        job.Start(env.app->worker(), "Encoding", Stage::kPFrame);
        std::this_thread::sleep_for(std::chrono::milliseconds(600));  // long enough for an ETA
        env.Frames(3);
        EXPECT_EQ(CutText(), std::vector<std::string>{}) << where << ", encoding";
        EXPECT_EQ(OverlappingText(), std::vector<std::string>{}) << where << ", encoding";
      }
      env.app->worker().Wait();
      env.app->model().SetSequence(nullptr);
      {
        HeldJob job;
        job.Start(env.app->worker(), "Loading", Stage::kLoading);
        env.Frames(3);
        EXPECT_EQ(CutText(), std::vector<std::string>{}) << where << ", loading";
      }
      env.app->worker().Wait();
      env.RunUntilIdle();
    }
}

// The cut-text check itself: a label wider than its button is found, one that fits is not.
TEST(StudioText, DetectorFindsCutLabels) {
  if (!render::HeadlessContext::DisplayAvailable()) GTEST_SKIP() << "no EGL display on this machine";
  auto p = HeadlessPlatform::Create(PlatformOptions{320, 200, false});
  ASSERT_TRUE(p.ok()) << p.error();
  for (float width : {240.0f, 60.0f}) {
    (*p)->NewFrame();
    ImGui::SetNextWindowPos({0, 0});
    ImGui::SetNextWindowSize({320, 200});
    ImGui::Begin("t");
    ImGui::Button("Worst in GoF (Shift+G)", {width, 0});
    ImGui::End();
    ImGui::Render();
    EXPECT_EQ(CutText().empty(), width > 100) << width;
  }
}

}  // namespace
}  // namespace edmc::studio
