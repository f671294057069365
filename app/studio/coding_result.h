// What the studio shows of one coded sequence: the reconstruction frame by frame (from the
// encoder's closed loop or from decoding a .edm), its errors against the source, the rate, and
// per-GoF overlays (control regions) prepared off the UI thread.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "codec/core/progress.h"
#include "codec/encoder.h"
#include "codec/metrics/metro.h"
#include "codec/settings.h"

namespace edmc::studio {

// Per GoF: what each vertex of its reconstructed frames belongs to (method.md 3, control regions).
struct GofOverlay {
  std::vector<int32_t> dominant;                 // per vertex: node with the largest weight
  std::vector<float> tints;                      // per vertex: sRGB of the dominant node's colour
  std::vector<std::vector<uint32_t>> regions;    // per node: vertices it moves (non-zero weight)
};

// The worst point of a frame: the vertex farthest from the other surface, over both directions
// (its Hausdorff point, as far as vertices tell): a decoded vertex far from the source
// (decoded_to_source: surface that should not be there) or a source vertex far from the decoded
// surface (source_to_decoded: missing surface).
struct WorstPoint {
  bool valid = false;
  bool on_source = false;  // a source vertex (source_to_decoded), else a decoded one
  uint32_t vertex = 0;     // in the source frame or in M'_t
  float distance = 0;
  Vec3 position = Vec3::Zero();
};

struct CodingResult {
  std::string label;                   // "GoF 10, 150 nodes, qp 10" or "decoded x.edm"
  std::vector<EncodedFrame> frames;    // vertex_error empty when there is no source to compare
  std::vector<std::shared_ptr<const GofOverlay>> overlay;  // per frame; null without key nodes
  std::vector<FrameError> frame_errors;  // METRO per frame; empty if not evaluated
  SequenceError summary;
  bool evaluated = false;
  uint64_t stream_bytes = 0;
  uint64_t source_vertices = 0;
  double encode_seconds = -1;  // -1: not known (decoded from a file)
  double decode_seconds = -1;
  double evaluate_seconds = -1;
  bool from_encoder = false;
  EncoderSettings settings;    // what made it (for a decoded stream: what its header says)

  // Heatmap scales: per frame a robust maximum of the vertex errors (98th percentile), and the
  // same over all frames together (the default, fixed, range: one bad frame does not wash out
  // the others, and the drift along a GoF shows as the colours warm up).
  std::vector<float> frame_error_scale;
  float sequence_error_scale = 0;
  // Per frame, per key node: the RMS of the vertex errors over its control region (drift
  // inspection); empty rows for frames without key nodes or errors.
  std::vector<std::vector<float>> region_rms;
  // Per frame: the vertex error with a sign, + outside the source surface, - inside (the side of
  // the closest source triangle's face normal); empty when not computed.
  std::vector<std::vector<float>> signed_error;
  // Per frame: the vertex error of the prediction GT(M'_{t-1}) before its residuals were added
  // (EncodedFrame::predicted, same vertices as the mesh); empty for frames without residuals.
  std::vector<std::vector<float>> predicted_error;
  // Per frame: the distance of each vertex of the SOURCE frame M_t to the decoded surface M'_t
  // (source_to_decoded: large where the reconstruction misses surface the capture has); empty
  // when there is no source.
  std::vector<std::vector<float>> source_error;
  // Per frame: the worst point over both directions (invalid without errors).
  std::vector<WorstPoint> worst;
  double job_seconds = -1;      // the whole job that made it: coding, decoding, measuring
  double heatmap_seconds = -1;  // of it, the per-vertex heatmaps (both directions, signed)

  int frame_count() const { return int(frames.size()); }
  int pframe_count() const;
  double bpvf() const { return source_vertices ? 8.0 * double(stream_bytes) / double(source_vertices) : 0; }
};

// Control regions and their tints for one GoF model.
GofOverlay MakeGofOverlay(const GofModel& model, size_t vertex_count);

// Fills overlay (one GofOverlay per distinct model, shared by its frames), the heatmap scales
// (over the errors after and before the residuals and on the source together: one scale for
// all, so switching between them compares by colour), the region RMS and the worst point of
// every frame (on the source side too when `source` is given).
void PrepareDerivedData(CodingResult* result, const std::vector<Mesh>* source = nullptr);
// The worst point of frame t over the directions known (source: the source frame, or null).
WorstPoint WorstPointOf(const CodingResult& result, size_t t, const Mesh* source);

// The per-vertex heatmaps against the source frames, one BVH of each surface per frame:
// vertex_error (decoded_to_source, if the encoder did not fill it), signed_error (its side of the
// source surface), predicted_error (the prediction before its residuals) and source_error
// (source_to_decoded, on the source's vertices). Frames without a source frame are left empty.
// Reports Stage::kEvaluating frame i of F with Progress::iteration = kHeatmapPass (the second
// measuring pass, after METRO); false if cancelled.
inline constexpr int kHeatmapPass = 1;
bool ComputeHeatmaps(const std::vector<Mesh>& source, CodingResult* result, Progress* progress = nullptr);

// The 98th percentile of the finite values (0 for none): the heatmap's upper end ignores the
// few outliers (a stray sliver of the capture) that would wash out everything else.
float RobustMax(const std::vector<float>& values);

}  // namespace edmc::studio
