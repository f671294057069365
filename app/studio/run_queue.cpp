#include "app/studio/run_queue.h"

#include <utility>

namespace edmc::studio {

void RunQueue::Post(Task task) {
  std::function<void()> wake;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    tasks_.push_back(std::move(task));
    wake = wake_;
  }
  if (wake) wake();
}

void RunQueue::Wake() {
  std::function<void()> wake;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    wake = wake_;
  }
  if (wake) wake();
}

void RunQueue::SetWake(std::function<void()> wake) {
  std::lock_guard<std::mutex> lock(mutex_);
  wake_ = std::move(wake);
}

size_t RunQueue::RunAll() {
  std::vector<Task> batch;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    batch.swap(tasks_);
  }
  // Run outside the lock: a task may post again, and the worker must never wait on the UI.
  for (Task& task : batch) task();
  return batch.size();
}

size_t RunQueue::pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return tasks_.size();
}

}  // namespace edmc::studio
