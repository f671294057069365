// METRO-style surface metrics (see metrics.h; method.md section 8).
#include "codec/metrics/metro.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "codec/core/parallel.h"
#include "codec/geometry/surface_sampling.h"

namespace edmc {
namespace {

// Fixed work unit. Results are combined per chunk in chunk order, so the chunk size (not the
// thread count) fixes the summation order.
constexpr size_t kChunk = 4096;

// Runs fn(chunk, begin, end) over the fixed chunks of [0, n) with `threads` threads (0 = the
// caller's scope, core/parallel.h). Results are written per chunk and combined in chunk order.
template <typename Fn>
void ForEachChunk(size_t n, int threads, const Fn& fn) {
  if (threads <= 0) return edmc::ForEachChunk(n, kChunk, fn);
  RunWithThreads(threads, [&] { edmc::ForEachChunk(n, kChunk, fn); });
}

struct Partial {
  double sum2 = 0, sum = 0, max = 0;
};

DirectedError Combine(const std::vector<Partial>& parts, size_t samples) {
  DirectedError e;
  e.samples = samples;
  if (samples == 0) return e;
  Partial total;
  for (const Partial& p : parts) {  // chunk order: independent of the thread count
    total.sum2 += p.sum2;
    total.sum += p.sum;
    total.max = std::max(total.max, p.max);
  }
  e.rms = std::sqrt(total.sum2 / double(samples));
  e.mean = total.sum / double(samples);
  e.max = total.max;
  return e;
}

}  // namespace

DirectedError DirectedSurfaceError(const Mesh& from, const TriangleBvh& to,
                                   const MetricOptions& o) {
  std::vector<Vec3> samples = SampleSurface(from, o.samples_per_face, o.seed);
  std::vector<Partial> parts((samples.size() + kChunk - 1) / kChunk);
  ForEachChunk(samples.size(), o.threads, [&](size_t c, size_t begin, size_t end) {
    Partial p;
    for (size_t i = begin; i < end; ++i) {
      double d = to.Closest(samples[i]).distance;  // +inf when `to` is empty
      p.sum2 += d * d;
      p.sum += d;
      p.max = std::max(p.max, d);
    }
    parts[c] = p;
  });
  return Combine(parts, samples.size());
}

FrameError CompareFrames(const TriangleBvh& source, const TriangleBvh& decoded,
                         const MetricOptions& o) {
  const DirectedError source_to_decoded = DirectedSurfaceError(source.mesh(), decoded, o);
  const DirectedError decoded_to_source = DirectedSurfaceError(decoded.mesh(), source, o);
  FrameError e;
  e.rms_source_to_decoded = source_to_decoded.rms;
  e.rms_decoded_to_source = decoded_to_source.rms;
  e.rms_sym = std::max(source_to_decoded.rms, decoded_to_source.rms);
  e.hausdorff = std::max(source_to_decoded.max, decoded_to_source.max);
  return e;
}

FrameError CompareFrames(const Mesh& source, const Mesh& decoded, const MetricOptions& o) {
  return CompareFrames(TriangleBvh(source), TriangleBvh(decoded), o);
}

SequenceError SummarizeSequence(const std::vector<FrameError>& frames, double diag) {
  SequenceError s;
  s.diag = diag;
  if (frames.empty()) return s;
  double sum_source_to_decoded = 0, sum_decoded_to_source = 0;
  for (const FrameError& f : frames) {
    sum_source_to_decoded += f.rms_source_to_decoded;
    sum_decoded_to_source += f.rms_decoded_to_source;
    s.hausdorff = std::max(s.hausdorff, f.hausdorff);
  }
  s.rmse_seq = std::max(sum_source_to_decoded, sum_decoded_to_source) / double(frames.size());
  if (diag > 0) {
    s.rmse_seq_over_diag = s.rmse_seq / diag;
    s.hausdorff_over_diag = s.hausdorff / diag;
  }
  return s;
}

double SequenceDiagonal(const std::vector<Mesh>& frames) {
  Aabb box;
  for (const Mesh& m : frames) box.extend(BoundingBox(m));
  return box.diagonal();
}

std::vector<float> VertexDistances(const Mesh& from, const TriangleBvh& to, int threads) {
  std::vector<float> distances(from.positions.size());
  ForEachChunk(distances.size(), threads, [&](size_t, size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) distances[i] = to.Closest(from.positions[i]).distance;
  });
  return distances;
}

}  // namespace edmc
