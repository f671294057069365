// Shows a Progress on stderr from a polling thread while the work runs on the calling thread.
#pragma once

#include <atomic>
#include <thread>

#include "codec/core/progress.h"

namespace edmc::cli {

class ProgressPrinter {
 public:
  // quiet: prints nothing (the thread is not started).
  ProgressPrinter(const char* label, Progress* progress, bool quiet);
  ~ProgressPrinter();  // stops and clears the line
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

 private:
  void Loop();
  const char* label_;
  Progress* progress_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace edmc::cli
