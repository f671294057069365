// The sequence encoder (method.md 2): GoFs of one Draco I-frame and closed-loop P-frames, each
// P-frame predicted from the previous *reconstructed* frame by GT with R, T found by D.
// Safe to run on a worker thread: progress and cancel go through `Progress` atomics.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/deform/solver.h"
#include "codec/reconstruction.h"
#include "codec/core/progress.h"
#include "codec/settings.h"
#include "codec/core/status.h"

namespace edmc {

struct EncodedFrame : ReconstructedFrame {
  std::vector<float> vertex_error;  // distance of each vertex of M'_t to the source surface M_t
  SolveStats solve;                 // P-frames: the extractor's statistics
};

struct EncodeResult {
  std::vector<uint8_t> stream;      // the .edm bytes
  std::vector<EncodedFrame> frames; // the encoder's closed-loop reconstruction, frame by frame
  uint64_t source_vertices = 0;
  double seconds = 0;
  double bpvf() const { return source_vertices ? 8.0 * double(stream.size()) / double(source_vertices) : 0; }
};

// kBadInput for an empty sequence or mesh, kUsage for invalid settings, kCancelled on cancel.
Expected<EncodeResult> EncodeSequence(const std::vector<Mesh>& source, const EncoderSettings& settings,
                                      Progress* progress = nullptr);

}  // namespace edmc
