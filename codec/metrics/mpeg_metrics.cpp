// MPEG D1 / D2 on grid-sampled meshes (see mpeg_metrics.h; method.md 8).
#include "codec/metrics/mpeg_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "codec/core/parallel.h"
#include "codec/geometry/point_index.h"

namespace edmc {
namespace {

using Eigen::Vector3d;

constexpr size_t kChunk = 4096;  // fixed work unit: fixes the summation order (core/parallel.h)
// Barycentric slack: a grid node on a face's edge must not be lost to rounding on both sides.
constexpr double kEdgeSlack = 1e-12;

bool UsableFace(const Mesh& mesh, const Face& f) {
  for (uint32_t v : f)
    if (v >= mesh.positions.size() || !mesh.positions[v].allFinite()) return false;
  return true;
}

// The axis closest to the normal, ties to the lower axis (mmetric's order).
int DominantAxis(const Vector3d& n) {
  const Vector3d a = n.cwiseAbs();
  if (a.x() >= a.y() && a.x() >= a.z()) return 0;
  return a.y() >= a.z() ? 1 : 2;
}

// Grid points of one face: the lines along axis k through the grid nodes of the other two axes
// (i < j) that cross the face. On the line's own two coordinates the point is exactly the grid
// node; along k it is the barycentric blend of the corners (exact at a corner).
// Lines are kept within [-limit, lines - 1 + limit] on each axis. Adds the line-face tests to
// *tests and samples nothing (returns false) when that would pass `budget`.
bool SampleFace(const Vector3d& a, const Vector3d& b, const Vector3d& c, const SamplingGrid& g, double limit,
                uint64_t budget, uint64_t* tests, SampledCloud* out) {
  const Vector3d n = (b - a).cross(c - a);
  if (!(n.norm() > 0)) return true;
  const int k = DominantAxis(n), i = k == 0 ? 1 : 0, j = k == 2 ? 1 : 2;
  const Vec3 normal = n.normalized().cast<float>();
  const double lo_i = std::min({a[i], b[i], c[i]}), hi_i = std::max({a[i], b[i], c[i]});
  const double lo_j = std::min({a[j], b[j], c[j]}), hi_j = std::max({a[j], b[j], c[j]});
  auto first = [&](double lo, int axis) { return std::max(-limit, std::ceil((lo - g.origin[axis]) / g.step)); };
  auto last = [&](double hi, int axis) { return std::min(limit + double(g.lines - 1), std::floor((hi - g.origin[axis]) / g.step)); };
  const double u0 = first(lo_i, i), u1 = last(hi_i, i), v0 = first(lo_j, j), v1 = last(hi_j, j);
  if (u1 < u0 || v1 < v0) return true;
  *tests += uint64_t(u1 - u0 + 1) * uint64_t(v1 - v0 + 1);
  if (*tests > budget) return false;
  // Twice the signed area of the projection: nonzero, since axis k carries the largest component.
  const double det = (b[i] - a[i]) * (c[j] - a[j]) - (c[i] - a[i]) * (b[j] - a[j]);
  for (double u = u0; u <= u1; ++u) {
    const double qi = g.origin[i] + u * g.step;
    for (double v = v0; v <= v1; ++v) {
      const double qj = g.origin[j] + v * g.step;
      const double wb = ((qi - a[i]) * (c[j] - a[j]) - (c[i] - a[i]) * (qj - a[j])) / det;
      const double wc = ((b[i] - a[i]) * (qj - a[j]) - (qi - a[i]) * (b[j] - a[j])) / det;
      const double wa = 1 - wb - wc;
      if (wa < -kEdgeSlack || wb < -kEdgeSlack || wc < -kEdgeSlack) continue;
      Vector3d p;
      p[i] = qi;
      p[j] = qj;
      p[k] = wa * a[k] + wb * b[k] + wc * c[k];
      out->points.push_back(p.cast<float>());
      out->normals.push_back(normal);
    }
  }
  return true;
}

// Merges points with identical coordinates (mean normal, renormalised) and leaves the cloud in
// lexicographic order, whatever order the points were found in.
void MergeDuplicates(SampledCloud* cloud) {
  std::vector<uint32_t> order(cloud->points.size());
  std::iota(order.begin(), order.end(), 0u);
  auto less = [&](uint32_t x, uint32_t y) {
    const Vec3 &p = cloud->points[x], &q = cloud->points[y];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return x < y;
  };
  std::sort(order.begin(), order.end(), less);
  SampledCloud merged;
  merged.points.reserve(order.size());
  merged.normals.reserve(order.size());
  for (size_t s = 0; s < order.size();) {
    const Vec3& p = cloud->points[order[s]];
    Vec3 sum = Vec3::Zero();
    size_t e = s;
    for (; e < order.size() && cloud->points[order[e]] == p; ++e) sum += cloud->normals[order[e]];
    const float len = sum.norm();
    merged.points.push_back(p);
    merged.normals.push_back(len > 0 ? Vec3(sum / len) : Vec3::Zero());
    s = e;
  }
  *cloud = std::move(merged);
}

struct Sums {
  double d1 = 0, d2 = 0;
};

}  // namespace

SamplingGrid MakeSamplingGrid(const Aabb& box, int grid_size) {
  SamplingGrid g;
  if (!box.valid() || grid_size < 2) return g;
  const double side = box.extent().cast<double>().maxCoeff();
  if (!(side > 0) || !std::isfinite(side)) return g;
  g.origin = box.min.cast<double>();
  g.step = side / double(grid_size - 1);
  g.lines = grid_size;
  return g;
}

Expected<SampledCloud> SampleOnGrid(const Mesh& mesh, const SamplingGrid& grid, bool include_vertices,
                                    uint64_t max_tests) {
  SampledCloud cloud;
  std::vector<bool> used(mesh.positions.size(), false);
  uint64_t tests = 0;
  for (const Face& f : mesh.faces) {
    if (!UsableFace(mesh, f)) continue;
    for (uint32_t v : f) used[v] = true;
    if (grid.step > 0 && !SampleFace(mesh.positions[f[0]].cast<double>(), mesh.positions[f[1]].cast<double>(),
                                      mesh.positions[f[2]].cast<double>(), grid, double(grid.lines), max_tests, &tests,
                                      &cloud))
      return BadInput("sampling for D1/D2 needs more than " + std::to_string(max_tests) +
                      " grid tests: faces far larger than the sequence's box (a smaller --mpeg-grid helps)");
  }
  if (include_vertices) {
    const std::vector<Vec3> normals = VertexNormals(mesh);
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      if (!used[v]) continue;
      cloud.points.push_back(mesh.positions[v]);
      cloud.normals.push_back(normals[v]);
    }
  }
  MergeDuplicates(&cloud);
  return cloud;
}

