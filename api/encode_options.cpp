// The encoder's option table (api/encode_options.h): every `edmc encode` option, once.
#include "api/encode_options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "codec/core/parallel.h"

namespace edmc {
namespace {

using Kind = EncoderOption::Kind;
using Scope = EncoderOption::Scope;

Status Int(const char* flag, const std::string& t, int* out) {
  int v = 0;
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size())
    return UsageError(std::string(flag) + " expects an integer, got '" + t + "'");
  *out = v;
  return Status::Ok();
}

// Read as a float, as the settings hold it: the text, not a double on its way, decides the value.
Status Float(const char* flag, const std::string& t, float* out) {
  char* end = nullptr;
  const float x = std::strtof(t.c_str(), &end);
  if (t.empty() || *end || !std::isfinite(x)) return UsageError(std::string(flag) + " expects a number, got '" + t + "'");
  *out = x;
  return Status::Ok();
}

// One of `choices` by name; kUsage listing them ("a, b or c") otherwise.
template <typename T>
Status Pick(const char* flag, const std::string& t, std::initializer_list<std::pair<const char*, T>> choices, T* out) {
  std::string names;
  size_t i = 0;
  for (const auto& [name, value] : choices) {
    if (t == name) return *out = value, Status::Ok();
    if (i > 0) names += i + 1 == choices.size() ? " or " : ", ";
    names += name;
    ++i;
  }
  return UsageError(std::string(flag) + " must be " + names + " (got '" + t + "')");
}

Status Layout(const std::string& t, EncodeJob* j) {
  using L = EncoderSettings::NodeLayout;
  return Pick("--node-layout", t, {std::pair{"uniform", L::kUniform}, {"simplify", L::kSimplify}, {"admm", L::kAdmm}},
              &j->settings.node_layout);
}

Status Schedule(const std::string& t, EncodeJob* j) {
  using S = AdmmSettings::Schedule;
  return Pick("--admm-schedule", t, {std::pair{"balanced", S::kBalanced}, {"fine", S::kFine}, {"single", S::kSingle}},
              &j->settings.admm.schedule);
}

Status KeyFrame(const std::string& t, EncodeJob* j) {
  using K = EncoderSettings::KeyFrame;
  return Pick("--key-frame", t, {std::pair{"middle", K::kMiddle}, {"farthest", K::kFarthest}}, &j->settings.key_frame);
}

Status Lambda(const std::string& t, EncodeJob* j) {
  float lambda = 0;
  EDMC_RETURN_IF_ERROR(Float("--lambda", t, &lambda));
  j->settings.lambda = lambda;
  return Status::Ok();
}

Status Residual(const std::string& t, EncodeJob* j) {
  EncoderSettings& s = j->settings;
  if (t == "off") s.residual = EncoderSettings::Residual::kOff;
  else if (t == "auto") s.residual = EncoderSettings::Residual::kAuto;
  else {
    s.residual = EncoderSettings::Residual::kStep;
    return Float("--residual", t, &s.residual_step_over_diag).WithContext("--residual off|auto|STEP");
  }
  return Status::Ok();
}

Status Patches(const std::string& t, EncodeJob* j) {
  int mode = 0;  // 0 off, 1 auto, 2 always
  EDMC_RETURN_IF_ERROR(Pick("--patches", t, {std::pair{"auto", 1}, {"always", 2}, {"off", 0}}, &mode));
  j->settings.patches = mode > 0;
  j->settings.patches_always = mode == 2;
  return Status::Ok();
}

Status Refine(const std::string& t, EncodeJob* j) {
  EncoderSettings& s = j->settings;
  if (t == "off") return s.refine_levels = 0, Status::Ok();
  if (t == "auto" || t == "always") {
    s.refine_levels = EncoderSettings{}.refine_levels;
    s.refine_always = t == "always";
    return Status::Ok();
  }
  EDMC_RETURN_IF_ERROR(Int("--refine", t, &s.refine_levels));
  if (s.refine_levels < 1 || s.refine_levels > 4) return UsageError("--refine must be auto, off or a level count 1..4");
  return Status::Ok();
}

// An edit threshold: auto (0: it follows --qp, EncoderSettings::PatchThreshold) or a positive
// fraction of the bbox diagonal.
Status Threshold(const char* flag, const std::string& t, float* out) {
  float x = 0;
  if (t != "auto") {
    EDMC_RETURN_IF_ERROR(Float(flag, t, &x));
    if (x <= 0) return UsageError(std::string(flag) + " must be auto or a positive fraction of the bbox diagonal");
  }
  *out = x;
  return Status::Ok();
}

Status Rt(const std::string& t, EncodeJob* j) {
  using R = format::RtCoding;
  return Pick("--rt", t, {std::pair{"huffman", R::kHuffmanFloat}, {"adaptive", R::kQuantizedAdaptive}},
              &j->settings.rt_coding);
}

Status Frames(const std::string& t, EncodeJob* j) {
  EDMC_ASSIGN_OR_RETURN(j->range, ParseFrameRange(t));
  j->settings.first_frame = uint32_t(j->range.first);
  return Status::Ok();
}

// A setter of a plain field: `member` picks it from the job.
#define EDMC_INT(flag, member) [](const std::string& t, EncodeJob* j) { return Int(flag, t, &j->member); }
#define EDMC_FLOAT(flag, member) [](const std::string& t, EncodeJob* j) { return Float(flag, t, &j->member); }

const std::vector<EncoderOption> kRows = {
    {"gof", Kind::kInt, Scope::kSettings, "N", "10", "frames per group of frames: 1 I-frame + N-1 P-frames (default 10)",
     EDMC_INT("--gof", settings.gof_size)},
    {"intra", Kind::kSwitch, Scope::kSettings, "", "", "all frames as Draco I-frames (the all-intra baseline)",
     [](const std::string&, EncodeJob* j) { return j->settings.intra_only = true, Status::Ok(); }},
    {"nodes", Kind::kInt, Scope::kSettings, "N", "150", "key nodes per GoF (default 150; the optimiser's target count)",
     EDMC_INT("--nodes", settings.nodes)},
    {"node_layout", Kind::kText, Scope::kSettings, "L", "uniform",
     "where key nodes go: uniform (farthest points, default), simplify (a mesh simplification's\n"
     "vertices) or admm (the paper's optimiser against the GoF's key frame)",
     Layout},
    {"node_seed", Kind::kInt, Scope::kSettings, "N", "0",
     "uniform and admm: the first vertex of farthest-point sampling (default 0 = the vertex nearest the\n"
     "bbox centre); other seeds give other, equally uniform layouts",
     EDMC_INT("--node-seed", settings.node_seed)},
    {"lambda", Kind::kNumber, Scope::kSettings, "L", "0",
     "admm: stop when every removal costs more than L (the price of one node, squared scene units);\n"
     "the node count then follows from the content (default 0 = stop at --nodes)",
     Lambda},
    {"admm_schedule", Kind::kText, Scope::kSettings, "S", "balanced",
     "admm: nodes removed per iteration: balanced (10% while more than twice --nodes are left,\n"
     "then 2%; default), fine (2% throughout) or single (one at a time, the paper's; slowest)",
     Schedule},
    {"key_frame", Kind::kText, Scope::kSettings, "RULE", "middle",
     "admm: the frame the nodes are fitted to: middle (default) or farthest (from the I-frame)", KeyFrame},
    {"node_reuse", Kind::kInt, Scope::kSettings, "K", "0",
     "a fresh node set at most every K GoFs; the GoFs between carry the previous set onto their\n"
     "I-frame (no indices sent, no optimisation); admm keeps a carried set only while it predicts\n"
     "the key frame within --reuse-tolerance of the last fresh set (default 0 = never reuse)",
     EDMC_INT("--node-reuse", settings.node_reuse)},
    {"reuse_tolerance", Kind::kNumber, Scope::kSettings, "X", "1.05",
     "admm reuse: a carried set may be at most X times worse on the key frame (default 1.05)",
     EDMC_FLOAT("--reuse-tolerance", settings.reuse_tolerance)},
    {"qp", Kind::kInt, Scope::kSettings, "BITS", "11",
     "I-frame position quantisation bits, 1..20 (default 11); capped at 20: past it Draco's\n"
     "encoder grows ~4x in time and memory per 2 bits (qp 30: 151 s, 3.7 GB for 4 small frames)",
     EDMC_INT("--qp", settings.iframe.qp)},
    {"level", Kind::kInt, Scope::kSettings, "L", "7", "Draco compression level 0..10 (default 7)",
     EDMC_INT("--level", settings.iframe.level)},
    {"residual", Kind::kText, Scope::kSettings, "off|auto|STEP", "auto",
     "per-vertex residuals along the normal after each prediction: auto (default) takes the\n"
     "I-frames' quantisation step; STEP is a step relative to the bbox diagonal (e.g. 0.0005);\n"
     "off is the paper's codec",
     Residual},
    {"tangential", Kind::kText, Scope::kSettings, "on|off", "off",
     "with residuals: also send each vertex's offset to the source in its tangent plane\n"
     "(3-D displacements) where it passes the dead zone of its own step (default off)",
     [](const std::string& t, EncodeJob* j) {
       return Pick("--tangential", t, {std::pair{"on", true}, {"off", false}}, &j->settings.tangential);
     }},
    {"tangential_step", Kind::kNumber, Scope::kSettings, "F", "2",
     "the tangential residuals' step, F times the normal residuals' (default 2)",
     EDMC_FLOAT("--tangential-step", settings.tangential_step_factor)},
    {"max_error", Kind::kNumber, Scope::kSettings, "X", "0",
     "quality target: every frame's symmetric RMS error at most X * bbox diagonal; the encoder\n"
     "picks residual steps, I-frames and I-frame qp (default 0 = off)",
     EDMC_FLOAT("--max-error", settings.max_error_over_diag)},
    {"max_drift", Kind::kNumber, Scope::kSettings, "X", "0.01",
     "safety net / drift control: a P-frame whose RMS error passes X * bbox diagonal becomes an\n"
     "I-frame (default 0.01; 0 = off)",
     EDMC_FLOAT("--max-drift", settings.max_drift_over_diag)},
    {"no_mode_decision", Kind::kSwitch, Scope::kSettings, "", "",
     "keep every P-frame the GoF size gives (no rate-distortion I/P decision)",
     [](const std::string&, EncodeJob* j) { return j->settings.mode_decision = false, Status::Ok(); }},
    {"patches", Kind::kText, Scope::kSettings, "auto|always|off", "auto",
     "P-frames may delete faces that lie off the source and add patches of the source\n"
     "surface they do not cover: when that pays (auto, default), wherever found (always)",
     Patches},
    {"refine", Kind::kText, Scope::kSettings, "auto|always|off|N", "auto",
     "P-frames may refine their reconstruction (midpoint subdivision with displacements)\n"
     "where that pays, up to N levels (auto = 1; always: wherever found, within --vertex-growth)",
     Refine},
    {"vertex_growth", Kind::kText, Scope::kSettings, "auto|X", "auto",
     "the vertex rule: a reconstruction's live vertices stay at most X times its source frame's\n"
     "(1..3; auto, default: 2); refinement and patches share that room",
     [](const std::string& t, EncodeJob* j) {
       if (t == "auto") return j->settings.max_vertex_growth = 0, Status::Ok();
       EDMC_RETURN_IF_ERROR(Float("--vertex-growth", t, &j->settings.max_vertex_growth));
       if (!(j->settings.max_vertex_growth >= 1 && j->settings.max_vertex_growth <= 3))
         return UsageError("--vertex-growth must be auto or in [1, 3] times the source's vertices");
       return Status::Ok();
     }},
    {"patch_threshold", Kind::kText, Scope::kSettings, "auto|X", "auto",
     "source surface farther than X * bbox diagonal from the reconstruction is uncovered\n"
     "and patched (auto, default: 0.0012 at --qp 11, / sqrt(2) per qp above)",
     [](const std::string& t, EncodeJob* j) {
       return Threshold("--patch-threshold", t, &j->settings.patch_threshold_over_diag);
     }},
    {"delete_threshold", Kind::kText, Scope::kSettings, "auto|X", "auto",
     "reconstructed faces whose centroid is farther than X * bbox diagonal from the source\n"
     "are off it and deleted (auto, default: 0.002 at --qp 11, / sqrt(2) per qp above)",
     [](const std::string& t, EncodeJob* j) {
       return Threshold("--delete-threshold", t, &j->settings.delete_threshold_over_diag);
     }},
    {"rt", Kind::kText, Scope::kSettings, "MODE", "adaptive",
     "R/T coding: adaptive (quantised, temporally predicted; default) or huffman (the paper's float32)", Rt},
    {"segment", Kind::kInt, Scope::kSettings, "N", "300",
     "a segment (no state carried into it) starts every N frames; shards cut there join byte for byte (default 300, 0 = one)",
     EDMC_INT("--segment", settings.segment_frames)},
    {"threads", Kind::kInt, Scope::kSettings, "N", "0",
     "worker threads, 0 = every core (default 0); the output is the same for any N",
     EDMC_INT("--threads", settings.threads)},
    {"frames", Kind::kText, Scope::kInput, "A:B[:STEP]", ":", "frames [A, B) of the sorted list, every STEP-th", Frames},
    {"bbox_from", Kind::kText, Scope::kInput, "SEQ", "",
     "bounding box (so every bbox-relative step) of the whole sequence SEQ, for shards (docs/scaling.md)",
     [](const std::string& t, EncodeJob* j) { return j->bbox_from = t, Status::Ok(); }},
};

#undef EDMC_INT
#undef EDMC_FLOAT

}  // namespace

std::string EncoderOption::flag() const {
  std::string f = std::string("--") + name;
  for (char& c : f)
    if (c == '_') c = '-';
  return f;
}

const std::vector<EncoderOption>& EncoderOptions() { return kRows; }

const EncoderOption* FindEncoderOption(const std::string& name) {
  for (const EncoderOption& o : kRows)
    if (name == o.name) return &o;
  return nullptr;
}

Expected<Aabb> SequenceBoundingBox(const std::string& input, Progress* progress) {
  EDMC_ASSIGN_OR_RETURN(std::vector<std::string> paths, ListSequenceFrames(input, FrameRange{}));
  FileFrames frames(std::move(paths), size_t(std::max(HardwareThreads(), 2)));
  EDMC_ASSIGN_OR_RETURN(SequenceExtent extent, MeasureExtent(frames, [&](size_t done, size_t total) {
    if (progress) progress->Set(Stage::kLoading, int(done), int(total));
    return !progress || !progress->cancelled();
  }));
  return extent.bbox;
}

}  // namespace edmc
