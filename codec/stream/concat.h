// Joining shards (docs/scaling.md): streams encoded from consecutive frame ranges of one capture,
// cut at segment boundaries and sharing one bounding box (--bbox-from), become one stream
// without re-encoding. Frame indices, node-set ids and table numbers are renumbered, the GoF
// index is rebuilt, and the result equals, byte for byte, one encode of the whole range.
#pragma once

#include <vector>

#include "codec/core/status.h"
#include "codec/stream/stream.h"

namespace edmc {

// kUsage naming the first shard that does not fit: different settings or bounding box, a gap
// or overlap in frames, a cut that is not on a segment boundary, or no segments at all.
Expected<StreamContent> ConcatStreams(std::vector<StreamContent> shards);

}  // namespace edmc
