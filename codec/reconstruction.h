// A reconstructed frame M'_t with what predicted it: what the encoder and the decoder both return.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "codec/deform/gof_model.h"
#include "codec/geometry/mesh.h"
#include "codec/stream/frame_info.h"

namespace edmc {

// A reconstructed frame with what predicted it, shared by encoder and decoder results.
struct ReconstructedFrame {
  FrameInfo info;
  Mesh mesh;                                // M'_t
  std::shared_ptr<const GofModel> model;    // key nodes and binding of its GoF (null if all-intra)
  std::vector<NodeTransform> transforms;    // P-frames: R, T per node as decoded
  // P-frames with residuals: the prediction GT(M'_{t-1}) before they were applied, and the
  // values (one per welded vertex, in coding order) and step (scene units). Empty otherwise.
  std::vector<Vec3> predicted;
  std::vector<int32_t> residual;
  float residual_step = 0;
  double seconds = 0;                       // time to code (encoder) or decode (decoder) it
};

}  // namespace edmc
