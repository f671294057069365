#include "app/studio/worker.h"

#include <exception>
#include <utility>

namespace edmc::studio {

Worker::~Worker() {
  Cancel();
  Wait();
}

double Worker::Now() const {
  static const auto origin = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - origin).count();
}

double Worker::elapsed() const {
  const double end = ended_.load();
  return (end >= 0 && !busy_.load() ? end : Now()) - started_at_;
}

void Worker::Poll() {
  const Progress& p = progress_;
  if (busy_.load()) {
    eta_.Observe(Stage(p.stage.load()), p.iteration.load(), p.done.load(), p.total.load(), step_.load(), Now());
  } else if (eta_.active()) {
    eta_.Finish(ended_.load() >= 0 ? ended_.load() : Now());
  }
}

bool Worker::Start(std::string label, Job job, std::function<void(std::string)> on_exception, JobPlan plan) {
  if (busy_.load()) return false;
  Wait();  // the previous thread has finished its work; reap it before reusing the Progress
  label_ = std::move(label);
  progress_.cancel.store(false);
  progress_.Set(Stage::kIdle, 0, 0);
  SetStep(0, 0);
  started_at_ = Now();
  ended_.store(-1);
  if (eta_.active()) eta_.Finish(Now());  // a job the UI never polled to its end
  eta_.Start(plan, Now());
  busy_.store(true);
  thread_ = std::thread([this, job = std::move(job), on_exception = std::move(on_exception)] {
    try {
      job(progress_, *queue_);
    } catch (const std::exception& e) {
      // The codec reports errors as values; what still escapes is an exhausted resource
      // (std::bad_alloc from Draco or Eigen). Show it instead of terminating the studio.
      if (on_exception) queue_->Post([on_exception, what = std::string(e.what())] { on_exception(what); });
    }
    progress_.Set(Stage::kDone, progress_.done.load(), progress_.total.load());
    ended_.store(Now());
    busy_.store(false);  // after the posts, so "not busy" implies the results are queued
    // Wakes a sleeping window once more: the frame its last post woke may have seen the job
    // still busy, and an idle window would then sleep with the progress bar on screen.
    queue_->Wake();
  });
  return true;
}

void Worker::Cancel() { progress_.cancel.store(true); }

void Worker::Wait() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace edmc::studio
