// The run list: every finished encode, sweep point and opened stream of the open sequence, with
// its settings and figures, so runs can be compared instead of written down. Two of them form
// the A/B pair the views compare. Plain data, no GL; the Model owns one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/studio/coding_result.h"

namespace edmc::studio {

enum class RunOrigin : int { kEncode = 0, kSweep = 1, kStream = 2 };
const char* RunOriginName(RunOrigin o);  // "encode", "sweep", "stream"

struct Run {
  int id = 0;                // 1, 2, ... in the order they finished; never reused
  std::string name;          // from its settings: "GoF 10, 150 nodes, qp 11" or "Draco, qp 11"
  RunOrigin origin = RunOrigin::kEncode;
  EncoderSettings settings;  // for a stream: what its header says
  bool evaluated = false;    // RMSE and Hausdorff known (a source to compare with)
  double bpvf = 0, rmse = 0, rmse_over_diag = 0, hausdorff = 0, hausdorff_over_diag = 0;
  double encode_seconds = -1, decode_seconds = -1;  // -1: not known
  double job_seconds = -1;   // the whole job: coding, decoding, measuring (-1: not known)
  int frames = 0;
  // The GoF structure: 1 per I-frame, 0 per P-frame, in frame order (kept when the
  // reconstruction is dropped). The I/P decision can change it between runs, and with it the
  // rate and the error, more than the setting that was changed.
  std::vector<uint8_t> intra_frames;
  int iframes() const;
  int pframes() const { return int(intra_frames.size()) - iframes(); }
  bool kept = false;  // kept runs survive "Clear unkept" and keep their reconstruction
  // The reconstruction (for the views); null once dropped to bound memory (the figures stay).
  std::shared_ptr<const CodingResult> result;

  bool intra() const { return settings.intra_only; }
};

struct RunList {
  std::vector<Run> runs;  // oldest first
  int next_id = 1;
  int a = -1, b = -1;     // ids of the A/B pair (-1: none)

  Run* Find(int id);
  const Run* Find(int id) const;
};

// Adds a finished result as a run and returns its id.
int AddRun(RunList& list, std::shared_ptr<const CodingResult> result, RunOrigin origin);
// Removes a run (false if there is no such id); an A or B that goes is unset.
bool DiscardRun(RunList& list, int id);
// Removes every run that is not kept and not A or B; returns how many went.
int ClearUnkept(RunList& list);
// Drops the reconstruction of old runs (not kept, not A or B, not among the `recent` newest),
// so a long tuning session does not hold every encode in memory. Their figures stay listed.
void DropOldReconstructions(RunList& list, size_t recent);

// "6 I, 4 P".
std::string FrameTypesText(const Run& run);
// The GoF lengths, "10" for one GoF of 10, "3+2+5" for three.
std::string GofStructureText(const Run& run);
// Both runs cut their GoFs at the same frames.
bool SameStructure(const Run& a, const Run& b);
// What differs between two GoF structures, exactly: the I/P counts ("A has 6 I, 4 P, B 4 I,
// 6 P"), or with the same counts where the I-frames sit ("both 2 I, 8 P, I-frames at 0, 6 in A
// and 0, 4 in B"); empty when they are the same.
std::string StructureDifference(const Run& a, const Run& b);

// A deformation run with a fixed residual step: a point of a residual curve of the RD plot.
bool ResidualStepRun(const Run& run);
// "150" for a key-node run, "5e-4" for a fixed-step residual run, "qp 11" for a Draco one: the
// point labels of the RD plot.
std::string RunPointLabel(const Run& run);
// Runs of one curve on the RD plot share everything but their free axis: the key-node count
// (node-count curves), the residual step (residual curves, ResidualStepRun) or qp (Draco runs);
// returns that key.
std::string RunSeriesKey(const Run& run);

// The list as CSV, one row per run (header first): id, name, origin, intra, gof, nodes, qp,
// level, rt, binding_q, layout (uniform|simplify|admm), lambda, key_frame (middle|farthest),
// residual (off|auto|step), residual_step (over the diagonal), max_error (over the diagonal),
// max_drift, frames, bpvf, rmse, rmse_over_diag, hausdorff, hausdorff_over_diag, encode_s,
// decode_s, kept, iframes, pframes, gof_lengths ("3+2+5"), mode_decision, job_s. Unknown or
// not applicable figures are empty cells.
std::string RunsCsv(const RunList& list);

}  // namespace edmc::studio
