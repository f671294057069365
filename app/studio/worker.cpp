#include "app/studio/worker.h"

#include <exception>
#include <utility>

namespace edmc::studio {

Worker::~Worker() {
  Cancel();
  Wait();
}

bool Worker::Start(std::string label, Job job, std::function<void(std::string)> on_exception) {
  if (busy_.load()) return false;
  Wait();  // the previous thread has finished its work; reap it before reusing the Progress
  label_ = std::move(label);
  progress_.cancel.store(false);
  progress_.Set(Stage::kIdle, 0, 0);
  SetStep(0, 0);
  started_ = std::chrono::steady_clock::now();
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
    busy_.store(false);  // after the posts, so "not busy" implies the results are queued
  });
  return true;
}

void Worker::Cancel() { progress_.cancel.store(true); }

void Worker::Wait() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace edmc::studio
