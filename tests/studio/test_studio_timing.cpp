// The studio's timing logic, without GL: the input queue (taps and drags shorter than a frame),
// the ETA model over a job's stages, and the video plans (split from test_studio_logic.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include <atomic>
#include <thread>

#include "app/studio/eta.h"
#include "app/studio/jobs.h"
#include "app/studio/platform/input_queue.h"
#include "app/studio/ui/keys.h"
#include "app/studio/ui/progress_text.h"
#include "app/studio/video.h"
#include "tests/studio/studio_env.h"
#include "tests/support/mesh_generators.h"

namespace edmc::studio {
namespace {
TEST(InputQueue, AFastDragIsSeenWithTheButtonDown) {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  InputQueue q;
  q.Push({InputEvent::kMousePos, 0.00, 0, false, 500, 300});
  q.Push({InputEvent::kMouseButton, 0.01, 0, true});
  for (int i = 1; i <= 13; ++i) q.Push({InputEvent::kMousePos, 0.01 + 0.03 * i, 0, false, 500.0f + 10 * i, 300});
  q.Push({InputEvent::kMouseButton, 0.45, 0, false});
  q.Feed(io);
  EXPECT_TRUE(io.MouseDown[0]);
  EXPECT_FLOAT_EQ(io.MousePos.x, 500);  // pressed where it was
  q.Feed(io);
  EXPECT_TRUE(io.MouseDown[0]) << "the moves come with the button down";
  EXPECT_FLOAT_EQ(io.MousePos.x, 630);
  q.Feed(io);
  EXPECT_FALSE(io.MouseDown[0]);
  EXPECT_TRUE(q.empty());
  ImGui::DestroyContext();
}

TEST(InputQueue, TapsAndDoubleClicksShorterThanAFrameAreNotLost) {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  InputQueue q;
  q.Push({InputEvent::kKey, 0.01, 'W', true});
  q.Push({InputEvent::kKey, 0.06, 'W', false});
  EXPECT_EQ(q.Feed(io), 1);
  EXPECT_TRUE(io.KeysDown['W']);  // frame 1: down
  EXPECT_EQ(q.Feed(io), 1);
  EXPECT_FALSE(io.KeysDown['W']);  // frame 2: up
  // Two clicks 0.15 s apart, all four events between two frames.
  q.Push({InputEvent::kMousePos, 0.20, 0, false, 100, 80});
  q.Push({InputEvent::kMouseButton, 0.21, 0, true});
  q.Push({InputEvent::kMouseButton, 0.25, 0, false});
  q.Push({InputEvent::kMouseButton, 0.36, 0, true});
  q.Push({InputEvent::kMouseButton, 0.40, 0, false});
  std::vector<bool> down, doubled;
  while (!q.empty()) {
    q.Feed(io);
    down.push_back(io.MouseDown[0]);
    doubled.push_back(io.MouseDoubleClickTime > 1.0f);
  }
  EXPECT_EQ(down, (std::vector<bool>{true, false, true, false}));
  EXPECT_EQ(doubled, (std::vector<bool>{false, false, true, false}));
  EXPECT_EQ(io.MousePos.x, 100);
  // Two clicks 0.5 s apart are two single clicks.
  q.Push({InputEvent::kMouseButton, 1.0, 0, true});
  q.Push({InputEvent::kMouseButton, 1.05, 0, false});
  q.Push({InputEvent::kMouseButton, 1.5, 0, true});
  bool any_double = false;
  while (!q.empty()) q.Feed(io), any_double |= io.MouseDoubleClickTime > 1.0f;
  EXPECT_FALSE(any_double);
  // Modifiers follow the keys held.
  q.Push({InputEvent::kKey, 2.0, keys::kLeftShift, true});
  q.Feed(io);
  EXPECT_TRUE(io.KeyShift);
  ImGui::DestroyContext();
}

// The ETA counts every stage still to come: at "P-frame 9 of 10" of a dancer-sized encode the
// METRO and heatmap passes are most of what is left (they were 6 of 9 s).
TEST(Progress, EtaCoversEveryStageOfTheJob) {
  EtaModel eta;
  JobPlan plan = JobPlan::Of({JobPart::kCode, JobPart::kDecode, JobPart::kMeasure, JobPart::kHeatmaps});
  plan.frames = 10;
  plan.kvertices = 20;
  const PartRates r = DefaultPartRates();
  eta.Start(plan, 0.0);
  EXPECT_LT(eta.Remaining(0.2), 0) << "too early to tell";
  eta.Observe(Stage::kIFrame, 0, 0, 10, 0, 0.1);
  eta.Observe(Stage::kPFrame, 0, 8, 10, 0, 2.0);  // 8 frames in the 1.9 s since coding began
  const double later = 10 * 20 * (r[size_t(JobPart::kDecode)] + r[size_t(JobPart::kMeasure)] + r[size_t(JobPart::kHeatmaps)]);
  // The pace of the coding so far scales the rest by its square root (coding's cost is also
  // the settings', not only the machine's).
  const double code_model = 8 * 20 * r[size_t(JobPart::kCode)];
  EXPECT_NEAR(eta.Remaining(2.0), 2 * 1.9 / 8 + later * std::sqrt(1.9 / code_model), 1e-9);
  EXPECT_GT(eta.Remaining(2.0), 5.0) << "measuring is most of what is left";
  // Measuring half done at its own pace: the rest of it and the heatmaps at this job's pace.
  eta.Observe(Stage::kDecoding, 0, 0, 10, 0, 2.5);
  eta.Observe(Stage::kEvaluating, 0, 0, 10, 0, 2.6);
  eta.Observe(Stage::kEvaluating, 0, 5, 10, 0, 4.6);
  const double heat = 10 * 20 * r[size_t(JobPart::kHeatmaps)];
  // This job's pace: coding took 2.4 s (counted by the square root of its ratio to the model),
  // decoding 0.1 s.
  const double code = 10 * 20 * r[size_t(JobPart::kCode)], decode = 10 * 20 * r[size_t(JobPart::kDecode)];
  const double pace = (code * std::sqrt(2.4 / code) + 0.1) / (code + decode);
  EXPECT_NEAR(eta.Remaining(4.6), 2.0 + pace * heat, 1e-6);
  eta.Observe(Stage::kEvaluating, kHeatmapPass, 0, 10, 0, 6.6);
  eta.Observe(Stage::kEvaluating, kHeatmapPass, 9, 10, 0, 7.5);
  EXPECT_NEAR(eta.Remaining(7.5), 0.1, 1e-6);
  EXPECT_GT(eta.Fraction(7.5), 0.95f);
  eta.Finish(7.6);
  // It learnt: METRO took 4.0 s for 10 x 20k vertices, half-way from the prior.
  EXPECT_NEAR(eta.rates()[size_t(JobPart::kMeasure)], 0.5 * r[size_t(JobPart::kMeasure)] + 0.5 * 4.0 / 200, 1e-12);
  EXPECT_LT(eta.Remaining(8.0), 0) << "no job";
}

// Coding 3x slower than the model: a loaded machine, or settings that cost more (RD edits):
// measuring is taken sqrt(3) slower. With the ADMM optimiser coding is slow by itself: the
// other parts keep the model's pace.
TEST(Progress, EtaFollowsTheMachinesPaceButNotTheOptimisers) {
  JobPlan plan = JobPlan::Of({JobPart::kCode, JobPart::kMeasure});
  plan.frames = 10;
  plan.kvertices = 20;
  const PartRates r = DefaultPartRates();
  const double code = 10 * 20 * r[size_t(JobPart::kCode)], measure = 10 * 20 * r[size_t(JobPart::kMeasure)];
  EtaModel slow;
  slow.Start(plan, 0);
  slow.Observe(Stage::kPFrame, 0, 0, 10, 0, 0.0);
  slow.Observe(Stage::kPFrame, 0, 5, 10, 0, 1.5 * code);  // half the frames in 3x the time
  EXPECT_NEAR(slow.Remaining(1.5 * code), 1.5 * code + std::sqrt(3.0) * measure, 1e-9);
  EtaModel admm;
  admm.Start(plan, 0);
  admm.Observe(Stage::kKeyNodes, 0, 0, 10, 0, 0.0);
  admm.Observe(Stage::kPFrame, 0, 5, 10, 0, 1.5 * code);
  EXPECT_NEAR(admm.Remaining(1.5 * code), 1.5 * code + measure, 1e-9);
}

// A sweep's points each go through all their parts; the steps still to come count whole.
TEST(Progress, EtaCountsTheStepsStillToCome) {
  EtaModel eta;
  JobPlan plan = JobPlan::Of({JobPart::kCodeIntra, JobPart::kMeasure}, 3);
  plan.frames = 10;
  plan.kvertices = 1;
  PartRates rates{};
  rates[size_t(JobPart::kCodeIntra)] = 0.1, rates[size_t(JobPart::kMeasure)] = 0.2;  // 1 s and 2 s a step
  eta.set_rates(rates);
  eta.Start(plan, 0);
  eta.Observe(Stage::kIFrame, 0, 0, 10, 0, 0.0);
  eta.Observe(Stage::kIFrame, 0, 5, 10, 0, 0.5);  // on the model's pace
  EXPECT_NEAR(eta.Remaining(0.5), 0.5 + 2 + 2 * 3, 1e-9);
  eta.Observe(Stage::kEvaluating, 0, 0, 10, 0, 1.0);
  eta.Observe(Stage::kIFrame, 0, 0, 10, 1, 3.0);  // step 2 begins, step 1 took the model's 3 s
  EXPECT_NEAR(eta.Remaining(3.0), 1 + 2 + 3, 1e-9);
  EXPECT_NEAR(eta.Fraction(3.0), 3.0f / 9.0f, 1e-6);
}

TEST(Video, PlanCoversPlaybackOrOneWholeTurn) {
  const VideoPlan play = VideoPlan::Make(10, false, 30, 12, 0.5f);
  EXPECT_EQ(play.total, 10);
  EXPECT_EQ(play.FrameAt(9), 9);
  EXPECT_FLOAT_EQ(play.YawAt(7), 0.5f);
  const VideoPlan turn = VideoPlan::Make(10, true, 30, 12, 0.0f);
  EXPECT_EQ(turn.total, 360);           // 12 s at 30 fps
  EXPECT_EQ(turn.FrameAt(23), 3);       // the sequence loops meanwhile
  EXPECT_NEAR(turn.YawAt(180), 3.14159f, 1e-4);
  EXPECT_EQ(VideoPlan::Make(500, true, 5, 12, 0).total, 500);  // at least one pass of the sequence
}

// A 10-frame capture lasts 3 s by default: each frame held for 3 video frames (10 fps), 3 loops.
TEST(Video, ShortCapturesAreHeldAndLoopedToTheMinimumLength) {
  const VideoPlan p = VideoPlan::Make(10, false, 30, 12, 0, 3.0);
  EXPECT_EQ(p.hold, 3);
  EXPECT_EQ(p.loops, 3);
  EXPECT_EQ(p.total, 90);
  EXPECT_EQ(p.FrameAt(0), 0);
  EXPECT_EQ(p.FrameAt(2), 0);
  EXPECT_EQ(p.FrameAt(3), 1);
  EXPECT_EQ(p.FrameAt(29), 9);
  EXPECT_EQ(p.FrameAt(30), 0);  // the second pass
  EXPECT_GE(double(p.total) / 30, 3.0);
  // Long enough already: played once at the capture's rate.
  const VideoPlan longer = VideoPlan::Make(120, false, 30, 12, 0, 3.0);
  EXPECT_EQ(longer.hold, 1);
  EXPECT_EQ(longer.total, 120);
  // 3 frames: held 3 each, looped 10 times; 200 frames for 7.5 s (225 wanted): held twice, once through
  EXPECT_EQ(VideoPlan::Make(3, false, 30, 12, 0, 3.0).total, 90);
  EXPECT_EQ(VideoPlan::Make(200, false, 30, 12, 0, 7.5).total, 400);  // held twice, once through
}

// Without ffmpeg on PATH a video becomes numbered PNG frames beside it, and says so.
TEST(Video, WithoutFfmpegWritesPngFrames) {
  const std::string dir = test::TempDir("video_fallback");
  const std::string old_path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", dir.c_str(), 1);  // a folder with no ffmpeg in it
  std::string note;
  Expected<std::unique_ptr<FrameSink>> sink = OpenVideoSink(dir + "/clip.mp4", 30, &note);
  setenv("PATH", old_path.c_str(), 1);
  ASSERT_TRUE(sink.ok()) << sink.status().message();
  EXPECT_NE(note.find("ffmpeg is not installed"), std::string::npos) << note;
  const render::Image frame{4, 2, std::vector<uint8_t>(4 * 2 * 4, 200)};
  ASSERT_TRUE((*sink)->Write(frame).ok());
  ASSERT_TRUE((*sink)->Write(frame).ok());
  ASSERT_TRUE((*sink)->Finish().ok());
  EXPECT_EQ((*sink)->frames(), 2);
  EXPECT_TRUE(std::filesystem::exists(dir + "/clip_frames/frame_0001.png"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/clip.mp4"));
  EXPECT_EQ(FindProgram("no-such-program-edmc"), "");
  EXPECT_NE(FindProgram("sh"), "");
}

}  // namespace
}  // namespace edmc::studio
