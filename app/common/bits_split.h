// A frame's bits split into motion, displacement and new surface: one definition for `edmc info`
// and the studio's bits plot. Motion is the Draco I-frame, or the R/T payload and the node set a
// P-frame introduces; displacement is its residual and refinement chunks (RSDL, RFIN); patch is
// its topology patch and deleted faces (PTCH, DELF; method.md 7).
#pragma once

#include <algorithm>
#include <cstdint>

#include "codec/stream/frame_info.h"

namespace edmc {

struct BitsSplit {
  uint64_t motion = 0;
  uint64_t residual = 0;  // displacement: residuals and refinement
  uint64_t patch = 0;     // patch and deleted faces
};

inline BitsSplit SplitBits(const FrameInfo& f) {
  const uint64_t residual = std::min(f.residual_bits + f.refinement_bits, f.bits);
  const uint64_t patch = std::min(f.patch_bits + f.deletion_bits, f.bits - residual);
  return {f.bits - residual - patch, residual, patch};
}

}  // namespace edmc
