// The sequence encoder (method.md 2): GoFs of one Draco I-frame and closed-loop P-frames, each
// P-frame predicted from the previous *reconstructed* frame by GT with R, T found by D.
// Frames are pulled from a FrameSource and chunks are written as GoFs (or, with the paper's
// two-pass Huffman tables, segments) finish, so memory follows the GoF, not the sequence.
// Safe to run on a worker thread: progress and cancel go through `Progress` atomics.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codec/core/progress.h"
#include "codec/core/status.h"
#include "codec/deform/solver.h"
#include "codec/frame_edits.h"
#include "codec/io/frame_source.h"
#include "codec/metrics/frame_estimate.h"
#include "codec/reconstruction.h"
#include "codec/settings.h"
#include "codec/stream/stream.h"

namespace edmc {

// Where a P-frame's encoding time went (seconds, wall; edmc-bench speed sums them): the solver D,
// GT with the quantised R, T and the motion's coding, residuals (measured, coded, applied), each
// edit's trial (planned, applied, its tree and estimate) and the frame's own estimate.
struct StageSeconds {
  double solve = 0, prediction = 0, residual = 0, refinement = 0, coverage = 0, estimate = 0;
  double entropy = 0;  // the R/T payload (adaptive: coded at once; Huffman: at the segment's end)
};

struct EncodedFrame : ReconstructedFrame {
  std::vector<float> vertex_error;  // distance of each vertex of M'_t to the source surface M_t
  SolveStats solve;                 // P-frames: the extractor's statistics
  FrameEstimate estimate;           // the encoder's estimate of its error (when it needed one)
  EditStats edits;                  // P-frames: what refinement, deleted faces and patch did
  StageSeconds stages;              // P-frames: time per stage
  std::string decision;             // why a frame the GoF size made a P-frame is an I-frame ("" if not)
  bool target_met = true;           // P-frames under --max-error: a residual step met the target
  // I-frames starting a GoF with optimised nodes: the key frame they were fitted to, each node's
  // removal cost (AdmmResult::removal_cost, in the model's node order) and the optimiser's time.
  uint32_t key_frame = UINT32_MAX;
  std::vector<double> node_cost;
  double admm_seconds = 0;
};

struct EncodeResult {
  std::vector<uint8_t> stream;      // the .edm bytes (empty when written to a file)
  uint64_t stream_bytes = 0;
  // Per frame: facts and timings always; meshes, models and transforms only with keep_frames.
  std::vector<EncodedFrame> frames;
  SequenceHeader header;
  uint64_t source_vertices = 0;
  double seconds = 0;
  double bpvf() const { return source_vertices ? 8.0 * double(stream_bytes) / double(source_vertices) : 0; }
};

// Where the stream goes: memory (EncodeResult::stream), or a file written atomically.
struct EncodeTarget {
  std::string path;        // empty = memory
  bool overwrite = false;
};

// kBadInput for an empty sequence or mesh, kUsage for invalid settings, kCancelled on cancel,
// kIoError if the target cannot be written.
Expected<EncodeResult> EncodeSequence(FrameSource& source, const EncoderSettings& settings,
                                      const EncodeTarget& target = {}, Progress* progress = nullptr);
// Frames in memory, stream in memory.
Expected<EncodeResult> EncodeSequence(const std::vector<Mesh>& source, const EncoderSettings& settings,
                                      Progress* progress = nullptr);

}  // namespace edmc
