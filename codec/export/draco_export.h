// Frames as Draco mesh bitstreams (.drc), the per-frame files volumetric-video players stream,
// and what a glTF file needs to know of such a bitstream (KHR_draco_mesh_compression).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/core/status.h"
#include "codec/geometry/mesh.h"
#include "codec/iframe/draco_iframe.h"

namespace edmc {

// Draco's position quantisation and level for an exported frame. A stream's own I-frame
// settings (its header's qp and level) are the default of `edmc decode --format drc`: a
// decoded I-frame lies on the grid of its bounding box at that qp, which re-coding at the same
// qp reproduces, so only the P-frames are quantised anew.
using DracoExportSettings = IFrameSettings;

// The mesh as a Draco bitstream (Edgebreaker, identical positions welded as for I-frames).
// kUsage for settings out of range, kBadInput for a mesh Draco refuses.
Expected<std::vector<uint8_t>> EncodeDrc(const Mesh& mesh, const DracoExportSettings& settings);

// What the decoder of a Draco bitstream produces: its vertex and face counts (Draco may weld
// and reorder vertices), the box of the decoded positions and the unique id of the position
// attribute, which the glTF extension names. kCorruptStream if the bytes do not decode.
struct DracoMeshFacts {
  uint32_t vertices = 0, faces = 0;
  uint32_t position_id = 0;
  Aabb box;
};
Expected<DracoMeshFacts> ReadDracoFacts(const std::vector<uint8_t>& bytes);

}  // namespace edmc
