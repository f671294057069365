// Frames as glTF 2.0 binary files (.glb), written with tinygltf: one mesh of one triangle
// primitive (POSITION and indices), in one node of one scene;
// asset.generator is "edmc VERSION". With `draco`, the primitive's
// data is a Draco bitstream under KHR_draco_mesh_compression (declared used and required), the
// accessors stating the decoded counts and bounds, as the extension asks.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/core/status.h"
#include "codec/export/draco_export.h"
#include "codec/geometry/mesh.h"

namespace edmc {

struct GlbSettings {
  bool draco = false;
  DracoExportSettings draco_settings;  // with `draco`
};

// kBadInput for an empty mesh (or one Draco refuses), kUsage for Draco settings out of range.
Expected<std::vector<uint8_t>> EncodeGlb(const Mesh& mesh, const GlbSettings& settings);

}  // namespace edmc
