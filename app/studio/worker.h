// One background job at a time (load, encode, RD sweep) on a std::thread. Progress and cancel go
// through codec's Progress atomics, which the UI polls every frame; results go back through the
// RunQueue as closures. Start, Cancel, Wait and label are for the UI thread only.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include "app/studio/eta.h"
#include "app/studio/run_queue.h"
#include "codec/core/progress.h"

namespace edmc::studio {

class Worker {
 public:
  // The job runs on the worker thread. It must only read data nobody else writes (copies or
  // shared_ptr<const>), report through `progress`, and hand results over with queue.Post.
  using Job = std::function<void(Progress& progress, RunQueue& queue)>;

  explicit Worker(RunQueue* queue) : queue_(queue) {}
  ~Worker();  // cancels a running job and waits for it
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  // Starts `job` unless one is running (then returns false and nothing happens). An exception
  // escaping the job is posted as `on_exception(what)`.
  // `plan` says which stages the job goes through, for its ETA (eta.h).
  bool Start(std::string label, Job job, std::function<void(std::string)> on_exception = {}, JobPlan plan = {});
  // Asks the running job to stop (it ends at its next check, reporting kCancelled).
  void Cancel();
  // Blocks until the current job, if any, has finished (its posts are then in the queue).
  void Wait();
  bool busy() const { return busy_.load(); }
  const std::string& label() const { return label_; }
  const Progress& progress() const { return progress_; }
  // A job made of several encodes (the sweep) says which one runs: step i of n (any thread).
  void SetStep(int i, int n) {
    steps_.store(n);
    step_.store(i);
  }
  int step() const { return step_.load(); }
  int steps() const { return steps_.load(); }
  // Seconds since the current (or last) job started; for a finished job, its whole time.
  double elapsed() const;
  // UI thread, once a frame: feeds the job's progress to the ETA model (and, once it ended,
  // lets the model learn from it).
  void Poll();
  // Seconds the running job has left by the ETA model, -1 while unknown; its share done.
  double remaining() const { return eta_.Remaining(Now()); }
  float fraction() const { return eta_.Fraction(Now()); }
  const EtaModel& eta() const { return eta_; }

 private:
  RunQueue* queue_;
  Progress progress_;
  std::atomic<bool> busy_{false};
  std::atomic<int> step_{0}, steps_{0};
  double started_at_ = 0;          // Now() when the current (or last) job started
  std::atomic<double> ended_{-1};  // Now() when the last job ended (-1 while one runs)
  std::string label_;
  EtaModel eta_;
  double Now() const;
  std::thread thread_;
};

}  // namespace edmc::studio
