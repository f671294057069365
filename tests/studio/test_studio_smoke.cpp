// The studio's frame loop, headless, on a generated sequence: encode with P-frames through the
// worker while frames keep being drawn, then check the model (frames, P-frames), the scene (key
// nodes drawn, views redrawn only on change), keys, and picking a node with the mouse.
#include <gtest/gtest.h>

#include "app/studio/controller.h"
#include "app/studio/image_content.h"
#include "app/studio/model_queries.h"
#include "app/studio/platform/input_queue.h"
#include "app/studio/ui/keys.h"
#include "tests/studio/studio_env.h"

namespace edmc::studio {
namespace {

class StudioSmoke : public ::testing::Test {
 protected:
  void SetUp() override {
    MakeEnv(&env_, 640, 360);
    if (IsSkipped() || HasFatalFailure()) return;
    Model& m = env_.app->model();
    SmallEncoderSettings(m.settings);
    m.SetSequence(GeneratedFigure(8));
  }
  StudioEnv env_;
};

TEST_F(StudioSmoke, EncodesWhileDrawingThenShowsPredictedFramesNodesAndPicks) {
  StudioApp& app = *env_.app;
  Model& m = app.model();
  env_.Frames(2);
  EXPECT_EQ(m.frame_count(), 8);
  EXPECT_EQ(app.scene().nodes_drawn(), 0u);  // nothing encoded yet

  ASSERT_TRUE(StartEncode(m, app.worker()));
  EXPECT_FALSE(StartEncode(m, app.worker())) << "one job at a time";
  const int busy_frames = env_.RunUntilIdle();
  EXPECT_GT(busy_frames, 0) << "the UI kept drawing while the worker encoded";
  ASSERT_NE(m.result, nullptr) << (m.messages.empty() ? "" : m.messages.back().text);
  EXPECT_EQ(m.result->frame_count(), 8);
  EXPECT_EQ(m.result->pframe_count(), 6);  // GoF 4: I P P P I P P P

  // A P-frame: predicted mesh, nodes on the decoded view, a heatmap with real errors.
  for (int i = 0; i < 2; ++i) {
    env_.platform->PressKey(keys::kRight);
    env_.Frames(2);  // down, then up
  }
  EXPECT_EQ(m.frame(), 2);
  ASSERT_NE(m.coded_frame(), nullptr);
  EXPECT_EQ(m.coded_frame()->info.type, format::FrameType::kPredicted);
  EXPECT_EQ(app.scene().nodes_drawn(), 24u);
  EXPECT_EQ(m.coded_frame()->vertex_error.size(), m.coded_frame()->mesh.vertex_count());

  // Nothing changes: no view is redrawn (software GL is slow).
  const int redraws = app.scene().redraws();
  env_.Frames(3);
  EXPECT_EQ(app.scene().redraws(), redraws);

  // Hover then click a visible node in the decoded view: it becomes the selection.
  const Rect img = app.layout().images[size_t(ViewId::kDecoded)];
  glm::vec2 px{0.0f};
  const int node = VisibleNode(m, app.scene().size(ViewId::kDecoded), &px);
  ASSERT_GE(node, 0) << "no key node is visible in the decoded view";
  env_.platform->SetMousePos(img.x + px.x, img.y + px.y);
  env_.Frames(1);
  EXPECT_EQ(m.hovered_node, node);
  env_.platform->SetMouseButton(0, true);
  env_.Frames(1);
  env_.platform->SetMouseButton(0, false);
  env_.Frames(1);
  EXPECT_EQ(m.selected_node, node);
  const NodeInfo info = DescribeNode(m, node);
  EXPECT_GT(info.region_vertices, 0u);
  EXPECT_TRUE(info.has_motion);  // a P-frame sends R, T for every node
  EXPECT_GT(app.scene().redraws(), redraws) << "the selection highlight redraws the decoded view";

  // A click on empty background clears the selection.
  env_.platform->SetMousePos(img.x + 3, img.y + 3);
  env_.Frames(1);
  env_.platform->SetMouseButton(0, true);
  env_.Frames(1);
  env_.platform->SetMouseButton(0, false);
  env_.Frames(1);
  EXPECT_EQ(m.selected_node, -1);
}

TEST_F(StudioSmoke, KeysPlayStepToggleAndShowHelp) {
  Model& m = env_.app->model();
  env_.Frames(1);
  env_.platform->PressKey(keys::kEnd);
  env_.Frames(2);
  EXPECT_EQ(m.frame(), 7);
  env_.platform->PressKey(keys::kHome);
  env_.Frames(2);
  EXPECT_EQ(m.frame(), 0);
  env_.platform->PressKey(keys::kSpace);
  env_.Frames(4);  // 1/30 s a frame at 30 fps: about a frame per frame
  EXPECT_TRUE(m.playback.playing);
  EXPECT_GE(m.frame(), 2);
  env_.platform->PressKey(keys::kSpace);
  env_.Frames(1);
  EXPECT_FALSE(m.playback.playing);
  const bool wire = m.view.wireframe;
  env_.platform->PressKey('W');
  env_.platform->PressKey('H');  // two different keys may go down in the same frame
  env_.Frames(2);
  EXPECT_NE(m.view.wireframe, wire);
  EXPECT_TRUE(m.show_help);
  env_.platform->PressKey(keys::kEscape);
  env_.Frames(2);
  EXPECT_FALSE(m.show_help);
}

TEST_F(StudioSmoke, CapturesTheWindowAndOneView) {
  const std::string dir = test::TempDir("studio_capture");
  env_.Frames(1);
  env_.app->RequestCapture(dir + "/window.png");
  env_.Frames(1);
  ASSERT_TRUE(env_.app->capture_status().ok()) << env_.app->capture_status().message();
  auto window = render::ReadPng(dir + "/window.png");
  ASSERT_TRUE(window.ok()) << window.error();
  EXPECT_EQ(window->width, 640);
  EXPECT_EQ(window->height, 360);
  env_.app->RequestCapture(dir + "/source.png", int(ViewId::kSource));
  env_.Frames(1);
  auto view = render::ReadPng(dir + "/source.png");
  ASSERT_TRUE(view.ok()) << view.error();
  EXPECT_EQ(view->width, int(env_.app->layout().images[0].w));
  // The source view shows the figure: not one flat colour.
  int distinct = 0;
  for (size_t i = 4; i < view->rgba.size(); i += 4 * 97) distinct += view->rgba[i] != view->rgba[0];
  EXPECT_GT(distinct, 5);
  env_.app->RequestCapture("/nonexistent/dir/shot.png");
  env_.Frames(1);
  EXPECT_EQ(env_.app->capture_status().code(), ErrorCode::kIoError);
}

// At 5 frames a second (software GL on a big capture) a key tap and a double click shorter than
// a frame reach the app through the platform's event queue, the double click by the events'
// times: both are handled.
TEST_F(StudioSmoke, TapAndDoubleClickAtFiveFramesASecondAreHandled) {
  StudioApp& app = *env_.app;
  Model& m = app.model();
  HeadlessPlatform& p = *env_.platform;
  p.set_frame_seconds(0.2f);
  env_.Frames(2);
  const bool wire = m.view.wireframe;
  const double t = p.time();
  p.Push({InputEvent::kKey, t + 0.02, 'W', true});  // a 50 ms tap inside one frame
  p.Push({InputEvent::kKey, t + 0.07, 'W', false});
  env_.Frames(3);
  EXPECT_NE(m.view.wireframe, wire) << "the tap was lost";
  EXPECT_FALSE(p.HasPendingInput());

  // Zoom out, then double-click the source view: a double click fits the camera.
  const float fitted = m.camera.distance();
  m.camera.Zoom(0.25f);
  ASSERT_GT(m.camera.distance(), 2 * fitted);
  const Rect img = app.layout().images[size_t(ViewId::kSource)];
  const float x = img.x + 0.5f * img.w, y = img.y + 0.5f * img.h;
  const double u = p.time();
  p.Push({InputEvent::kMousePos, u + 0.01, 0, false, x, y});
  p.Push({InputEvent::kMouseButton, u + 0.03, 0, true});
  p.Push({InputEvent::kMouseButton, u + 0.08, 0, false});
  p.Push({InputEvent::kMouseButton, u + 0.16, 0, true});  // 130 ms after the first press
  p.Push({InputEvent::kMouseButton, u + 0.19, 0, false});
  env_.Frames(6);
  EXPECT_NEAR(m.camera.distance(), fitted, 1e-3f * fitted) << "the double click was lost";

  // Two clicks 0.6 s apart are no double click, however the frames fall.
  m.camera.Zoom(0.25f);
  const float zoomed = m.camera.distance();
  const double v = p.time();
  p.Push({InputEvent::kMouseButton, v + 0.01, 0, true});
  p.Push({InputEvent::kMouseButton, v + 0.05, 0, false});
  p.Push({InputEvent::kMouseButton, v + 0.61, 0, true});
  p.Push({InputEvent::kMouseButton, v + 0.65, 0, false});
  env_.Frames(6);
  EXPECT_FLOAT_EQ(m.camera.distance(), zoomed);
}

// The browser's path field and its list stay in step: a folder is listed, a file is opened with
// the list moved to its folder, and a path that names nothing leaves the field at the folder.
TEST_F(StudioSmoke, BrowserKeepsPathAndListInStep) {
  StudioApp& app = *env_.app;
  UiRequests requests;
  PanelContext c{app.model(), app.worker(), app.scene(), app.layout(), requests};
  BrowserState& b = app.model().browser;
  const std::string cesium = test::Asset("cesiumman");
  b.typed = cesium;
  BrowserGo(c);
  EXPECT_EQ(std::filesystem::path(b.dir), std::filesystem::weakly_canonical(cesium));
  EXPECT_EQ(b.typed, b.dir);
  EXPECT_TRUE(requests.open.empty()) << "a folder is listed, not opened";
  b.typed = cesium + "/no_such_frame.obj";
  BrowserGo(c);
  EXPECT_FALSE(b.error.empty());
  EXPECT_EQ(b.typed, b.dir) << "the field is back in step with the list";
  EXPECT_TRUE(requests.open.empty());
  const std::string file = (std::filesystem::path(b.dir) / "cesiumman_0004.obj").string();
  b.typed = file;
  BrowserGo(c);
  EXPECT_EQ(requests.open, file);
  EXPECT_EQ(b.selected, "cesiumman_0004.obj");
  EXPECT_TRUE(b.error.empty());
}

// Two runs compared: the decoded and error columns split into A | B, both drawn, with key
// nodes on each side; B flips to full size with one key.
TEST_F(StudioSmoke, ComparesTwoRunsSideBySideAndFlips) {
  StudioApp& app = *env_.app;
  Model& m = app.model();
  auto still = std::make_shared<const LoadedSequence>(
      MakeLoadedSequence(test::MakeFigureSequence(4, /*changing_topology=*/false), "generated", "figure"));
  m.SetSequence(still);
  m.AddResult(SyntheticResult(*still, 2));
  m.AddResult(SyntheticResult(*still, 4));
  env_.platform->PressKey('V');
  env_.Frames(3);
  ASSERT_TRUE(m.comparing());
  EXPECT_TRUE(app.layout().split);
  EXPECT_FALSE(app.layout().images[size_t(ViewId::kErrorB)].empty());
  SeekFrame(m.playback, 1, m.frame_count());
  env_.Frames(2);
  EXPECT_EQ(app.scene().nodes_drawn(0), 24u);
  EXPECT_EQ(app.scene().nodes_drawn(1), 24u);
  EXPECT_TRUE(HeatLocked(m));  // auto: locked while comparing
  // Frame 1 is a P-frame of run A (GoF 2)... and of run B (GoF 4): both drift, by the same
  // pattern, so the two error views look alike; frame 2 is an I-frame of A only.
  SeekFrame(m.playback, 2, m.frame_count());
  env_.Frames(2);
  const render::Image a = app.scene().ReadView(ViewId::kError), b = app.scene().ReadView(ViewId::kErrorB);
  ASSERT_EQ(a.width, b.width);
  EXPECT_GT(render::CompareImages(a, b, 10).pixels_over, 100) << "A (exact I-frame) and B (drifted) differ";
  env_.platform->PressKey('B');
  env_.Frames(3);
  EXPECT_TRUE(m.compare.flip && m.compare.show_b);
  EXPECT_FALSE(app.layout().split);
  EXPECT_EQ(Scene::SideOf(m, ViewId::kDecoded), 1);
}

// A chord faster than a frame quits: ctrl down, q down and up, ctrl up within 1 ms; and as
// xdotool types it under Xvfb, ctrl down in one frame, then q down, ctrl up, q up within 0.1 ms
// in the next (ctrl let go before q).
TEST(StudioKeys, KeyChordWithinOneFrameIsTaken) {
  for (bool ctrl_first_frame : {false, true}) {
    StudioEnv env;
    MakeEnv(&env, 320, 180);
    if (IsSkipped() || HasFatalFailure()) return;
    HeadlessPlatform& p = *env.platform;
    env.Frames(2);
    const double t = p.time();
    p.Push({InputEvent::kKey, t + 0.0001, keys::kLeftControl, true});
    if (ctrl_first_frame) env.Frames(1);
    const double u = p.time();
    p.Push({InputEvent::kKey, u + 0.0003, 'Q', true});
    p.Push({InputEvent::kKey, u + 0.0004, keys::kLeftControl, false});
    p.Push({InputEvent::kKey, u + 0.0005, 'Q', false});
    env.Frames(3);
    EXPECT_TRUE(env.app->quit_requested()) << (ctrl_first_frame ? "ctrl in the frame before" : "all in one frame");
  }
}

// The keys of going to the error and of comparing: Z frames the worst point, M shows A - B,
// I cycles the error direction.
TEST_F(StudioSmoke, WorstPointDiffAndDirectionKeys) {
  StudioApp& app = *env_.app;
  Model& m = app.model();
  auto still = StillFigure(8);
  m.SetSequence(still);
  m.AddResult(SyntheticResult(*still, 2));
  m.AddResult(SyntheticResult(*still, 4));
  SeekFrame(m.playback, 3, m.frame_count());
  env_.Frames(2);
  const float home = m.camera.distance();
  env_.platform->PressKey('Z');
  env_.Frames(2);
  EXPECT_LT(m.camera.distance(), 0.6f * home) << "Z: the camera went to the worst point";
  EXPECT_GE(m.selected_node, 0);
  env_.platform->PressKey('R');
  env_.Frames(2);
  EXPECT_FLOAT_EQ(m.camera.distance(), home);
  env_.platform->PressKey(keys::kPeriod);  // the selection stays: the region is framed
  env_.Frames(2);
  EXPECT_LT(m.camera.distance(), home);
  EXPECT_EQ(m.view.error_side, ErrorSide::kBoth);
  env_.platform->PressKey('I');
  env_.Frames(2);
  EXPECT_EQ(m.view.error_side, ErrorSide::kDecoded);
  EXPECT_TRUE(app.layout().images[size_t(ViewId::kErrorB)].empty()) << "one run, one direction: no split";
  env_.platform->PressKey('V');
  env_.platform->PressKey('M');
  env_.Frames(4);
  ASSERT_TRUE(m.comparing());
  EXPECT_TRUE(m.view.ab_diff);
  EXPECT_EQ(ContentOf(m, ViewId::kErrorB).kind, ImageKind::kDiff);
  EXPECT_TRUE(m.ab.valid());
  const render::Image diff = app.scene().ReadView(ViewId::kErrorB);
  env_.platform->PressKey('M');
  env_.Frames(2);
  EXPECT_GT(render::CompareImages(diff, app.scene().ReadView(ViewId::kErrorB), 10).pixels_over, 100)
      << "the A - B view is not B's heatmap";
}

// A video shows the views and their caption only (presentation layout, no tooltips, nothing
// hovered), and a short capture lasts 3 s; afterwards the window is as it was.
TEST_F(StudioSmoke, VideoIsChromeFreeAndAtLeastThreeSeconds) {
  StudioApp& app = *env_.app;
  Model& m = app.model();
  m.SetResult(SyntheticResult(*m.sequence, 4));
  env_.Frames(2);
  const std::string dir = test::TempDir("studio_video_chrome");
  const std::string old_path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", dir.c_str(), 1);  // no ffmpeg: PNG frames, counted here
  env_.platform->SetMousePos(300, 100);  // over a view: a tooltip would show
  app.StartVideo(dir + "/clip.mp4", false, 10);  // 10 fps: 30 video frames make the 3 s
  setenv("PATH", old_path.c_str(), 1);
  ASSERT_TRUE(app.recording());
  env_.Frames(1);
  EXPECT_TRUE(m.present);
  EXPECT_FALSE(m.view.tooltips);
  EXPECT_FALSE(m.view.show_worst);
  EXPECT_TRUE(app.layout().sidebar.empty());
  EXPECT_TRUE(app.layout().timeline.empty());
  EXPECT_FALSE(app.layout().caption.empty());
  int frames = 1;
  while (app.recording() && frames < 400) env_.Frames(1), ++frames;
  EXPECT_FALSE(app.recording());
  EXPECT_TRUE(app.record_status().ok()) << app.record_status().message();
  EXPECT_GE(frames / 10.0, 3.0) << "8 frames at 10 fps would last 0.8 s";
  EXPECT_TRUE(std::filesystem::exists(dir + "/clip_frames/frame_0031.png"));  // 4 loops of 8
  EXPECT_FALSE(std::filesystem::exists(dir + "/clip_frames/frame_0032.png"));
  EXPECT_FALSE(m.present);
  EXPECT_TRUE(m.view.tooltips);
  EXPECT_TRUE(m.view.show_worst);
}

}  // namespace
}  // namespace edmc::studio
