#include "app/studio/eta.h"

#include <algorithm>
#include <cmath>

namespace edmc::studio {

const char* JobPartName(JobPart p) {
  switch (p) {
    case JobPart::kLoad: return "loading";
    case JobPart::kCode: return "coding";
    case JobPart::kCodeIntra: return "coding (Draco)";
    case JobPart::kDecode: return "decoding";
    case JobPart::kMeasure: return "METRO";
    case JobPart::kHeatmaps: return "heatmaps";
  }
  return "?";
}

PartRates DefaultPartRates() {
  // Seconds per frame per 1000 vertices (see eta.h for the measurement).
  return {0.0015, 0.04, 0.0025, 0.001, 0.04, 0.0075};
}

JobPlan JobPlan::Of(std::vector<JobPart> parts, int n) {
  JobPlan p;
  p.steps.assign(size_t(std::max(1, n)), parts);
  return p;
}

void EtaModel::Start(const JobPlan& plan, double now) {
  plan_ = plan;
  active_ = true;
  start_ = part_start_ = now;
  step_ = 0;
  part_ = -1;
  done_ = total_ = 0;
  saw_key_nodes_ = false;
  finished_.clear();
}

const std::vector<JobPart>& EtaModel::Parts(int step) const {
  static const std::vector<JobPart> none;
  return step >= 0 && step < int(plan_.steps.size()) ? plan_.steps[size_t(step)] : none;
}

int EtaModel::PartIndex(Stage stage, int pass) const {
  JobPart want;
  switch (stage) {
    case Stage::kLoading: want = JobPart::kLoad; break;
    case Stage::kIFrame:
    case Stage::kPFrame:
    case Stage::kKeyNodes:
    case Stage::kEntropy: want = JobPart::kCode; break;
    case Stage::kDecoding: want = JobPart::kDecode; break;
    case Stage::kEvaluating: want = pass == 1 ? JobPart::kHeatmaps : JobPart::kMeasure; break;
    default: return -1;
  }
  const std::vector<JobPart>& parts = Parts(step_);
  for (size_t i = 0; i < parts.size(); ++i)
    if (parts[i] == want || (want == JobPart::kCode && parts[i] == JobPart::kCodeIntra)) return int(i);
  return -1;
}

void EtaModel::Observe(Stage stage, int pass, int done, int total, int step, double now) {
  if (!active_ || plan_.empty()) return;
  if (step > step_) {  // a new step starts over at its first part
    if (part_ >= 0) finished_.push_back({Parts(step_)[size_t(part_)], now - part_start_, total_ > 0 ? total_ : plan_.frames});
    step_ = step;
    part_ = -1;
    part_start_ = now;
  }
  if (stage == Stage::kKeyNodes) saw_key_nodes_ = true;
  const int index = PartIndex(stage, pass);
  if (index < 0) return;
  // Parts only move forward within a step (a stage seen again late, as kDone's, is ignored).
  if (index > part_) {
    if (part_ >= 0) finished_.push_back({Parts(step_)[size_t(part_)], now - part_start_, total_ > 0 ? total_ : plan_.frames});
    part_ = index;
    part_start_ = now;
  }
  if (index == part_) {
    done_ = done;
    total_ = total;
    if (plan_.frames <= 0 && total > 0) plan_.frames = total;
  }
}

void EtaModel::Finish(double now) {
  if (!active_) return;
  if (part_ >= 0 && part_ < int(Parts(step_).size()))
    finished_.push_back({Parts(step_)[size_t(part_)], now - part_start_, total_ > 0 ? total_ : plan_.frames});
  active_ = false;
  // Learn: half the old rate, half what this job took (a noisy shared machine: no more weight).
  for (const Done& d : finished_) {
    const double work = double(std::max(1, d.frames)) * std::max(0.1, plan_.kvertices);
    if (d.seconds <= 0) continue;
    double& r = rates_[size_t(d.part)];
    r = 0.5 * r + 0.5 * d.seconds / work;
  }
}

// The model's seconds for `frames` frames of a part (0: the plan's count).
double EtaModel::PartSeconds(JobPart part, int frames) const {
  if (frames <= 0) frames = plan_.frames > 0 ? plan_.frames : std::max(1, total_);
  return double(frames) * std::max(0.1, plan_.kvertices) * rates_[size_t(part)];
}

double EtaModel::Remaining(double now) const {
  if (!active_ || plan_.empty()) return -1;
  if (now - start_ < 0.5) return -1;
  // This machine's pace against the model (its load varies 4x with other jobs): from what
  // finished in this job, else from the part running once a frame of it is done. Coding with
  // the ADMM optimiser is slow by itself, not by the machine: it says nothing of the others.
  // Coding's own cost varies with the settings (RD edits, refinement, patches: 3.5x the model
  // on dancer with the defaults of issue 16), not only with the machine: a coding part counts
  // with the square root of its ratio (an ETA of 21 s said where 10 s were left came from
  // taking coding's 3.6x for the machine's; METRO ran at 1.8x).
  const std::vector<JobPart>& parts = Parts(step_);
  auto counted = [](JobPart p, double took, double model) {
    return p == JobPart::kCode && model > 0 ? model * std::sqrt(took / model) : took;
  };
  double took = 0, model = 0;
  for (const Done& d : finished_) {
    const double m = PartSeconds(d.part, d.frames);
    if (d.part == JobPart::kCode && saw_key_nodes_) continue;  // the optimiser's own pace
    took += counted(d.part, d.seconds, m), model += m;
  }
  if (model <= 0 && part_ >= 0 && done_ > 0 && !saw_key_nodes_) {
    model = PartSeconds(parts[size_t(part_)], done_);
    took = counted(parts[size_t(part_)], now - part_start_, model);
  }
  const double pace = model > 0 && took > 0.2 ? std::clamp(took / model, 0.25, 4.0) : 1.0;
  double left = 0;
  if (part_ >= 0) {
    const double in_part = now - part_start_;
    // The part running: its own pace once a frame is done, else the model's.
    left += done_ > 0 && in_part > 0.2 ? in_part / double(done_) * double(std::max(0, total_ - done_))
                                       : std::max(0.0, pace * PartSeconds(parts[size_t(part_)], total_) - in_part);
  }
  for (size_t i = size_t(std::max(0, part_ + 1)); i < parts.size(); ++i) left += pace * PartSeconds(parts[i], 0);
  for (size_t s = size_t(step_) + 1; s < plan_.steps.size(); ++s)
    for (JobPart p : plan_.steps[s]) left += pace * PartSeconds(p, 0);
  return left;
}

float EtaModel::Fraction(double now) const {
  const double left = Remaining(now), elapsed = now - start_;
  if (left >= 0 && elapsed + left > 0) return float(std::clamp(elapsed / (elapsed + left), 0.0, 1.0));
  if (plan_.empty()) return 0;
  size_t all = 0, before = 0;
  for (size_t s = 0; s < plan_.steps.size(); ++s) {
    if (int(s) < step_) before += plan_.steps[s].size();
    all += plan_.steps[s].size();
  }
  const float within = total_ > 0 ? float(done_) / float(total_) : 0.0f;
  return std::clamp((float(before) + float(std::max(0, part_)) + within) / float(std::max<size_t>(1, all)), 0.0f, 1.0f);
}

}  // namespace edmc::studio
