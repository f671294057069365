// The field's geometry distortion (method.md 8): MPEG's D1 (point-to-point) and D2
// (point-to-plane) mean squared errors and their PSNR, as MPEG's pc_error (mpeg-pcc-dmetric,
// Tian et al., "Geometric distortion metrics for point cloud compression", ICIP 2017) computes
// them, on point clouds sampled from both meshes the way V-DMC's test model samples them for
// its metrics (mmetric `sample --mode grid --useNormal`, grid size 1024 over the sequence's
// bounding box). docs/results_issue18.md gives the definitions and the cross-check against
// scripts/mpeg_check.py.
//
// Sampling (SampleOnGrid): a regular grid of step h = (largest side of the box) / (grid - 1)
// from the box's min corner. For each face, the grid lines parallel to the axis closest to its
// normal are intersected with it; each hit is a point carrying the face's unit normal. The
// mesh's vertices are added too (area-weighted vertex normals), so a face too small for any
// grid line still leaves a point. Points with identical coordinates are merged into one whose
// normal is the mean (pc_error's dropDuplicates 2).
//
// Per direction A -> B (pc_error's "loop over A, use normals on B"): for every point a of A its
// nearest point b of B; D1 = mean |a - b|^2, D2 = mean ((a - b) . n_b)^2, n_b the normal of b
// (from B's own mesh, as mmetric does since 1.1.2). A zero normal counts its D1 term. Ties
// between equally near points take the one the k-d tree meets first (pc_error averages them).
// Symmetric = the larger of the two directions' MSE; PSNR = 10 log10(3 p^2 / MSE), p the peak.
//
// Determinism: sampling is sequential; distances are summed per fixed chunk and the chunks
// added in order, so every figure is bit-identical for any thread count.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/core/status.h"
#include "codec/geometry/mesh.h"

namespace edmc {

// pc_error and mmetric report identical clouds (MSE 0) as this PSNR rather than infinity.
inline constexpr double kMaxPsnr = 999.99;
inline constexpr int kDefaultMpegGrid = 1024;  // V-DMC's CTC (gridSize in its mmetric.cfg)

struct SamplingGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double step = 0;  // 0: no grid (an empty or flat box)
  int lines = 0;     // grid nodes along the box's largest side
};
// The grid over `box` with `grid_size` (>= 2) lines along its largest side.
SamplingGrid MakeSamplingGrid(const Aabb& box, int grid_size);

struct SampledCloud {
  std::vector<Vec3> points;
  std::vector<Vec3> normals;  // unit length (or zero), one per point
};
// Grid points on every face plus (include_vertices) the vertices faces use, duplicates merged,
// in lexicographic (x, y, z) order. Faces with an out-of-range index, a non-finite corner or no
// area add no grid point; a node on an edge belongs to the face (barycentric slack 1e-12).
// Grid lines are taken within the grid's box grown by its size on every side (surface farther
// out still counts its vertices), and kBadInput comes back when a mesh would need more than
// `max_tests` line-face tests (faces far larger than the box; a frame at grid 1024 needs ~1e6).
inline constexpr uint64_t kMaxGridTests = uint64_t(1) << 28;
Expected<SampledCloud> SampleOnGrid(const Mesh& mesh, const SamplingGrid& grid, bool include_vertices = true,
                                    uint64_t max_tests = kMaxGridTests);

struct MpegOptions {
  int grid_size = kDefaultMpegGrid;
  Aabb box;           // the grid's box: the source sequence's; invalid = each source frame's own
  double peak = 0;    // PSNR peak; <= 0 = from the box by `peak_rule`
  // V-DMC's test model takes the largest side of the sequence's box (its mmetric.cfg
  // `srcmaxbblen`); mmetric's own default (compare --resolution 0) is the box's diagonal.
  enum class PeakRule : uint8_t { kLargestSide, kDiagonal };
  PeakRule peak_rule = PeakRule::kLargestSide;
  bool include_vertices = true;
  int threads = 0;    // 0 = the caller's thread scope (core/parallel.h)
  uint64_t max_grid_tests = kMaxGridTests;  // per mesh (SampleOnGrid)
};

// The peak `o` implies: o.peak, or o.box's largest side or diagonal (0 if the box is invalid).
double MpegPeak(const MpegOptions& o);
// 10 log10(3 peak^2 / mse); kMaxPsnr when mse is 0, 0 when peak is 0.
double GeometryPsnr(double mse, double peak);

// Mean squared errors of one direction.
struct MpegDirected {
  double d1 = 0, d2 = 0;
  uint64_t points = 0;  // points of the cloud looped over
};
// A -> B with the normals of B. Zero points in A gives zeros; no point in B gives +infinity.
MpegDirected DirectedMpegError(const SampledCloud& a, const SampledCloud& b, int threads = 0);

struct MpegFrameError {
  MpegDirected source_to_decoded, decoded_to_source;
  double d1_mse = 0, d2_mse = 0;    // max of the two directions
  double d1_psnr = 0, d2_psnr = 0;  // with the peak of the options
};
// Samples both meshes on the grid of o.box (or of the source's box) and compares them.
// kBadInput from SampleOnGrid.
Expected<MpegFrameError> CompareFramesMpeg(const Mesh& source, const Mesh& decoded, const MpegOptions& o);

// A sequence as pc_error's callers report it: the mean over frames of each frame's PSNR (and of
// its symmetric MSE).
struct MpegSummary {
  double peak = 0;
  int grid_size = 0;
  double d1_psnr = 0, d2_psnr = 0, d1_mse = 0, d2_mse = 0;
};
MpegSummary SummarizeMpeg(const std::vector<MpegFrameError>& frames, const MpegOptions& o);

}  // namespace edmc
