#include "app/common/encoder_flags.h"

#include <cstdlib>

namespace edmc::cli {

std::vector<FlagSpec> EncoderFlagSpecs() {
  return {
      {"--gof", "", "N", "frames per group of frames: 1 I-frame + N-1 P-frames (default 10)"},
      {"--intra", "", "", "all frames as Draco I-frames (the all-intra baseline)"},
      {"--nodes", "", "N", "key nodes per GoF (default 150)"},
      {"--qp", "", "BITS", "I-frame position quantisation bits (default 11)"},
      {"--level", "", "L", "Draco compression level 0..10 (default 7)"},
      {"--max-drift", "", "X", "drift control: a P-frame whose RMS error passes X * bbox diagonal becomes an I-frame (default 0 = off)"},
      {"--rt", "", "MODE", "R/T coding: huffman (paper, float32) or adaptive (quantised) (default huffman)"},
      {"--segment", "", "N", "a segment (no state carried into it) starts every N frames; shards cut there join byte for byte (default 300, 0 = one)"},
      {"--threads", "", "N", "worker threads, 0 = every core (default 0); the output is the same for any N"},
  };
}

Status ApplyEncoderFlags(const Args& args, EncoderSettings* s) {
  EDMC_ASSIGN_OR_RETURN(s->gof_size, args.GetInt("--gof", s->gof_size));
  EDMC_ASSIGN_OR_RETURN(s->nodes, args.GetInt("--nodes", s->nodes));
  EDMC_ASSIGN_OR_RETURN(s->iframe.qp, args.GetInt("--qp", s->iframe.qp));
  EDMC_ASSIGN_OR_RETURN(s->iframe.level, args.GetInt("--level", s->iframe.level));
  EDMC_ASSIGN_OR_RETURN(s->threads, args.GetInt("--threads", s->threads));
  EDMC_ASSIGN_OR_RETURN(s->segment_frames, args.GetInt("--segment", s->segment_frames));
  if (args.has("--intra")) s->intra_only = true;
  if (args.has("--max-drift")) {
    std::string v = args.get("--max-drift");
    char* end = nullptr;
    s->max_drift_over_diag = std::strtof(v.c_str(), &end);
    if (v.empty() || *end) return UsageError("--max-drift expects a number, got '" + v + "'");
  }
  std::string rt = args.get("--rt", "");
  if (rt == "huffman") s->rt_coding = format::RtCoding::kHuffmanFloat;
  else if (rt == "adaptive") s->rt_coding = format::RtCoding::kQuantizedAdaptive;
  else if (!rt.empty()) return UsageError("--rt must be huffman or adaptive (got '" + rt + "')");
  return ValidateSettings(*s);
}

}  // namespace edmc::cli
