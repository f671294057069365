// Surface distortion between meshes that share no vertices or connectivity: METRO-style
// sampled point-to-surface distances (method.md section 8; Cignoni, Rocchini, Scopigno,
// "Metro: measuring error on simplified surfaces", Computer Graphics Forum 17(2), 1998), and the
// paper's sequence RMSE. Distances are in the meshes' units.
//
// Determinism: samples come from SampleSurface (fixed seed -> same points everywhere); the work
// is cut into fixed chunks whose partial sums are added in chunk order, so every result is
// bit-identical for any `threads` value.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/geometry/bvh.h"
#include "codec/geometry/mesh.h"

namespace edmc {

struct MetricOptions {
  int samples_per_face = 10;  // samples on `from` = samples_per_face * its face count (>= 1)
  uint64_t seed = 1;
  int threads = 0;  // 0 = the caller's thread scope (core/parallel.h: every core by default)
};

// Statistics of the distances from the samples of one surface to another.
struct DirectedError {
  double rms = 0, mean = 0, max = 0;
  size_t samples = 0;
};

// Samples on `from`, exact distance of each to the surface `to`. `from` without area gives
// samples = 0 and zeros; `to` without usable triangles gives +infinity in rms, mean and max.
DirectedError DirectedSurfaceError(const Mesh& from, const TriangleBvh& to,
                                   const MetricOptions& o = {});

struct FrameError {
  double rms_source_to_decoded = 0;    // source -> decoded  e(M_t, M'_t)
  double rms_decoded_to_source = 0;    // decoded -> source  e(M'_t, M_t)
  double rms_sym = 0;    // max of the two
  double hausdorff = 0;  // max distance over both directions (over the samples)
};

// Both directions between a source frame and its reconstruction. Builds a BVH of each mesh.
FrameError CompareFrames(const Mesh& source, const Mesh& decoded, const MetricOptions& o = {});
// The same with trees the caller already has (samples are taken on each tree's mesh()).
FrameError CompareFrames(const TriangleBvh& source, const TriangleBvh& decoded,
                         const MetricOptions& o = {});

struct SequenceError {
  double rmse_seq = 0;   // (1/F) * max(sum_t e(M_t,M'_t), sum_t e(M'_t,M_t))  (method.md 8)
  double hausdorff = 0;  // max over frames
  double diag = 0;       // bounding-box diagonal of the whole source sequence
  double rmse_seq_over_diag = 0, hausdorff_over_diag = 0;  // 0 when diag <= 0
};

// Summary of per-frame errors. No frames gives zeros (with `diag` kept).
SequenceError SummarizeSequence(const std::vector<FrameError>& frames, double diag);

// Diagonal of the bounding box of all positions of all frames (0 for no vertices), the `diag`
// that SummarizeSequence expects.
double SequenceDiagonal(const std::vector<Mesh>& frames);

// Distance from each vertex of `from` to the surface `to` (the studio's error heatmap);
// +infinity for a non-finite vertex, and for every vertex when `to` has no usable triangle.
std::vector<float> VertexDistances(const Mesh& from, const TriangleBvh& to, int threads = 0);

}  // namespace edmc
