// A fast estimate of a reconstructed frame's distance to its source, for the encoder's decisions
// (mode decision, drift control, the quality target): vertex samples instead of METRO's area
// samples, and closest points through SurfaceIndex (kd-tree + one-ring) instead of a BVH. It
// tracks `edmc eval`'s figures closely on captures, whose vertices are spread evenly over the
// surface (docs/results.md), at a tenth of the cost; eval remains the measure reported.
#pragma once

#include "codec/geometry/mesh.h"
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

// Both directions between `decoded` and the source (indexed). Deterministic for any thread count.
FrameEstimate EstimateFrameError(const Mesh& decoded, const SurfaceIndex& source);
// Only decoded -> source (no index of the decoded frame needed).
double EstimateDecodedToSource(const Mesh& decoded, const SurfaceIndex& source);

}  // namespace edmc
