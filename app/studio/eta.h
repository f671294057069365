// The time a background job has left, over every stage it will still go through: coding the
// frames, decoding the stream again, METRO, the per-vertex heatmaps (measuring took 6 of a 9 s
// dancer encode, so an estimate from the coding stage alone says "1 s left" with 7 to go). A job
// says up front what it will do (JobPlan); the UI thread polls the codec's Progress and feeds
// what it sees here; each stage's cost per frame and 1000 vertices is learnt from the jobs that
// finished, starting from costs measured on dancer. No GL, no ImGui, no clock of its own.
#pragma once

#include <array>
#include <vector>

#include "codec/core/progress.h"

namespace edmc::studio {

enum class JobPart : int { kLoad = 0, kCode, kCodeIntra, kDecode, kMeasure, kHeatmaps };
inline constexpr int kJobPartCount = 6;
const char* JobPartName(JobPart p);  // "loading", "coding", "coding (Draco)", "decoding", "METRO", "heatmaps"

// The steps of a job (Worker::SetStep: sweep points, the streams of a comparison, the rate
// probes of an equal-rate search), each a list of parts in order.
struct JobPlan {
  std::vector<std::vector<JobPart>> steps;
  int frames = 0;         // frames each part goes through (0: not known yet)
  double kvertices = 20;  // thousands of vertices per frame
  bool empty() const { return steps.empty(); }
  // `parts` once, or `n` times.
  static JobPlan Of(std::vector<JobPart> parts, int n = 1);
};

// What a part costs: seconds per frame per 1000 vertices.
using PartRates = std::array<double, kJobPartCount>;
// Measured on tvm/dancer (20k vertices, GoF 10, 150 nodes, qp 11, the default RD edits, 2 cores
// shared with other jobs at load 12): coding 0.85 s a frame, Draco all-intra 0.05, decoding
// 0.02, METRO 0.85, heatmaps 0.16 (test_eta_trace).
PartRates DefaultPartRates();

class EtaModel {
 public:
  // A job starts at `now` (seconds, any origin) with `plan` (an empty plan: no estimate).
  void Start(const JobPlan& plan, double now);
  // What the job reports now: its stage (pass: Progress::iteration during kEvaluating, 1 for
  // the heatmaps), frame `done` of `total`, and which step of the plan runs.
  void Observe(Stage stage, int pass, int done, int total, int step, double now);
  // The job ended: the parts it went through teach the rates.
  void Finish(double now);
  // Seconds left, -1 while nothing is known (no plan, or too early to tell).
  double Remaining(double now) const;
  // Share done by time, 0..1 (elapsed / (elapsed + remaining)); by parts when unknown.
  float Fraction(double now) const;
  bool active() const { return active_; }
  const PartRates& rates() const { return rates_; }
  void set_rates(const PartRates& r) { rates_ = r; }

 private:
  // The part a stage belongs to in the running step (kCode matches kCodeIntra too).
  int PartIndex(Stage stage, int pass) const;
  const std::vector<JobPart>& Parts(int step) const;
  double PartSeconds(JobPart part, int frames) const;

  PartRates rates_ = DefaultPartRates();
  JobPlan plan_;
  bool active_ = false;
  double start_ = 0;
  int step_ = 0, part_ = -1;  // the part running (index into plan_.parts), -1 before the first
  double part_start_ = 0;
  int done_ = 0, total_ = 0;
  bool saw_key_nodes_ = false;  // the ADMM optimiser ran: coding's pace is not the machine's
  // Parts finished in this job: what, seconds, frames (to learn from and to scale by).
  struct Done {
    JobPart part;
    double seconds;
    int frames;
  };
  std::vector<Done> finished_;
};

}  // namespace edmc::studio
