// A fast estimate of a reconstructed frame's distance to its source, for the encoder's decisions
// (mode decision, drift control, the quality target): vertex samples instead of METRO's area
// samples, and closest points through SurfaceIndex (kd-tree + one-ring) instead of a BVH. It
// tracks `edmc eval`'s figures closely on captures, whose vertices are spread evenly over the
// surface (docs/results.md), at a tenth of the cost; eval remains the measure reported.
#pragma once

#include "codec/geometry/mesh.h"
#include "codec/geometry/bvh.h"
#include "codec/geometry/surface_index.h"

namespace edmc {

// Two directions (method.md 8): source_to_decoded shows missing surface, decoded_to_source
// surface that should not be there; every decision uses both (rms_sym).
struct FrameEstimate {
  double rms_decoded_to_source = 0;  // decoded vertices -> source surface
  double rms_source_to_decoded = 0;  // source vertices -> decoded surface
  double max_source_to_decoded = 0;  // the farthest source vertex from the decoded surface (a Hausdorff proxy)
  double rms_sym() const {
    return rms_decoded_to_source > rms_source_to_decoded ? rms_decoded_to_source : rms_source_to_decoded;
  }
};

// Both directions between `decoded` and the source (indexed), on the vertices (those in a face).
// Deterministic for any thread count.
FrameEstimate EstimateFrameError(const Mesh& decoded, const SurfaceIndex& source);
// Both directions on `samples` area-uniform points of each surface (SampleSurfacePoints, fixed
// seeds) with exact closest points: what `edmc eval` measures (METRO) with fewer samples, for the
// encoder's decisions once a reconstruction's vertices are no longer spread like the source's
// (refined, patched). The vertex estimate above with one-ring closest points reads 1.3-3.6x
// eval on dancer's decoded frames (its slivers). max_source_to_decoded: the largest sample distance.
FrameEstimate EstimateSurfaceError(const TriangleBvh& decoded, const TriangleBvh& source, size_t samples = 12000);
// Only decoded -> source (no index of the decoded frame needed).
double EstimateDecodedToSource(const Mesh& decoded, const SurfaceIndex& source);

}  // namespace edmc
