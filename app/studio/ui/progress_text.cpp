#include "app/studio/ui/progress_text.h"

#include <algorithm>
#include <cstdio>

namespace edmc::studio {

namespace {
const char* StageLabel(Stage s) {
  switch (s) {
    case Stage::kLoading: return "Loading frame";
    case Stage::kIFrame: return "I-frame";
    case Stage::kPFrame: return "P-frame";
    case Stage::kEntropy: return "Entropy coding";
    case Stage::kDecoding: return "Decoding frame";
    case Stage::kEvaluating: return "Measuring frame";
    case Stage::kIdle: return "Starting";
    case Stage::kDone: return "Finishing";
  }
  return StageName(s);
}
}  // namespace

std::string ProgressText(const Progress& p) {
  const Stage s = Stage(p.stage.load());
  const int done = p.done.load(), total = p.total.load();
  const bool per_frame = s != Stage::kEntropy && s != Stage::kIdle && s != Stage::kDone;
  if (!per_frame || total <= 0) return StageLabel(s);
  // snprintf rather than string concatenation: GCC 12 warns falsely (-Wrestrict) on the latter.
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s %d of %d", StageLabel(s), std::min(done + 1, total), total);
  return buf;
}

float ProgressFraction(const Progress& p) {
  const int total = p.total.load();
  return total > 0 ? std::clamp(float(p.done.load()) / float(total), 0.0f, 1.0f) : 0.0f;
}

}  // namespace edmc::studio
