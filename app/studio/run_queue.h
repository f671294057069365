// The main-thread run queue (Tracy's pattern): worker threads post closures, the UI thread runs
// them at the start of a frame, so results reach the Model on the thread that owns it.
#pragma once

#include <cstddef>
#include <functional>
#include <mutex>
#include <vector>

namespace edmc::studio {

class RunQueue {
 public:
  using Task = std::function<void()>;

  // Any thread. Calls the wake function afterwards (a sleeping UI loop wakes up for the result).
  void Post(Task task);
  // Any thread: calls the wake function without a task (the worker, once a job has ended).
  void Wake();
  // Called from the posting thread after each Post (any thread may set or clear it).
  void SetWake(std::function<void()> wake);
  // UI thread: runs the tasks posted so far, oldest first (tasks posted while running wait for
  // the next call). Returns how many ran.
  size_t RunAll();
  size_t pending() const;

 private:
  mutable std::mutex mutex_;
  std::vector<Task> tasks_;
  std::function<void()> wake_;
};

}  // namespace edmc::studio
