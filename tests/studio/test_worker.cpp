// The worker thread: one job at a time, progress read while it runs, results applied on the
// calling ("UI") thread through the run queue, cancel, exceptions, and shutdown while busy.
// Meant to run under ThreadSanitizer too (-DEDMC_SANITIZE=thread): every check here reads the
// worker's state from the test thread while the job writes it.
#include <gtest/gtest.h>

#include <cmath>

#include "app/studio/caption.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <new>
#include <thread>

#include "app/studio/controller.h"
#include "app/studio/jobs.h"
#include "app/studio/model.h"
#include "app/studio/worker.h"
#include "codec/encoder.h"
#include "tests/support/mesh_generators.h"
#include "tests/support/test_data.h"

namespace edmc::studio {
namespace {

std::shared_ptr<const LoadedSequence> Figure(int frames) {
  return std::make_shared<const LoadedSequence>(
      MakeLoadedSequence(test::MakeFigureSequence(frames, /*changing_topology=*/true), "generated", "figure"));
}

void SmallSettings(Model& m) {
  m.settings = PaperSettings();  // the generated figure predicts poorly: keep its P-frames
  m.settings.gof_size = 4;
  m.settings.nodes = 16;
  m.settings.solver.reg_schedule = {4.0, 1.0};  // a short schedule: this is about threads
  m.settings.solver.icp_iterations = 2;
}

// Polls like the UI does every frame, until the job is done; returns how many polls saw it busy.
int PollUntilIdle(const Worker& w) {
  int polls = 0;
  while (w.busy()) {
    const Progress& p = w.progress();
    const int done = p.done.load(), total = p.total.load();
    EXPECT_GE(done, 0);
    EXPECT_LE(done, std::max(total, done));
    (void)Stage(p.stage.load());
    ++polls;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return polls;
}

TEST(Worker, EncodesOnItsThreadAndHandsTheResultOverThroughTheQueue) {
  RunQueue queue;
  Model model;
  Worker worker(&queue);
  SmallSettings(model);
  model.SetSequence(Figure(5));
  ASSERT_TRUE(StartEncode(model, worker));
  PollUntilIdle(worker);
  worker.Wait();
  EXPECT_EQ(model.result, nullptr) << "results reach the model only through the queue";
  EXPECT_GE(queue.RunAll(), 1u);
  ASSERT_NE(model.result, nullptr) << (model.messages.empty() ? "" : model.messages.back().text);
  EXPECT_EQ(model.result->frame_count(), 5);
  EXPECT_EQ(model.result->pframe_count(), 3);  // GoF 4: frames 1-3 are P, 4 starts a GoF
  EXPECT_TRUE(model.result->evaluated);
  EXPECT_GT(model.result->bpvf(), 0);
  EXPECT_GT(model.result->summary.rmse_seq, 0);
  EXPECT_GT(model.result->decode_seconds, 0);
  ASSERT_EQ(model.result->overlay.size(), 5u);
  EXPECT_NE(model.result->overlay[1], nullptr);  // P-frames have key nodes and regions
  EXPECT_EQ(model.result->overlay[1], model.result->overlay[2]);  // one overlay per GoF
  EXPECT_TRUE(model.first_error.ok());
  EXPECT_FALSE(model.messages.back().error);
}

TEST(Worker, RunsOneJobAtATime) {
  RunQueue queue;
  Worker worker(&queue);
  std::atomic<bool> release{false};
  std::atomic<int> runs{0};
  auto blocking = [&](Progress& p, RunQueue& q) {
    ++runs;
    while (!release.load() && !p.cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    q.Post([] {});
  };
  ASSERT_TRUE(worker.Start("first", blocking));
  EXPECT_TRUE(worker.busy());
  EXPECT_FALSE(worker.Start("second", blocking)) << "a second job must wait";
  EXPECT_EQ(worker.label(), "first");
  release = true;
  worker.Wait();
  EXPECT_FALSE(worker.busy());
  EXPECT_EQ(queue.RunAll(), 1u);
  ASSERT_TRUE(worker.Start("third", blocking));  // free again
  worker.Wait();
  EXPECT_EQ(runs.load(), 2);
}

TEST(Worker, CancelStopsAnEncodeAndIsNotAnError) {
  RunQueue queue;
  Model model;
  Worker worker(&queue);
  SmallSettings(model);
  model.SetSequence(Figure(12));
  ASSERT_TRUE(StartEncode(model, worker));
  // Wait until it really works on frames, then cancel from this ("UI") thread.
  while (worker.busy() && worker.progress().stage.load() == int(Stage::kIdle))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  worker.Cancel();
  PollUntilIdle(worker);
  worker.Wait();
  queue.RunAll();
  EXPECT_EQ(model.result, nullptr);
  ASSERT_FALSE(model.messages.empty());
  EXPECT_NE(model.messages.back().text.find("cancelled"), std::string::npos) << model.messages.back().text;
  EXPECT_FALSE(model.messages.back().error);
  EXPECT_TRUE(model.first_error.ok());
  // The worker is usable again after a cancel, and the cancel flag was reset.
  model.SetSequence(Figure(2));
  ASSERT_TRUE(StartEncode(model, worker));
  worker.Wait();
  queue.RunAll();
  ASSERT_NE(model.result, nullptr);
  EXPECT_EQ(model.result->frame_count(), 2);
}

// Cancel while the ADMM optimiser runs (the stage that can take 10 s a GoF on a real capture):
// the optimiser polls the flag, so the job ends soon after, as cancelled.
TEST(Worker, CancelDuringTheAdmmStageStopsTheEncode) {
  RunQueue queue;
  Model model;
  Worker worker(&queue);
  SmallSettings(model);
  model.settings.node_layout = EncoderSettings::NodeLayout::kAdmm;
  model.settings.nodes = 8;  // from a dense start of V / 8: many iterations
  model.SetSequence(Figure(8));
  ASSERT_TRUE(StartEncode(model, worker));
  const auto t0 = std::chrono::steady_clock::now();
  while (worker.busy() && worker.progress().stage.load() != int(Stage::kKeyNodes) &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::yield();
  ASSERT_EQ(worker.progress().stage.load(), int(Stage::kKeyNodes)) << "the encode never reached the ADMM stage";
  const auto cancelled_at = std::chrono::steady_clock::now();
  worker.Cancel();
  PollUntilIdle(worker);
  worker.Wait();
  const double latency = std::chrono::duration<double>(std::chrono::steady_clock::now() - cancelled_at).count();
  queue.RunAll();
  EXPECT_EQ(model.result, nullptr);
  ASSERT_FALSE(model.messages.empty());
  EXPECT_NE(model.messages.back().text.find("cancelled"), std::string::npos) << model.messages.back().text;
  EXPECT_LT(latency, 5.0) << "cancel waits for at most one optimiser iteration";
}

// The same on a real capture (dancer, 20k vertices, 600 nodes at the start): cancelled during
// the first solve (which checks the flag between its steps), and later during the removals, the
// encode ends within one solver step or optimiser iteration (about a second here; the 10 s bound
// leaves room for ThreadSanitizer's slowdown).
TEST(Worker, CancelDuringAdmmOnDancerIsPrompt) {
  EDMC_REQUIRE_SHARED_DATA("tvm/dancer");
  RunQueue queue;
  Model model;
  Worker worker(&queue);
  Progress loading;
  Expected<LoadedSequence> seq = LoadSequenceJob(test::SharedData("tvm/dancer"), *ParseFrameRange("0:3"), loading);
  ASSERT_TRUE(seq.ok()) << seq.status().message();
  model.SetSequence(std::make_shared<const LoadedSequence>(std::move(*seq)));
  model.settings.node_layout = EncoderSettings::NodeLayout::kAdmm;
  model.settings.gof_size = 3;
  for (int delay_ms : {300, 1500, 3000}) {
    ASSERT_TRUE(StartEncode(model, worker));
    while (worker.busy() && worker.progress().stage.load() != int(Stage::kKeyNodes))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    const int iteration = worker.progress().iteration.load();
    const auto cancelled_at = std::chrono::steady_clock::now();
    worker.Cancel();
    worker.Wait();
    const double latency = std::chrono::duration<double>(std::chrono::steady_clock::now() - cancelled_at).count();
    queue.RunAll();
    std::printf("[ measured ] cancel %d ms into ADMM (%s) stopped the encode in %.2f s\n", delay_ms,
                iteration < 0 ? "first solve" : ("after iteration " + std::to_string(iteration + 1)).c_str(), latency);
    EXPECT_EQ(model.result, nullptr);
    EXPECT_LT(latency, 10.0);
  }
}

TEST(Worker, ReportsFailuresAndEscapedExceptionsAsMessages) {
  RunQueue queue;
  Model model;
  Worker worker(&queue);
  ASSERT_TRUE(StartOpen(model, worker, "/nonexistent/edmc/sequence", FrameRange{}));
  worker.Wait();
  queue.RunAll();
  EXPECT_EQ(model.sequence, nullptr);
  EXPECT_EQ(model.first_error.code(), ErrorCode::kBadInput);
  EXPECT_NE(model.first_error.message().find("/nonexistent/edmc/sequence"), std::string::npos);

  std::string caught;
  ASSERT_TRUE(worker.Start("throws", [](Progress&, RunQueue&) { throw std::bad_alloc(); },
                           [&caught](std::string what) { caught = what; }));
  worker.Wait();
  EXPECT_FALSE(worker.busy());
  queue.RunAll();
  EXPECT_FALSE(caught.empty());
}

TEST(Worker, DestructionWhileBusyCancelsAndJoins) {
  RunQueue queue;
  Model model;
  SmallSettings(model);
  model.SetSequence(Figure(12));
  {
    Worker worker(&queue);
    ASSERT_TRUE(StartEncode(model, worker));
  }  // must not hang or crash
  queue.RunAll();
  EXPECT_EQ(model.result, nullptr);
}

void RunJob(Worker& w, RunQueue& q) {
  PollUntilIdle(w);
  w.Wait();
  q.RunAll();
}

// The small figure encoded once: run A of the Draco demos.
const studio::Run* EncodeFigure(Model& model, Worker& worker, RunQueue& queue) {
  SmallSettings(model);
  model.SetSequence(Figure(5));
  if (!StartEncode(model, worker)) return nullptr;
  RunJob(worker, queue);
  return model.runs.Find(model.runs.a);
}

// The equal-rate demo: Draco all-intra at the qp whose rate is nearest run A's, shown as B.
TEST(Worker, EqualRateDracoIsTheNearestRateAndBecomesB) {
  RunQueue queue;
  Model model;
  Worker worker(&queue);
  const studio::Run* a = EncodeFigure(model, worker, queue);
  ASSERT_NE(a, nullptr);
  const int a_id = a->id;
  const double target = a->bpvf;
  ASSERT_TRUE(StartEqualRateDraco(model, worker));
  RunJob(worker, queue);
  ASSERT_TRUE(model.comparing()) << (model.messages.empty() ? "" : model.messages.back().text);
  EXPECT_EQ(model.runs.a, a_id);
  const studio::Run* b = model.runs.Find(model.runs.b);
  ASSERT_NE(b, nullptr);
  EXPECT_TRUE(b->intra());
  EXPECT_TRUE(b->evaluated);
  // Nearer the target than Draco one qp bit either side.
  for (int dq : {-1, 1}) {
    EncoderSettings s = b->settings;
    s.iframe.qp += dq;
    if (s.iframe.qp < 1 || s.iframe.qp > 20) continue;
    s.vertex_errors = false;
    Expected<EncodeResult> r = EncodeSequence(model.sequence->frames, s);
    ASSERT_TRUE(r.ok());
    EXPECT_LE(std::abs(b->bpvf - target), std::abs(r->bpvf() - target)) << "qp " << s.iframe.qp;
  }
  EXPECT_FALSE(StartEqualRateDraco(model, worker) && (RunJob(worker, queue), model.runs.runs.size() > 3))
      << "the listed Draco run is reused, not encoded again";
}

// The fair demo: Draco all-intra at the qp whose sequence RMSE is nearest run A's (on a log
// scale), shown as B, the pairing kept for the captions.
TEST(Worker, EqualQualityDracoIsTheNearestRmseAndBecomesB) {
  RunQueue queue;
  Model model;
  Worker worker(&queue);
  const studio::Run* a = EncodeFigure(model, worker, queue);
  ASSERT_TRUE(a && a->evaluated);
  const int a_id = a->id;
  const double target = a->rmse;
  ASSERT_TRUE(StartDracoPair(model, worker, DracoMatch::kQuality));
  RunJob(worker, queue);
  ASSERT_TRUE(model.comparing()) << (model.messages.empty() ? "" : model.messages.back().text);
  EXPECT_EQ(model.runs.a, a_id);
  const studio::Run* b = model.runs.Find(model.runs.b);
  ASSERT_TRUE(b && b->intra() && b->evaluated);
  EXPECT_EQ(model.draco_pair.edmc, a_id);
  EXPECT_EQ(model.draco_pair.draco, b->id);
  EXPECT_EQ(model.draco_pair.match, DracoMatch::kQuality);
  for (int dq : {-1, 1}) {  // nearer the target than Draco one qp bit either side
    Progress progress;
    Expected<DracoProbe> p = ProbeDraco(*model.sequence, b->settings, b->settings.iframe.qp + dq, true,
                                        StudioMetricOptions(), progress);
    ASSERT_TRUE(p.ok());
    EXPECT_LE(std::abs(std::log(b->rmse / target)), std::abs(std::log(p->rmse / target)) + 1e-9) << "qp " << p->qp;
  }
  const DracoPairFigures f = ShownDracoPair(model);
  ASSERT_TRUE(f.shown);
  a = model.runs.Find(a_id);  // the list grew: the old pointer may be gone
  EXPECT_NEAR(f.bits_ratio, b->bpvf / a->bpvf, 1e-12);
  const std::vector<std::vector<std::string>> lines = CaptionLines(model);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[1][0].find("needs " + RatioText(f.bits_ratio) + " the bits for this quality"), std::string::npos) << lines[1][0];
  model.SetPair(a_id, -1);  // another pair shown: the captions no longer claim the pairing
  EXPECT_FALSE(ShownDracoPair(model).shown);
}

// Runs whose GoFs differ are encoded again with fixed GoFs: the new pair shares its structure.
TEST(Worker, FixedGofRerunGivesBothRunsOneStructure) {
  RunQueue queue;
  Model model;
  Worker worker(&queue);
  model.SetSequence(Figure(5));
  model.settings.gof_size = 4;
  model.settings.solver.reg_schedule = {4.0, 1.0};
  model.settings.solver.icp_iterations = 2;
  model.settings.max_drift_over_diag = 1e-6f;  // every P-frame cut: a structure of its own
  model.settings.nodes = 8;
  ASSERT_TRUE(StartEncode(model, worker));
  RunJob(worker, queue);
  model.settings = PaperSettings();
  model.settings.gof_size = 4;
  model.settings.nodes = 16;
  ASSERT_TRUE(StartEncode(model, worker));
  RunJob(worker, queue);
  model.SetCompare(true);
  ASSERT_FALSE(SameStructure(*model.runs.Find(model.runs.a), *model.runs.Find(model.runs.b)));
  ASSERT_TRUE(StartFixedRerun(model, worker));
  RunJob(worker, queue);
  ASSERT_EQ(model.runs.runs.size(), 4u);
  const studio::Run* a = model.runs.Find(model.runs.a);
  const studio::Run* b = model.runs.Find(model.runs.b);
  ASSERT_TRUE(a && b && model.comparing());
  EXPECT_TRUE(SameStructure(*a, *b));
  EXPECT_TRUE(FixedGofs(a->settings) && FixedGofs(b->settings));
  EXPECT_EQ(GofStructureText(*a), "4+1");
}

}  // namespace
}  // namespace edmc::studio
