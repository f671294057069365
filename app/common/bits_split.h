// A frame's bits split into motion and residual: one definition for `edmc info` and the
// studio's bits plot. Motion is everything but the residual chunk: the Draco I-frame, or the
// R/T payload and the node set a P-frame introduces.
#pragma once

#include <cstdint>

#include "codec/stream/frame_info.h"

namespace edmc {

struct BitsSplit {
  uint64_t motion = 0;
  uint64_t residual = 0;
};

inline BitsSplit SplitBits(const FrameInfo& f) {
  const uint64_t residual = f.residual_bits <= f.bits ? f.residual_bits : f.bits;
  return {f.bits - residual, residual};
}

}  // namespace edmc
