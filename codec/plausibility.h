// Plausibility of what a stream decodes to (docs/hardening.md): a stream whose checksums are
// right can still carry values no encoder writes (a crafted header, a fuzzed R/T float). The
// decoder checks every frame it rebuilds, so no NaN or far-away vertex leaves it.
#pragma once

#include "codec/core/status.h"
#include "codec/geometry/mesh.h"

namespace edmc {

// kCorruptStream "vertex 12: decoded position (...) is not finite" / "... is N diagonals from
// the bounding box" for the first vertex that is not finite or lies farther than
// format::kMaxDecodedReach diagonals from the centre of the header's bbox.
Status CheckDecodedFrame(const Mesh& mesh, const Aabb& bbox);

}  // namespace edmc
