// One settings struct for the whole encoder, filled by CLI flags and studio widgets alike.
#pragma once

#include <cmath>
#include <string>

#include "codec/deform/admm_settings.h"
#include "codec/deform/solver.h"
#include "codec/core/format.h"
#include "codec/geometry/mesh.h"
#include "codec/iframe/draco_iframe.h"
#include "codec/core/status.h"
#include "codec/io/frame_source.h"
#include "codec/patch/face_mask.h"
#include "codec/stream/stream.h"

namespace edmc {

struct EncoderSettings {
  int gof_size = 10;         // frames per GoF: one I-frame, gof_size - 1 P-frames
  bool intra_only = false;   // every frame an I-frame (the Draco all-intra baseline)
  IFrameSettings iframe;     // --qp, --level
  int nodes = 150;           // key nodes per GoF (the target count of the optimised layout)
  // > 0: refuse (kUsage) more nodes than this share of the smallest frame's vertices, checked
  // when the encoder measures the sequence. The CLI sets 1/4 (docs/hardening.md); 0 = no limit.
  double max_node_share = 0;
  // Where the key nodes go (method.md 5): farthest-point sampling (uniform), a mesh
  // simplification's vertices (simplify), or the ADMM optimiser against the GoF's key frame.
  enum class NodeLayout : uint8_t { kUniform, kSimplify, kAdmm };
  NodeLayout node_layout = NodeLayout::kUniform;
  double lambda = 0;         // admm: the price of one node (stop when every removal costs more); 0 = none
  AdmmSettings admm;         // admm: the removal schedule (--admm-schedule) and the cost's terms
  // The first vertex of farthest-point sampling (uniform, and admm's dense start): 0 = the vertex
  // nearest the bbox centre; other seeds give equally uniform layouts (edmc-bench layouts
  // measures layouts over several). Nodes are sent as indices: the decoder does not need it.
  int node_seed = 0;
  // The key frame the optimiser fits (paper Fig. 1): the GoF's middle frame, or the one whose
  // source lies farthest from the decoded I-frame.
  enum class KeyFrame : uint8_t { kMiddle, kFarthest };
  KeyFrame key_frame = KeyFrame::kMiddle;
  // Node-set reuse (method.md 2): a GoF may take the previous GoF's nodes, carried onto its
  // I-frame (no indices sent, no optimisation run), for up to node_reuse - 1 GoFs after a fresh
  // set, never across a segment start. With the admm layout a carried set is kept only while it
  // predicts the key frame within reuse_tolerance of the last fresh set. 0 = never.
  int node_reuse = 0;
  float reuse_tolerance = 1.05f;
  int binding_q = 4;         // nearest nodes per vertex
  // Adaptive by default: at the same error it costs 0.7 bpvf less than the paper's Huffman over
  // float32 on tvm/dancer and 1.7 less on samba (docs/results.md, issue 3).
  format::RtCoding rt_coding = format::RtCoding::kQuantizedAdaptive;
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
  // Drift control and safety net (method.md 7, beyond the paper): a P-frame whose RMS
  // vertex-to-source distance passes this fraction of the bbox diagonal is re-coded as an I-frame
  // that starts a new GoF. The default, 1%, only catches a prediction that failed outright; 0
  // turns it off (fixed GoFs, as in the paper).
  float max_drift_over_diag = 0.01f;

  // Residuals (method.md 7): per-vertex corrections along the normal after each prediction.
  enum class Residual : uint8_t { kOff, kAuto, kStep };
  Residual residual = Residual::kAuto;  // kAuto: the step of the I-frames' position quantisation
  float residual_step_over_diag = 0;    // kStep: the step as a fraction of the bbox diagonal
  float residual_rounding = 1.0f / 3;   // dead zone (residual/residual.h)
  // Tangential residuals (residual/tangential.h, issue 23): after the normal value, the offset
  // to the closest source point in the vertex's tangent plane, at tangential_step_factor times
  // the normal step with the same dead zone, so only vertices that slid by more than
  // (1 - rounding) tangential steps send a value (--tangential off|on, --tangential-step F).
  bool tangential = false;
  float tangential_step_factor = 2.0f;
  // Mode decision (with residuals), as a video encoder's: a P-frame is kept when its error plus
  // lambda times its rate is no more than the I-frame's, D_P + lambda R_P <= D_I + lambda R_I
  // (errors from the encoder's estimate, rates in bits per vertex), else the frame becomes an
  // I-frame that starts a new GoF. lambda = rd_slope * D_I is the slope of Draco's own
  // rate-distortion curve at the I-frames' qp: its error halves for every ~2.6 bits per vertex
  // more (dancer, qp 8-12), so ln 2 / 2.6 = 0.27 for errors measured at the vertices. The
  // estimate now samples the surfaces (both directions, method.md 7), which weighs P-frames'
  // drift against the I-frame's error differently: 0.4 keeps the I/P decisions of samba and
  // cesiumman where they were (samba 2.988 bpvf at 1.372e-4 vs 2.983 at 1.373e-4 before).
  bool mode_decision = true;
  float rd_slope = 0.4f;
  // Quality target (--max-error, a fraction of the bbox diagonal; 0 = off), like a video
  // encoder's constant quality: every frame's symmetric METRO RMS stays at most this. The
  // encoder picks each P-frame's residual step (the largest that meets it), codes a frame as an
  // I-frame when no step does or when that is cheaper, and raises an I-frame's qp (up to
  // kMaxTargetQp) until it meets it. Needs residuals.
  float max_error_over_diag = 0;
  static constexpr int kMaxTargetQp = 16;

