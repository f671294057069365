#include "codec/metrics/frame_estimate.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "codec/core/parallel.h"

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

}  // namespace

double EstimateDecodedToSource(const Mesh& decoded, const SurfaceIndex& source) {
  return Rms(Distances(decoded.positions, source));
}

FrameEstimate EstimateFrameError(const Mesh& decoded, const SurfaceIndex& source) {
  FrameEstimate e;
  e.rms_decoded_to_source = EstimateDecodedToSource(decoded, source);
  const SurfaceIndex decoded_index(decoded);
  const Sums source_to_decoded = Distances(source.mesh->positions, decoded_index);
  e.rms_source_to_decoded = Rms(source_to_decoded);
  e.max_source_to_decoded = source_to_decoded.max;
  return e;
}

}  // namespace edmc
