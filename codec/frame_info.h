// Per-frame facts that the encoder, the decoder, `edmc info` and `edmc eval` all report.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "codec/format.h"
#include "codec/gof_model.h"
#include "codec/mesh.h"

namespace edmc {

struct FrameInfo {
  format::FrameType type = format::FrameType::kIntra;
  uint32_t index = 0;
  uint32_t gof = 0;              // which GoF the frame belongs to
  uint32_t source_vertices = 0;  // of the source frame (bpvf denominator)
  uint64_t bits = 0;             // its chunk (and the node set it introduces), on disk
};

inline char FrameTypeLetter(format::FrameType t) { return t == format::FrameType::kIntra ? 'I' : 'P'; }

// A reconstructed frame with what predicted it, shared by encoder and decoder results.
struct ReconstructedFrame {
  FrameInfo info;
  Mesh mesh;                                // M'_t
  std::shared_ptr<const GofModel> model;    // key nodes and binding of its GoF (null if all-intra)
  std::vector<NodeTransform> transforms;    // P-frames: R, T per node as decoded
  double seconds = 0;                       // time to code (encoder) or decode (decoder) it
};

}  // namespace edmc
