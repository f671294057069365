#include "codec/metrics/frame_estimate.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "codec/core/parallel.h"
#include "codec/geometry/surface_sampling.h"
#include "codec/geometry/topology.h"

namespace edmc {

namespace {

constexpr size_t kGrain = 4096;

struct Sums {
  double sum2 = 0, max = 0;
  size_t n = 0;
};

// Distances of `points` to the surface of `to`, summed per chunk in chunk order.
Sums Distances(const std::vector<Vec3>& points, const SurfaceIndex& to) {
  std::vector<Sums> part(ChunkCount(points.size(), kGrain));
  ForEachChunk(points.size(), kGrain, [&](size_t c, size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const ClosestHit hit = to.Closest(points[i]);
      if (!hit.found()) continue;
      const double d = hit.distance;
      part[c].sum2 += d * d;
      part[c].max = std::max(part[c].max, d);
      ++part[c].n;
    }
  });
  Sums s;
  for (const Sums& p : part) s.sum2 += p.sum2, s.max = std::max(s.max, p.max), s.n += p.n;
  return s;
}

double Rms(const Sums& s) { return s.n ? std::sqrt(s.sum2 / double(s.n)) : 0; }

// The vertices that a face uses (a reconstruction's ghosts are not surface).
std::vector<Vec3> LiveVertices(const Mesh& m) {
  const std::vector<bool> used = ReferencedVertices(m);
  if (std::find(used.begin(), used.end(), false) == used.end()) return m.positions;
  std::vector<Vec3> out;
  for (size_t v = 0; v < used.size(); ++v)
    if (used[v]) out.push_back(m.positions[v]);
  return out;
}

}  // namespace

double EstimateDecodedToSource(const Mesh& decoded, const SurfaceIndex& source) {
  return Rms(Distances(LiveVertices(decoded), source));
}

FrameEstimate EstimateSurfaceError(const TriangleBvh& decoded, const TriangleBvh& source, size_t samples) {
  auto directed = [&](const Mesh& from, const TriangleBvh& to, uint64_t seed) {
    const std::vector<Vec3> points = SampleSurfacePoints(from, samples, seed);
    std::vector<Sums> part(ChunkCount(points.size(), kGrain));
    ForEachChunk(points.size(), kGrain, [&](size_t c, size_t begin, size_t end) {
      for (size_t i = begin; i < end; ++i) {
        const double d = to.Closest(points[i]).distance;
        if (!std::isfinite(d)) continue;
        part[c].sum2 += d * d, part[c].max = std::max(part[c].max, d), ++part[c].n;
      }
    });
    Sums s;
    for (const Sums& p : part) s.sum2 += p.sum2, s.max = std::max(s.max, p.max), s.n += p.n;
    return s;
  };
  FrameEstimate e;
  e.rms_decoded_to_source = Rms(directed(decoded.mesh(), source, 1));
  const Sums s = directed(source.mesh(), decoded, 2);
  e.rms_source_to_decoded = Rms(s);
  e.max_source_to_decoded = s.max;
  return e;
}

FrameEstimate EstimateFrameError(const Mesh& decoded, const SurfaceIndex& source) {
  FrameEstimate e;
  e.rms_decoded_to_source = EstimateDecodedToSource(decoded, source);
  const SurfaceIndex decoded_index(decoded);
  const Sums source_to_decoded = Distances(LiveVertices(*source.mesh), decoded_index);
  e.rms_source_to_decoded = Rms(source_to_decoded);
  e.max_source_to_decoded = source_to_decoded.max;
  return e;
}

}  // namespace edmc
