// edmc public API: encoding a sequence into an .edm stream (method: docs/architecture.md).
//
//   edmc::api::EncodeOptions o;
//   o.gof = 10;
//   o.nodes = 150;
//   o.patches = "always";   // any `edmc encode` flag: --patches always
//   edmc::api::Result<edmc::api::Encoded> r = edmc::api::Encode(frames, o);
//   if (!r.ok()) std::cerr << r.status().message() << "\n";
//
// Every option left unset takes the codec's default, the one `edmc encode` uses (its --help
// lists them); set options mean what the CLI flag of the same name means. The same frames and
// options give the same bytes as the CLI, for any thread count.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "edmc/export.h"
#include "edmc/frame.h"
#include "edmc/status.h"

namespace edmc::api {

// Every `edmc encode` option, as X(type, name): the field EncodeOptions holds (and Python's
// edmc.encode keyword), the flag --name with '-' for '_' (`edmc encode --help` explains each).
// A switch is a bool; the others are unset (the codec's default) until given. Text options take
// the flag's words ("admm", "always", a residual step "0.0005"); frames is "A:B[:STEP]" of the
// input's sorted frames, bbox_from a sequence whose bounding box sets every bbox-relative step
// (shards, docs/scaling.md). The library checks at run time that each has a row in its option
// table (api/encode_options.cpp); tests/codec/test_encode_options.cpp that the two agree.
#define EDMC_ENCODE_OPTIONS(X)                                                              \
  X(std::optional<int>, gof)                /* frames per group of frames */                \
  X(bool, intra)                            /* every frame a Draco I-frame (all-intra) */   \
  X(std::optional<int>, nodes)              /* key nodes per GoF */                         \
  X(std::optional<std::string>, node_layout)   /* "uniform", "simplify" or "admm" */         \
  X(std::optional<int>, node_seed)          /* first vertex of farthest-point sampling */   \
  X(std::optional<double>, lambda)          /* admm: the price of one node */               \
  X(std::optional<std::string>, admm_schedule) /* "balanced", "fine" or "single" */          \
  X(std::optional<std::string>, key_frame)  /* admm: "middle" or "farthest" */              \
  X(std::optional<int>, node_reuse)         /* a fresh node set at most every K GoFs */     \
  X(std::optional<double>, reuse_tolerance) /* admm reuse: how much worse a carried set */  \
  X(std::optional<int>, qp)                 /* I-frame quantisation bits (1..20) */         \
  X(std::optional<int>, level)              /* Draco compression level (0..10) */           \
  X(std::optional<std::string>, residual)   /* "off", "auto" or a step ("0.0005") */        \
  X(std::optional<std::string>, tangential) /* "on" or "off": 3-D residuals, with residuals */ \
  X(std::optional<double>, tangential_step) /* their step over the normal residuals' */      \
  X(std::optional<double>, max_error)       /* quality target (x bbox diagonal; 0 = off) */ \
  X(std::optional<double>, max_drift)       /* safety net (x bbox diagonal; 0 = off) */     \
  X(bool, no_mode_decision)                 /* keep every P-frame the GoF size gives */     \
  X(std::optional<std::string>, patches)    /* "auto", "always" or "off" */                 \
  X(std::optional<std::string>, refine)     /* "auto", "always", "off" or levels "1".."4" */\
  X(std::optional<std::string>, vertex_growth) /* "auto" or X (1..3): live vertices per source vertex */ \
  X(std::optional<std::string>, patch_threshold)  /* "auto" or X: uncovered beyond X diag */  \
  X(std::optional<std::string>, delete_threshold) /* "auto" or X: off the source beyond */    \
  X(std::optional<std::string>, rt)         /* "adaptive" or "huffman" */                   \
  X(std::optional<int>, segment)            /* a segment every N frames (0 = one) */        \
  X(std::optional<int>, threads)            /* 0 = every core; the bytes do not depend on it */ \
  X(std::optional<std::string>, frames)     /* "A:B[:STEP]" of the input's frames */        \
  X(std::optional<std::string>, bbox_from)  /* the sequence whose box the steps use */

struct EncodeOptions {
#define EDMC_ENCODE_OPTION_FIELD(type, name) type name{};
  EDMC_ENCODE_OPTIONS(EDMC_ENCODE_OPTION_FIELD)
#undef EDMC_ENCODE_OPTION_FIELD
};

// The option table behind EncodeOptions, for help and front ends (Python's edmc.encode_options).
struct EncodeOptionInfo {
  std::string name;      // "patch_threshold": the EncodeOptions field
  std::string flag;      // "--patch-threshold"
  std::string kind;      // "int", "number", "text" or "switch"
  std::string metavar;   // "X" (empty for a switch)
  std::string fallback;  // the default as the flag's text (empty: off / none)
  std::string help;      // the flag's help in `edmc encode --help`
  bool input = false;    // frames, bbox_from: which input frames and box, not the codec's settings
};
EDMC_API std::vector<EncodeOptionInfo> EncodeOptionTable();

struct Encoded {
  std::vector<uint8_t> stream;  // the .edm bytes (empty when written to a file)
  uint64_t bytes = 0;
  uint64_t frames = 0;
  uint64_t source_vertices = 0;
  double bpvf = 0;
  double seconds = 0;
};

// Frames in memory (validated and cleaned as ReadFrames does), stream in memory.
EDMC_API Result<Encoded> Encode(const std::vector<Frame>& frames, const EncodeOptions& options = {},
                                Progress* progress = nullptr);
// A sequence on disk (ReadFrames' INPUT), read a GoF at a time. `output` empty: the stream comes
// back in Encoded::stream; else it is written there atomically (kIoError if it exists and
// !overwrite).
EDMC_API Result<Encoded> EncodeSequence(const std::string& input, const EncodeOptions& options = {},
                                        const std::string& output = "", bool overwrite = false,
                                        Progress* progress = nullptr);

}  // namespace edmc::api
