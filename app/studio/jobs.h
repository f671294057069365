// The studio's background work as plain functions: each runs on any thread, reads only its
// arguments, reports through Progress and honours its cancel flag. The Worker runs them; tests
// call them directly. Every error names the input at fault.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/studio/coding_result.h"
#include "app/studio/model.h"
#include "codec/metrics/metro.h"
#include "codec/core/progress.h"
#include "codec/io/sequence.h"
#include "codec/settings.h"

namespace edmc::studio {

// True for a path that names a .edm stream (by extension, case-insensitive).
bool IsStreamPath(const std::string& path);

// A LoadedSequence from frames in memory (box, diagonal and vertex count filled in).
LoadedSequence MakeLoadedSequence(std::vector<Mesh> frames, std::string input, std::string name);

// Reads every frame (stage kLoading, frame i of F). kBadInput naming the frame file at fault.
Expected<LoadedSequence> LoadSequenceJob(const std::string& input, const FrameRange& range, Progress& progress);

// Encodes (kIFrame / kPFrame / kEntropy), decodes the stream again to time the decoder and to
// be sure it reads (kDecoding; skipped with !timed_decode, as sweep points do), then measures
// METRO errors and the signed vertex errors against the source (kEvaluating).
Expected<CodingResult> EncodeJob(const LoadedSequence& sequence, const EncoderSettings& settings,
                                 const MetricOptions& metrics, Progress& progress, bool timed_decode = true);

// Decodes a .edm file. With a source of the same frame count (and, if check_box, the bounding
// box the stream header records, within 1% of the diagonal) it also computes the per-vertex
// heatmap and the METRO errors (result.evaluated); `note` receives why not, when a source was
// given but not used.
Expected<CodingResult> DecodeJob(const std::string& path, const LoadedSequence* source, bool check_box,
                                 const MetricOptions& metrics, Progress& progress, std::string* note);

// Draco all-intra at `qp` with `base`'s level: its rate, and with `measure` its sequence RMSE
// (METRO, no heatmaps): one probe of the equal-rate or equal-quality search.
struct DracoProbe {
  int qp = 0;
  double bpvf = 0, rmse = 0;
};
Expected<DracoProbe> ProbeDraco(const LoadedSequence& sequence, EncoderSettings base, int qp, bool measure,
                                const MetricOptions& metrics, Progress& progress);

// The residual steps of the sweep's residual curve, as fractions of the bbox diagonal.
inline constexpr float kRdResidualSteps[] = {0.004f, 0.002f, 0.001f, 0.0005f, 0.00025f};

// The points of a rate-distortion sweep around `base`: the deformation codec at several key-node
// counts (same GoF and qp), at the base node count over residual steps (kRdResidualSteps), and
// the Draco all-intra baseline at qp - 2, qp, qp + 2 (method.md 8: the reference measured in the
// same run). Node counts stay below the smallest frame's size.
std::vector<RdPoint> PlanRdSweep(const EncoderSettings& base, size_t min_vertices);

// The settings of one planned point: `base` with its node count (and for a node point the auto
// residual if `base` has a fixed step: steps have their own curve), with a fixed residual step,
// or Draco all-intra at its qp.
EncoderSettings RdPointSettings(const EncoderSettings& base, const RdPoint& point);

// The number at the end of a frame file's name ("cesiumman_0010.obj" -> 10), -1 if none.
int FileNumber(const std::string& path);

// "GoF 10, 150 nodes, qp 11" (or "Draco, qp 11" for all-intra); settings off their defaults
// follow: "GoF 10, 150 ADMM nodes, qp 10, residual 5e-4, max error 5e-4", "ADMM lambda 0.02
// (>= 50 nodes)", "no residual".
std::string DescribeSettings(const EncoderSettings& s);
// GoFs that only the GoF size cuts: no I/P decision, no safety net, no quality target.
bool FixedGofs(const EncoderSettings& s);
EncoderSettings WithFixedGofs(EncoderSettings s);

// Draco all-intra's rate per qp bit on a person (tvm/dancer, qp 8-12: ~2.6 bpvf for each halving
// of the error): the first guess of an equal-rate search.
inline constexpr double kDracoBpvfPerQp = 2.6;
// The next qp to try when looking for the Draco rate nearest `target_bpvf`, from the (qp, bpvf)
// pairs measured so far: `start_qp` first, then a step along the local slope; -1 when the qp it
// would try was tried already (the nearest probe is the answer).
int NextRateProbe(const std::vector<std::pair<int, double>>& probes, double target_bpvf, int start_qp, int min_qp,
                  int max_qp);
// Draco all-intra's error halves for each qp bit (its quantisation step does): the first guess
// of an equal-quality search, in log2 of the RMSE per qp bit.
inline constexpr double kDracoLog2RmsePerQp = -1.0;
// The same search for the Draco qp whose sequence RMSE is nearest `target_rmse` (nearest on a
// log scale), from the (qp, RMSE) pairs measured so far; -1 when the answer is among them.
int NextQualityProbe(const std::vector<std::pair<int, double>>& probes, double target_rmse, int start_qp, int min_qp,
                     int max_qp);
// Of (qp, value) probes, the one nearest `target` (log: nearest on a log scale); probes not empty.
std::pair<int, double> NearestProbe(const std::vector<std::pair<int, double>>& probes, double target, bool log);

// "off", "auto" or the fixed step relative to the diagonal ("5e-4"): the CLI's --residual value.
std::string ResidualName(const EncoderSettings& s);
// The CLI's --patches value: "off", "auto" or "always".
std::string PatchesName(const EncoderSettings& s);
// "off", "auto", "always", with the level count when it is not the default ("always 3").
std::string RefineName(const EncoderSettings& s);

}  // namespace edmc::studio
