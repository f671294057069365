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

}  // namespace
}  // namespace edmc::studio
