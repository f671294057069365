// Per-frame facts that the encoder, the decoder, `edmc info` and `edmc eval` all report.
#pragma once

#include <cstdint>

#include "codec/core/format.h"

namespace edmc {

struct FrameInfo {
  format::FrameType type = format::FrameType::kIntra;
  uint32_t index = 0;
  uint32_t gof = 0;              // which GoF the frame belongs to
  uint32_t source_vertices = 0;  // of the source frame (bpvf denominator)
  uint64_t bits = 0;             // its chunks (and the node set it introduces), on disk
  uint64_t residual_bits = 0;    // of them, the residual chunk (P-frames); the rest is motion
  uint32_t node_set = 0;         // P-frames: the id of their node set
  // P-frames whose reconstruction changes (method.md 7): the refinement, deleted-face and patch
  // chunks (refinement and residual are the displacements, patch the new surface).
  uint64_t refinement_bits = 0, deletion_bits = 0, patch_bits = 0;
  uint64_t motion_bits() const { return bits - residual_bits - refinement_bits - deletion_bits - patch_bits; }
};

inline char FrameTypeLetter(format::FrameType t) { return t == format::FrameType::kIntra ? 'I' : 'P'; }

}  // namespace edmc
