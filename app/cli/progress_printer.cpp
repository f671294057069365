#include "app/cli/progress_printer.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>

namespace edmc::cli {

ProgressPrinter::ProgressPrinter(const char* label, Progress* progress, bool quiet)
    : label_(label), progress_(progress) {
  if (!quiet) thread_ = std::thread([this] { Loop(); });
}

ProgressPrinter::~ProgressPrinter() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void ProgressPrinter::Loop() {
  // On a terminal the line is redrawn in place; in a log, one line per change.
  const bool tty = isatty(STDERR_FILENO);
  int last_stage = -1, last_done = -1;
  while (!stop_) {
    int stage = progress_->stage.load(), done = progress_->done.load(), total = progress_->total.load();
    if (stage != last_stage || done != last_done) {
      if (stage != int(Stage::kIdle) && stage != int(Stage::kDone))
        std::fprintf(stderr, tty ? "\r\033[K%s: %s %d/%d" : "%s: %s %d/%d\n", label_, StageName(Stage(stage)),
                     done + 1 > total ? total : done + 1, total);
      last_stage = stage;
      last_done = done;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (tty) std::fputs("\r\033[K", stderr);
}

}  // namespace edmc::cli
