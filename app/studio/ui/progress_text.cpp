#include "app/studio/ui/progress_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/coding_result.h"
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
    case Stage::kEvaluating: return "METRO, frame";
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
  const char* label = s == Stage::kEvaluating && p.iteration.load() == kHeatmapPass ? "Heatmaps, frame" : StageLabel(s);
  // snprintf rather than string concatenation: GCC 12 warns falsely (-Wrestrict) on the latter.
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s %d of %d", label, std::min(done + 1, total), total);
  return buf;
}

float ProgressFraction(const Progress& p) {
  const int total = p.total.load();
  return total > 0 ? std::clamp(float(p.done.load()) / float(total), 0.0f, 1.0f) : 0.0f;
}

}  // namespace edmc::studio

namespace edmc::studio {

float JobFraction(const Worker& w) { return w.fraction(); }

namespace {
std::string Rounded(double s) {
  char buf[32];
  if (s < 10) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 120) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else std::snprintf(buf, sizeof buf, "%d min %02d s", int(s) / 60, int(s) % 60);
  return buf;
}
}  // namespace

std::string JobStageText(const Worker& w) {
  const std::string stage = ProgressText(w.progress());
  const std::string& label = w.label();
  // "Loading frame 3 of 10", not "Loading: Loading frame 3 of 10".
  const bool says_it = stage.compare(0, label.find(' '), label, 0, label.find(' ')) == 0;
  std::string text = says_it ? stage : label + ": " + stage;
  if (w.steps() > 1) text += " (" + std::to_string(std::min(w.step() + 1, w.steps())) + " of " + std::to_string(w.steps()) + ")";
  return text;
}

std::string JobProgressText(const Worker& w) {
  std::string text = JobStageText(w) + "  |  " + Rounded(w.elapsed());
  if (const double eta = w.remaining(); eta >= 0) text += ", about " + Rounded(eta) + " left";
  return text;
}

std::vector<std::string> JobProgressTexts(const Worker& w) {
  const double eta = w.remaining();
  const std::string left = eta >= 0 ? "about " + Rounded(eta) + " left" : Rounded(w.elapsed());
  const std::string stage = ProgressText(w.progress());
  char percent[16];
  std::snprintf(percent, sizeof percent, "%.0f %%", 100 * w.fraction());
  return {JobProgressText(w), stage + "  |  " + left, left, percent};
}

std::string RoundedSeconds(double s) { return Rounded(s); }

}  // namespace edmc::studio
