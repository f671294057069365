// The ETA against the truth on a real capture, as a trace to read (not a timed test: it asserts
// nothing about speed). Disabled by default; run by hand, with ../shared/data present:
//   build/tests/test_eta_trace --gtest_also_run_disabled_tests
// Each job (an encode of tvm/dancer, three in a row: the first with the built-in rates, then
// with the rates learnt) prints, at every 10 % of its time, what the ETA said and what was
// left, and the worst ratio after the first 20 %. docs/studio.md "Progress and ETA" quotes it.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "app/studio/controller.h"
#include "app/studio/jobs.h"
#include "app/studio/model.h"
#include "app/studio/worker.h"
#include "tests/support/test_data.h"

namespace edmc::studio {
namespace {

TEST(EtaTrace, DISABLED_EncodesOfDancer) {
  const std::string input = test::SharedData("tvm/dancer");
  Progress progress;
  Expected<LoadedSequence> seq = LoadSequenceJob(input, FrameRange{}, progress);
  if (!seq.ok()) GTEST_SKIP() << "no " << input;
  RunQueue queue;
  Model model;
  Worker worker(&queue);
  model.SetSequence(std::make_shared<const LoadedSequence>(std::move(*seq)));
  for (int job = 0; job < 3; ++job) {
    using Clock = std::chrono::steady_clock;
    ASSERT_TRUE(StartEncode(model, worker));
    const auto t0 = Clock::now();
    std::vector<std::pair<double, double>> said;  // (elapsed, remaining said)
    int last_stage = -1, last_pass = -1;
    while (worker.busy()) {
      worker.Poll();
      said.push_back({std::chrono::duration<double>(Clock::now() - t0).count(), worker.remaining()});
      const int stage = worker.progress().stage.load(), pass = worker.progress().iteration.load();
      if (stage != last_stage || (stage == int(Stage::kEvaluating) && pass != last_pass))
        std::printf("job %d  %5.1f s: stage %d pass %d (%d of %d), said %.1f s left\n", job + 1, said.back().first, stage, pass,
                    worker.progress().done.load(), worker.progress().total.load(), said.back().second);
      last_stage = stage, last_pass = pass;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    worker.Wait();
    worker.Poll();
    queue.RunAll();
    const double total = std::chrono::duration<double>(Clock::now() - t0).count();
    double worst = 1;
    int next = 1;
    for (const auto& [t, left] : said) {
      const double truth = total - t;
      if (left < 0 || truth < 0.5) continue;
      if (t >= 0.2 * total) worst = std::max(worst, std::max(left / truth, truth / left));
      if (t >= 0.1 * next * total) {
        std::printf("job %d  at %5.1f s: said %5.1f s left, %5.1f s were\n", job + 1, t, left, truth);
        next = int(t / (0.1 * total)) + 1;
      }
    }
    std::printf("job %d: %.1f s in all; after the first 20 %%, worst ratio %.2fx\n", job + 1, total, worst);
    const PartRates& r = worker.eta().rates();
    std::printf("job %d: rates learnt (s per frame per 1000 vertices):", job + 1);
    for (int i = 0; i < kJobPartCount; ++i) std::printf(" %s %.4f", JobPartName(JobPart(i)), r[size_t(i)]);
    std::printf("\n");
  }
}

}  // namespace
}  // namespace edmc::studio
