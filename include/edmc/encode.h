// edmc public API: encoding a sequence into an .edm stream (method: docs/architecture.md).
//
//   edmc::api::EncodeOptions o;
//   o.gof = 10;
//   o.nodes = 150;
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

struct EncodeOptions {
  std::optional<int> gof;              // --gof: frames per group of frames
  std::optional<int> nodes;            // --nodes: key nodes per GoF
  std::optional<int> qp;               // --qp: I-frame position quantisation bits (1..20)
  std::optional<int> level;            // --level: Draco compression level (0..10)
  bool intra = false;                  // --intra: every frame a Draco I-frame (the all-intra baseline)
  std::optional<std::string> node_layout;  // --node-layout: "uniform", "simplify" or "admm"
  std::optional<double> lambda;        // --lambda (admm)
  std::optional<std::string> key_frame;    // --key-frame: "middle" or "farthest" (admm)
  std::optional<int> node_reuse;       // --node-reuse K
  std::optional<std::string> residual; // --residual: "off", "auto" or a step relative to the bbox diagonal ("0.0005")
  std::optional<double> max_error;     // --max-error X (fraction of the bbox diagonal; 0 = off)
  std::optional<double> max_drift;     // --max-drift X (0 = off)
  bool no_mode_decision = false;       // --no-mode-decision
  std::optional<std::string> rt;       // --rt: "adaptive" or "huffman"
  std::optional<int> segment;          // --segment N
  int threads = 0;                     // --threads (0 = every core; the bytes do not depend on it)
};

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
