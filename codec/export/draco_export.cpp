#include "codec/export/draco_export.h"

#include <draco/compression/decode.h>
#include <draco/mesh/mesh.h>

#include <string>

namespace edmc {

Expected<std::vector<uint8_t>> EncodeDrc(const Mesh& mesh, const DracoExportSettings& settings) {
  return EncodeIFrame(mesh, settings);
}

Expected<DracoMeshFacts> ReadDracoFacts(const std::vector<uint8_t>& bytes) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) return CorruptStream(std::string("Draco cannot decode the frame: ") + decoded.status().error_msg());
  const draco::Mesh& dm = *decoded.value();
  const draco::PointAttribute* pa = dm.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (!pa || pa->num_components() != 3) return CorruptStream("the Draco frame has no 3D position attribute");
  DracoMeshFacts facts;
  facts.vertices = dm.num_points();
  facts.faces = dm.num_faces();
  facts.position_id = pa->unique_id();
  for (uint32_t p = 0; p < dm.num_points(); ++p) {
    Vec3 v;
    pa->ConvertValue<float, 3>(pa->mapped_index(draco::PointIndex(p)), v.data());
    facts.box.extend(v);
  }
  return facts;
}

}  // namespace edmc
