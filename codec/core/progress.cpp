#include "codec/core/progress.h"

namespace edmc {

const char* StageName(Stage stage) {
  switch (stage) {
    case Stage::kIdle: return "idle";
    case Stage::kLoading: return "loading";
    case Stage::kIFrame: return "I-frame";
    case Stage::kPFrame: return "P-frame";
    case Stage::kEntropy: return "entropy coding";
    case Stage::kDecoding: return "decoding";
    case Stage::kEvaluating: return "evaluating";
    case Stage::kDone: return "done";
    case Stage::kKeyNodes: return "optimising key nodes";
  }
  return "?";
}

}  // namespace edmc