  // Reconstructions that follow the capture (method.md 7, issue 16): after its residuals a
  // P-frame's reconstruction may be refined (midpoint subdivision with displacements, RFIN),
  // lose faces that lie off the source (DELF) and gain a patch of the source surface it does
  // not cover (PTCH); the next frame is predicted from the result. Each is sent when the frame's
  // D + lambda R says it pays (the mode decision's lambda), and the live vertices stay at most
  // VertexGrowth() times the source frame's.
  bool patches = true;           // --patches auto|off: deleted faces and topology patches
  int refine_levels = 1;         // --refine auto|off|N: at most N levels of subdivision (0 = off)
  // --patches always, --refine always: sent wherever found, without weighing D + lambda R.
  bool patches_always = false, refine_always = false;
  // A source vertex farther than this fraction of the bbox diagonal from the reconstruction is
  // uncovered (--patch-threshold). 0 = follow the quality knob: kPatchThresholdAtQp11 at qp 11,
  // times QualityScale() (issue 23). 1.2e-3 on dancer at qp 11: at 4e-4 patches chase the
  // decimation noise of the capture (cost 18-30 bits per vertex for little error), at 2e-3
  // they miss arms.
  float patch_threshold_over_diag = 0;
  // A reconstructed face whose centroid is farther than this from the source is off it and
  // deleted (--delete-threshold; 0 = kDeleteThresholdAtQp11 times QualityScale()). The centroid
  // rule at 2e-3 measured best on dancer at qp 11: deleting faces with any far vertex, or at
  // smaller distances, opens holes the patches do not close.
  float delete_threshold_over_diag = 0;
  static constexpr float kPatchThresholdAtQp11 = 1.2e-3f, kDeleteThresholdAtQp11 = 2e-3f;
  OffSurfaceRule deletion_rule = OffSurfaceRule::kCentroid;
  float max_vertex_growth = 0;  // --vertex-growth; 0 = auto (VertexGrowth(): 2)
  bool Edits() const { return patches || refine_levels > 0; }

  // The one quality knob (issue 23): --qp sets the I-frames' step, and with it every P-frame
  // step (residuals and refinement take the I-frames' step, `auto`) and threshold. The edit
  // thresholds scale by sqrt(2) per qp, half as fast as the step: measured on dancer at qp 12,
  // thresholds halved (the step's rate) gave 6.75 bpvf at 1.85e-4 and sqrt(2) 6.44 at 1.90e-4,
  // against 7.29 at 1.82e-4 with one I-frame more when they stay at their qp-11 values.
  float QualityScale() const { return std::pow(2.0f, 0.5f * float(11 - iframe.qp)); }
  float PatchThreshold() const {
    return patch_threshold_over_diag > 0 ? patch_threshold_over_diag : kPatchThresholdAtQp11 * QualityScale();
  }
  float DeleteThreshold() const {
    return delete_threshold_over_diag > 0 ? delete_threshold_over_diag : kDeleteThresholdAtQp11 * QualityScale();
  }
  // The vertex rule and the refinement's reach do NOT follow the knob: from qp 12 up, refinement
  // wherever found within 3x the source's vertices lifts the captures (dancer, basketball: METRO
  // BD-rate against Draco qp 8..12 -62.3% / -65.6% over 63% / 65% of Draco's quality interval,
  // against -70.1% / -70.6% over 45% / 51%), but on the fixed topologies it only costs: samba
  // (20 frames) 3.72 bpvf at 7.8e-5 against 3.05 at 5.8e-5, cesiumman 16.7 at 7.4e-5 (most
  // frames I) against 6.0 at 1.5e-4 (docs/results.md, issue 23). It stays an explicit choice:
  // --refine always --vertex-growth 3.
  float VertexGrowth() const { return max_vertex_growth > 0 ? max_vertex_growth : 2.0f; }
  bool RefineEverywhere() const { return refine_levels > 0 && refine_always; }
};

Status ValidateSettings(const EncoderSettings& s);

// EncoderSettings::NodeLayout numbers its layouts as the stream does (the encoder writes
// format::NodeLayout(s.node_layout)), so one name table serves both.
inline const char* NodeLayoutName(EncoderSettings::NodeLayout l) { return format::NodeLayoutName(format::NodeLayout(l)); }
// The settings against the measured sequence: kUsage when --nodes passes max_node_share of the
// smallest frame's vertex count.
Status ValidateSettingsFor(const EncoderSettings& s, const SequenceExtent& extent);

// The sequence header an encode with these settings writes, for a sequence of `frames` frames in
// `bbox` (the R/T steps only in the quantised mode; the translation step relative to the diagonal).
SequenceHeader SequenceHeaderFor(const EncoderSettings& s, const Aabb& bbox, size_t frames);

// The paper's codec: no residuals, fixed GoFs (no drift control, safety net or mode decision),
// the I-frame's connectivity for the whole GoF (no refinement, patches or deleted faces), R/T as
// float32 under two Huffman codes.
inline EncoderSettings PaperSettings() {
  EncoderSettings s;
  s.residual = EncoderSettings::Residual::kOff;
  s.patches = false;
  s.refine_levels = 0;
  s.max_drift_over_diag = 0;
  s.mode_decision = false;
  s.rt_coding = format::RtCoding::kHuffmanFloat;
  return s;
}

}  // namespace edmc
