// Progress and cancel shared between a worker thread (writes) and a UI or CLI (reads), as a few
// atomics, so no lock is needed and the reader may poll every frame.
#pragma once

#include <atomic>

namespace edmc {

enum class Stage : int { kIdle = 0, kLoading, kIFrame, kPFrame, kEntropy, kDecoding, kEvaluating, kDone, kKeyNodes };

const char* StageName(Stage stage);

struct Progress {
  std::atomic<int> stage{int(Stage::kIdle)};
  std::atomic<int> done{0};    // frames finished in this stage
  std::atomic<int> total{0};   // frames in this stage
  std::atomic<bool> cancel{false};

  void Set(Stage s, int d, int t) {
    stage.store(int(s));
    total.store(t);
    done.store(d);
  }
  bool cancelled() const { return cancel.load(std::memory_order_relaxed); }

  // kKeyNodes: the optimiser's iteration, the nodes left and its current data RMS (scene units).
  std::atomic<int> iteration{0}, nodes{0};
  std::atomic<double> cost{0};
  void SetDetail(int it, int n, double c) {
    iteration.store(it);
    nodes.store(n);
    cost.store(c);
  }
};

// Null-safe helpers so a codec function can take `Progress*` that may be null.
inline void Report(Progress* p, Stage s, int done, int total) {
  if (p) p->Set(s, done, total);
}
inline bool IsCancelled(const Progress* p) { return p && p->cancelled(); }

}  // namespace edmc
