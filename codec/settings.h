// One settings struct for the whole encoder, filled by CLI flags and studio widgets alike.
#pragma once

#include <string>

#include "codec/deform/solver.h"
#include "codec/core/format.h"
#include "codec/geometry/mesh.h"
#include "codec/iframe/draco_iframe.h"
#include "codec/core/status.h"

namespace edmc {

struct EncoderSettings {
  int gof_size = 10;         // frames per GoF: one I-frame, gof_size - 1 P-frames
  bool intra_only = false;   // every frame an I-frame (the Draco all-intra baseline)
  IFrameSettings iframe;     // --qp, --level
  int nodes = 150;           // key nodes per GoF (uniform layout, method.md 3)
  int binding_q = 4;         // nearest nodes per vertex
  format::RtCoding rt_coding = format::RtCoding::kHuffmanFloat;
  // kQuantizedAdaptive steps: rotation in radians, translation relative to the sequence's bbox
  // diagonal (so the setting means the same in metres and in odd units).
  float rotation_step = 1.0f / 4096;
  float translation_step_over_diag = 1.0f / 65536;
  SolverOptions solver;
  bool warm_start = true;    // start each P-frame's solve from the previous P-frame's R, T
  int threads = 0;           // worker threads (0 = every core); the output is the same for any value
  // Segments (closed GOPs): every segment_frames frames a GoF starts that inherits nothing (no
  // node set, tables or state), so shards cut there encode independently and join byte for
  // byte (edmc concat). 0 = one segment.
  int segment_frames = 300;
  uint32_t first_frame = 0;  // position of the first coded frame in the source (--frames A:...)
  // The bounding box every bbox-relative step derives from; empty = measured over the source.
  // Shards of one capture must share it (--bbox-from).
  Aabb bbox;
  bool keep_frames = true;   // keep every reconstructed frame in the result (studio, tests)
  bool vertex_errors = true; // per-vertex distance of each reconstruction to its source (studio)
  // Drift control (method.md 7, beyond the paper): a P-frame whose RMS vertex-to-source
  // distance passes this fraction of the bbox diagonal is re-coded as an I-frame that starts a
  // new GoF. 0 turns it off (fixed GoFs, as in the paper).
  float max_drift_over_diag = 0;
};

Status ValidateSettings(const EncoderSettings& s);

}  // namespace edmc
