#include "app/common/encoder_flags.h"

#include <cmath>
#include <cstdlib>

namespace edmc::cli {

std::vector<FlagSpec> EncoderFlagSpecs() {
  return {
      {"--gof", "", "N", "frames per group of frames: 1 I-frame + N-1 P-frames (default 10)"},
      {"--intra", "", "", "all frames as Draco I-frames (the all-intra baseline)"},
      {"--nodes", "", "N", "key nodes per GoF (default 150; the optimiser's target count)"},
      {"--node-layout", "", "L", "where key nodes go: uniform (farthest points, default), simplify (a mesh simplification's\n"
                                 "vertices) or admm (the paper's optimiser against the GoF's key frame)"},
      {"--node-seed", "", "N", "uniform and admm: the first vertex of farthest-point sampling (default 0 = the vertex nearest the\n"
                               "bbox centre); other seeds give other, equally uniform layouts"},
      {"--lambda", "", "L", "admm: stop when every removal costs more than L (the price of one node, squared scene units);\n"
                            "the node count then follows from the content (default 0 = stop at --nodes)"},
      {"--admm-schedule", "", "S", "admm: nodes removed per iteration: balanced (10% while more than twice --nodes are left,\n"
                                   "then 2%; default), fine (2% throughout) or single (one at a time, the paper's; slowest)"},
      {"--key-frame", "", "RULE", "admm: the frame the nodes are fitted to: middle (default) or farthest (from the I-frame)"},
      {"--node-reuse", "", "K", "a fresh node set at most every K GoFs; the GoFs between carry the previous set onto their\n"
                                "I-frame (no indices sent, no optimisation); admm keeps a carried set only while it predicts\n"
                                "the key frame within --reuse-tolerance of the last fresh set (default 0 = never reuse)"},
      {"--reuse-tolerance", "", "X", "admm reuse: a carried set may be at most X times worse on the key frame (default 1.05)"},
      {"--qp", "", "BITS", "I-frame position quantisation bits, 1..20 (default 11); capped at 20: past it Draco's\n"
                           "encoder grows ~4x in time and memory per 2 bits (qp 30: 151 s, 3.7 GB for 4 small frames)"},
      {"--level", "", "L", "Draco compression level 0..10 (default 7)"},
      {"--residual", "", "off|auto|STEP", "per-vertex residuals along the normal after each prediction: auto (default) takes the\n"
                                           "I-frames' quantisation step; STEP is a step relative to the bbox diagonal (e.g. 0.0005);\n"
                                           "off is the paper's codec"},
      {"--tangential", "", "on|off", "with residuals: also send each vertex's offset to the source in its tangent plane\n"
                                      "(3-D displacements) where it passes the dead zone of its own step (default off)"},
      {"--tangential-step", "", "F", "the tangential residuals' step, F times the normal residuals' (default 2)"},
      {"--max-error", "", "X", "quality target: every frame's symmetric RMS error at most X * bbox diagonal; the encoder\n"
                               "picks residual steps, I-frames and I-frame qp (default 0 = off)"},
      {"--max-drift", "", "X", "safety net / drift control: a P-frame whose RMS error passes X * bbox diagonal becomes an\n"
                               "I-frame (default 0.01; 0 = off)"},
      {"--no-mode-decision", "", "", "keep every P-frame the GoF size gives (no rate-distortion I/P decision)"},
      {"--patches", "", "auto|always|off", "P-frames may delete faces that lie off the source and add patches of the source\n"
                                            "surface they do not cover: when that pays (auto, default), wherever found (always)"},
      {"--refine", "", "auto|always|off|N", "P-frames may refine their reconstruction (midpoint subdivision with displacements)\n"
                                              "where that pays, up to N levels (auto = 1 level, gated below --qp 12 and wherever found from 12 up;\n"
                                              "always: wherever found, within --vertex-growth)"},
      {"--vertex-growth", "", "X", "the vertex rule: a reconstruction's live vertices stay at most X times its source frame's\n"
                                   "(1..3; default 2, 3 from --qp 12 up); refinement and patches share that room"},
      {"--patch-threshold", "", "auto|X", "source surface farther than X * bbox diagonal from the reconstruction is uncovered\n"
                                          "and patched (auto, default: 0.0012 at --qp 11, / sqrt(2) per qp above)"},
      {"--delete-threshold", "", "auto|X", "reconstructed faces whose centroid is farther than X * bbox diagonal from the source\n"
                                           "are off it and deleted (auto, default: 0.002 at --qp 11, / sqrt(2) per qp above)"},
      {"--rt", "", "MODE", "R/T coding: adaptive (quantised, temporally predicted; default) or huffman (the paper's float32)"},
      {"--segment", "", "N", "a segment (no state carried into it) starts every N frames; shards cut there join byte for byte (default 300, 0 = one)"},
      {"--threads", "", "N", "worker threads, 0 = every core (default 0); the output is the same for any N"},
  };
}

namespace {

// A number flag, if given; kUsage naming the flag when it is not a number.
Status GetFloat(const Args& args, const std::string& flag, float* out) {
  if (!args.has(flag)) return Status::Ok();
  const std::string v = args.get(flag);
  char* end = nullptr;
  const float x = std::strtof(v.c_str(), &end);
  if (v.empty() || *end || !std::isfinite(x)) return UsageError(flag + " expects a number, got '" + v + "'");
  *out = x;
  return Status::Ok();
}

}  // namespace

Status ApplyEncoderFlags(const Args& args, EncoderSettings* s) {
  EDMC_ASSIGN_OR_RETURN(s->gof_size, args.GetInt("--gof", s->gof_size));
  EDMC_ASSIGN_OR_RETURN(s->nodes, args.GetInt("--nodes", s->nodes));
  EDMC_ASSIGN_OR_RETURN(s->iframe.qp, args.GetInt("--qp", s->iframe.qp));
  EDMC_ASSIGN_OR_RETURN(s->iframe.level, args.GetInt("--level", s->iframe.level));
  EDMC_ASSIGN_OR_RETURN(s->node_reuse, args.GetInt("--node-reuse", s->node_reuse));
  EDMC_ASSIGN_OR_RETURN(s->node_seed, args.GetInt("--node-seed", s->node_seed));
  EDMC_RETURN_IF_ERROR(GetFloat(args, "--reuse-tolerance", &s->reuse_tolerance));
  EDMC_ASSIGN_OR_RETURN(s->threads, args.GetInt("--threads", s->threads));
  EDMC_ASSIGN_OR_RETURN(s->segment_frames, args.GetInt("--segment", s->segment_frames));
  if (args.has("--intra")) s->intra_only = true;
  EDMC_RETURN_IF_ERROR(GetFloat(args, "--max-drift", &s->max_drift_over_diag));
  EDMC_RETURN_IF_ERROR(GetFloat(args, "--max-error", &s->max_error_over_diag));
  if (args.has("--no-mode-decision")) s->mode_decision = false;
  const std::string layout = args.get("--node-layout", "");
  if (layout == "uniform") s->node_layout = EncoderSettings::NodeLayout::kUniform;
  else if (layout == "simplify") s->node_layout = EncoderSettings::NodeLayout::kSimplify;
  else if (layout == "admm") s->node_layout = EncoderSettings::NodeLayout::kAdmm;
  else if (!layout.empty()) return UsageError("--node-layout must be uniform, simplify or admm (got '" + layout + "')");
  const std::string schedule = args.get("--admm-schedule", "");
  if (schedule == "balanced") s->admm.schedule = AdmmSettings::Schedule::kBalanced;
  else if (schedule == "fine") s->admm.schedule = AdmmSettings::Schedule::kFine;
  else if (schedule == "single") s->admm.schedule = AdmmSettings::Schedule::kSingle;
  else if (!schedule.empty()) return UsageError("--admm-schedule must be balanced, fine or single (got '" + schedule + "')");
  const std::string key = args.get("--key-frame", "");
  if (key == "middle") s->key_frame = EncoderSettings::KeyFrame::kMiddle;
  else if (key == "farthest") s->key_frame = EncoderSettings::KeyFrame::kFarthest;
  else if (!key.empty()) return UsageError("--key-frame must be middle or farthest (got '" + key + "')");
  float lambda = float(s->lambda);
  EDMC_RETURN_IF_ERROR(GetFloat(args, "--lambda", &lambda));
  s->lambda = lambda;
  const std::string residual = args.get("--residual", "");
  if (residual == "off") s->residual = EncoderSettings::Residual::kOff;
  else if (residual == "auto") s->residual = EncoderSettings::Residual::kAuto;
  else if (!residual.empty()) {
    s->residual = EncoderSettings::Residual::kStep;
    EDMC_RETURN_IF_ERROR(GetFloat(args, "--residual", &s->residual_step_over_diag).WithContext("--residual off|auto|STEP"));
  }
  const std::string patches = args.get("--patches", "");
  if (patches == "off") s->patches = false;
  else if (patches == "auto") s->patches = true;
  else if (patches == "always") s->patches = s->patches_always = true;
  else if (!patches.empty()) return UsageError("--patches must be auto, always or off (got '" + patches + "')");
  const std::string refine = args.get("--refine", "");
  if (!refine.empty() && refine != "auto") s->refine_follows_qp = false;
  if (refine == "off") s->refine_levels = 0;
  else if (refine == "auto") s->refine_levels = EncoderSettings{}.refine_levels;
  else if (refine == "always") s->refine_levels = EncoderSettings{}.refine_levels, s->refine_always = true;
  else if (!refine.empty()) {
    EDMC_ASSIGN_OR_RETURN(s->refine_levels, args.GetInt("--refine", s->refine_levels));
    if (s->refine_levels < 1 || s->refine_levels > 4) return UsageError("--refine must be auto, off or a level count 1..4");
  }
  EDMC_RETURN_IF_ERROR(GetFloat(args, "--vertex-growth", &s->max_vertex_growth));
  const std::string tangential = args.get("--tangential", "");
  if (tangential == "on") s->tangential = true;
  else if (tangential == "off") s->tangential = false;
  else if (!tangential.empty()) return UsageError("--tangential must be on or off (got '" + tangential + "')");
  EDMC_RETURN_IF_ERROR(GetFloat(args, "--tangential-step", &s->tangential_step_factor));
  for (const auto& [flag, value] : {std::pair{"--patch-threshold", &s->patch_threshold_over_diag},
                                    std::pair{"--delete-threshold", &s->delete_threshold_over_diag}}) {
    if (args.get(flag, "") == "auto") *value = 0;
    else EDMC_RETURN_IF_ERROR(GetFloat(args, flag, value));
    if (args.has(flag) && *value <= 0 && args.get(flag, "") != "auto")
      return UsageError(std::string(flag) + " must be auto or a positive fraction of the bbox diagonal");
  }
  std::string rt = args.get("--rt", "");
  if (rt == "huffman") s->rt_coding = format::RtCoding::kHuffmanFloat;
  else if (rt == "adaptive") s->rt_coding = format::RtCoding::kQuantizedAdaptive;
  else if (!rt.empty()) return UsageError("--rt must be huffman or adaptive (got '" + rt + "')");
  return ValidateSettings(*s);
}

}  // namespace edmc::cli
