#include "bench/speed_stages.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include "bench/measure.h"
#include "bench/process.h"
#include "codec/encoder.h"
#include "codec/io/sequence.h"

namespace edmc::bench {

namespace {

constexpr size_t kStages = 8;  // the seven stages and the whole P-frame
const char* const kStageNames[kStages] = {"solver D (correspondences, normal equations, solves)",
                                          "prediction GT (quantised R, T; blend)",
                                          "entropy (R/T payloads)",
                                          "residuals (measure, code, apply)",
                                          "refinement trial (plan, apply, tree, estimate)",
                                          "coverage trial (deleted faces, patch, tree, estimate)",
                                          "estimate (source tree, the frame's error)",
                                          "**whole P-frame** (with the mode decision)"};
using StageMs = std::array<double, kStages>;

// Mean ms per P-frame of each stage in one in-process encode.
Expected<StageMs> EncodeStages(const std::vector<Mesh>& frames, EncoderSettings s) {
  s.vertex_errors = false;
  s.keep_frames = false;
  EDMC_ASSIGN_OR_RETURN(const EncodeResult r, EncodeSequence(frames, s));
  StageMs ms{};
  size_t n = 0;
  for (const EncodedFrame& f : r.frames) {
    if (f.info.type != format::FrameType::kPredicted) continue;
    const StageSeconds& g = f.stages;
    const double each[kStages] = {g.solve, g.prediction, g.entropy, g.residual, g.refinement, g.coverage, g.estimate, f.seconds};
    for (size_t k = 0; k < kStages; ++k) ms[k] += 1000 * each[k];
    ++n;
  }
  for (double& x : ms) x /= double(std::max<size_t>(n, 1));
  return ms;
}

// Mean wall ms per frame of a per-frame Draco command over every frame.
double DracoMs(const std::vector<std::vector<std::string>>& commands) {
  double wall = 0;
  for (const std::vector<std::string>& c : commands) wall += RunProcess(c).wall_seconds;
  return 1000 * wall / double(std::max<size_t>(commands.size(), 1));
}

}  // namespace

std::string StageReport(const Options& o, const std::string& dir, const std::vector<std::string>& files,
                        const std::string& tmp) {
  Expected<Sequence> seq = LoadSequence(dir, FrameRange{});
  if (!seq.ok()) return "stages: " + seq.status().message() + "\n";
  std::vector<std::vector<std::string>> enc, dec;
  for (size_t t = 0; t < files.size(); ++t) {
    const std::string drc = tmp + "/stage" + std::to_string(t) + ".drc";
    enc.push_back({"draco_encoder", "-i", files[t], "-o", drc, "-qp", "11", "-cl", "7"});
    dec.push_back({"draco_decoder", "-i", drc, "-o", tmp + "/stage.obj"});
  }
  EncoderSettings plain;
  plain.patches = false;
  plain.refine_levels = 0;
  std::vector<StageMs> with, without;
  std::vector<double> draco_enc, draco_dec;
  for (int r = 0; r < o.repeats; ++r) {  // Draco and edmc alternate
    draco_enc.push_back(DracoMs(enc));
    Expected<StageMs> a = EncodeStages(seq->frames, EncoderSettings());
    draco_dec.push_back(DracoMs(dec));
    Expected<StageMs> b = EncodeStages(seq->frames, plain);
    if (!a.ok() || !b.ok()) return "stages: " + (a.ok() ? b.status() : a.status()).message() + "\n";
    with.push_back(*a), without.push_back(*b);
  }
  auto median = [](const std::vector<StageMs>& runs, size_t k) {
    std::vector<double> v;
    for (const StageMs& m : runs) v.push_back(m[k]);
    return Median(v);
  };
  std::string out = "\n### Encoder time per P-frame by stage (in process, every core, median of " +
                    std::to_string(o.repeats) + " runs alternated with Draco's tools)\n\n" + dir + ", " +
                    std::to_string(files.size()) + " frames. ms per P-frame, wall time.\n\n"
                    "| stage | defaults | `--patches off --refine off` |\n|---|---|---|\n";
  char buf[256];
  for (size_t k = 0; k < kStages; ++k) {
    std::snprintf(buf, sizeof buf, "| %s | %.1f | %.1f |\n", kStageNames[k], median(with, k), median(without, k));
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "| draco_encoder -qp 11 -cl 7, one frame (a process) | %.1f | |\n"
                "| draco_decoder to OBJ, one frame (a process) | %.1f | |\n", Median(draco_enc), Median(draco_dec));
  return out + buf;
}

}  // namespace edmc::bench
