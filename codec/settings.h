// One settings struct for the whole encoder, filled by CLI flags and studio widgets alike.
#pragma once

#include <string>

#include "codec/deform/solver.h"
#include "codec/core/format.h"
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
  bool vertex_errors = true; // per-vertex distance of each reconstruction to its source (studio)
  // Drift control (method.md 7, beyond the paper): a P-frame whose RMS vertex-to-source
  // distance passes this fraction of the bbox diagonal is re-coded as an I-frame that starts a
  // new GoF. 0 turns it off (fixed GoFs, as in the paper).
  float max_drift_over_diag = 0;
};

Status ValidateSettings(const EncoderSettings& s);

}  // namespace edmc
