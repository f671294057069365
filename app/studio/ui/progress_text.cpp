#include "app/studio/ui/progress_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/ui/format.h"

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
    case Stage::kKeyNodes: return "Optimising key nodes";
  }
  return StageName(s);
}
}  // namespace

std::string ProgressText(const Progress& p) {
  const Stage s = Stage(p.stage.load());
  const int done = p.done.load(), total = p.total.load();
  if (s == Stage::kKeyNodes) {  // the ADMM stage (done = the GoF's first frame): iteration, nodes left, cost
    char buf[160];
    const int it = p.iteration.load();
    if (it < 0)
      std::snprintf(buf, sizeof buf, "ADMM nodes, GoF at frame %d: first fit of %d nodes", done, p.nodes.load());
    else
      std::snprintf(buf, sizeof buf, "ADMM nodes, GoF at frame %d: iteration %d, %d nodes left, RMS %s", done,
                    it + 1, p.nodes.load(), FormatValue(p.cost.load()).c_str());
    return buf;
  }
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

namespace edmc::studio {

float JobFraction(Stage s, int done, int total, int step, int steps, bool encodes) {
  const float within = total > 0 ? std::clamp(float(done) / float(total), 0.0f, 1.0f) : 0.0f;
  // [start, end) of each stage in the job; measured on CesiumMan and dancer, coding the frames
  // takes ~85 % of an encode, METRO ~10 %.
  float a = 0, b = 1;
  switch (s) {
    case Stage::kIFrame:
    case Stage::kKeyNodes:
    case Stage::kPFrame: a = 0, b = 0.85f; break;
    case Stage::kEntropy: a = 0.85f, b = 0.86f; break;
    case Stage::kDecoding: a = encodes ? 0.86f : 0.0f, b = encodes ? 0.90f : 0.4f; break;
    case Stage::kEvaluating: a = encodes ? 0.90f : 0.4f, b = 1; break;
    case Stage::kDone: a = b = 1; break;
    case Stage::kIdle: a = b = 0; break;
    case Stage::kLoading: break;
  }
  const float job = a + (b - a) * within;
  return steps > 0 ? std::clamp((float(step) + job) / float(steps), 0.0f, 1.0f) : job;
}

float JobFraction(const Worker& w) {
  const Progress& p = w.progress();
  const std::string& l = w.label();
  const bool encodes = l == "Encoding" || l == "RD sweep" || l == "Draco reference";
  return JobFraction(Stage(p.stage.load()), p.done.load(), p.total.load(), w.step(), w.steps(), encodes);
}

double EtaSeconds(double elapsed, float fraction) {
  if (!(fraction >= 0.03f) || elapsed < 0.5 || fraction >= 1) return -1;
  return elapsed * (1 - fraction) / fraction;
}

namespace {
std::string Rounded(double s) {
  char buf[32];
  if (s < 10) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 120) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else std::snprintf(buf, sizeof buf, "%d min %02d s", int(s) / 60, int(s) % 60);
  return buf;
}
}  // namespace

std::string JobProgressText(const Worker& w) {
  std::string text = ProgressText(w.progress());
  if (w.steps() > 0) text += " (point " + std::to_string(std::min(w.step() + 1, w.steps())) + " of " + std::to_string(w.steps()) + ")";
  const double elapsed = w.elapsed(), eta = EtaSeconds(elapsed, JobFraction(w));
  text += "  |  " + Rounded(elapsed);
  if (eta >= 0) text += ", about " + Rounded(eta) + " left";
  return text;
}

}  // namespace edmc::studio