double MpegPeak(const MpegOptions& o) {
  if (o.peak > 0) return o.peak;
  if (!o.box.valid()) return 0;
  const Eigen::Vector3d extent = o.box.extent().cast<double>();
  return o.peak_rule == MpegOptions::PeakRule::kDiagonal ? extent.norm() : extent.maxCoeff();
}

double GeometryPsnr(double mse, double peak) {
  if (!(peak > 0)) return 0;
  if (mse <= 0) return kMaxPsnr;
  return std::min(kMaxPsnr, 10 * std::log10(3 * peak * peak / mse));
}

MpegDirected DirectedMpegError(const SampledCloud& a, const SampledCloud& b, int threads) {
  MpegDirected r;
  r.points = a.points.size();
  if (a.points.empty()) return r;
  if (b.points.empty()) {
    r.d1 = r.d2 = std::numeric_limits<double>::infinity();
    return r;
  }
  const PointIndex index(b.points);
  std::vector<Sums> parts(ChunkCount(a.points.size(), kChunk));
  auto work = [&] {
    ForEachChunk(a.points.size(), kChunk, [&](size_t c, size_t begin, size_t end) {
      Sums s;
      for (size_t p = begin; p < end; ++p) {
        const uint32_t nearest = index.Nearest(a.points[p]);
        const Vector3d e = (a.points[p] - b.points[nearest]).cast<double>();
        const Vector3d n = b.normals[nearest].cast<double>();
        const double d1 = e.squaredNorm();
        const double along = e.dot(n);
        s.d1 += d1;
        s.d2 += n.squaredNorm() > 0 ? along * along : d1;  // no normal: pc_error counts D1
      }
      parts[c] = s;
    });
  };
  if (threads > 0) RunWithThreads(threads, work);
  else work();
  Sums total;
  for (const Sums& s : parts) {  // chunk order: the same sums for any thread count
    total.d1 += s.d1;
    total.d2 += s.d2;
  }
  r.d1 = total.d1 / double(r.points);
  r.d2 = total.d2 / double(r.points);
  return r;
}

Expected<MpegFrameError> CompareFramesMpeg(const Mesh& source, const Mesh& decoded, const MpegOptions& o) {
  MpegOptions frame = o;
  if (!frame.box.valid()) frame.box = BoundingBox(source);
  const SamplingGrid grid = MakeSamplingGrid(frame.box, frame.grid_size);
  Expected<SampledCloud> s = SampleOnGrid(source, grid, frame.include_vertices, o.max_grid_tests);
  if (!s.ok()) return s.status().WithContext("source");
  Expected<SampledCloud> d = SampleOnGrid(decoded, grid, frame.include_vertices, o.max_grid_tests);
  if (!d.ok()) return d.status().WithContext("decoded");
  MpegFrameError e;
  e.source_to_decoded = DirectedMpegError(*s, *d, o.threads);
  e.decoded_to_source = DirectedMpegError(*d, *s, o.threads);
  e.d1_mse = std::max(e.source_to_decoded.d1, e.decoded_to_source.d1);
  e.d2_mse = std::max(e.source_to_decoded.d2, e.decoded_to_source.d2);
  const double peak = MpegPeak(frame);
  e.d1_psnr = GeometryPsnr(e.d1_mse, peak);
  e.d2_psnr = GeometryPsnr(e.d2_mse, peak);
  return e;
}

MpegSummary SummarizeMpeg(const std::vector<MpegFrameError>& frames, const MpegOptions& o) {
  MpegSummary s;
  s.peak = MpegPeak(o);
  s.grid_size = o.grid_size;
  if (frames.empty()) return s;
  for (const MpegFrameError& f : frames) {
    s.d1_psnr += f.d1_psnr;
    s.d2_psnr += f.d2_psnr;
    s.d1_mse += f.d1_mse;
    s.d2_mse += f.d2_mse;
  }
  const double n = double(frames.size());
  s.d1_psnr /= n;
  s.d2_psnr /= n;
  s.d1_mse /= n;
  s.d2_mse /= n;
  return s;
}

}  // namespace edmc
