#include "codec/iframe/draco_iframe.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include "codec/core/byte_io.h"

#include <cmath>
#include <cstring>
#include <unordered_map>
#include <new>
#include <string>

namespace edmc {

namespace {

// Captures often repeat a position at several vertex indices (texture seams: 1,064 of dancer's
// 20.8k vertices). Draco's own tool welds them before coding; so do we, which keeps the
// connectivity manifold where it really is and saves ~6% of the bits. The decoded mesh (the
// reconstruction) is welded; the source is untouched.
Mesh WeldIdenticalPositions(const Mesh& mesh) {
  struct Key {
    uint32_t b[3];
    bool operator==(const Key& o) const { return b[0] == o.b[0] && b[1] == o.b[1] && b[2] == o.b[2]; }
  };
  struct Hash {
    size_t operator()(const Key& k) const { return (size_t(k.b[0]) * 73856093u) ^ (size_t(k.b[1]) * 19349663u) ^ (size_t(k.b[2]) * 83492791u); }
  };
  std::unordered_map<Key, uint32_t, Hash> first;
  first.reserve(mesh.vertex_count());
  Mesh out;
  std::vector<uint32_t> remap(mesh.vertex_count());
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    Key k;
    std::memcpy(k.b, mesh.positions[i].data(), 12);
    auto [it, inserted] = first.emplace(k, uint32_t(out.positions.size()));
    if (inserted) out.positions.push_back(mesh.positions[i]);
    remap[i] = it->second;
  }
  for (const Face& f : mesh.faces) {
    Face g = {remap[f[0]], remap[f[1]], remap[f[2]]};
    if (g[0] != g[1] && g[1] != g[2] && g[0] != g[2]) out.faces.push_back(g);
  }
  return out;
}

std::unique_ptr<draco::Mesh> ToDraco(const Mesh& mesh) {
  auto dm = std::make_unique<draco::Mesh>();
  dm->set_num_points(uint32_t(mesh.vertex_count()));
  draco::GeometryAttribute ga;
  ga.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, sizeof(float) * 3, 0);
  int att = dm->AddAttribute(ga, /*identity_mapping=*/true, uint32_t(mesh.vertex_count()));
  draco::PointAttribute* pa = dm->attribute(att);
  for (size_t i = 0; i < mesh.vertex_count(); ++i)
    pa->SetAttributeValue(draco::AttributeValueIndex(uint32_t(i)), mesh.positions[i].data());
  dm->SetNumFaces(mesh.face_count());
  for (size_t f = 0; f < mesh.face_count(); ++f) {
    const Face& t = mesh.faces[f];
    dm->SetFace(draco::FaceIndex(uint32_t(f)),
                {draco::PointIndex(t[0]), draco::PointIndex(t[1]), draco::PointIndex(t[2])});
  }
  return dm;
}

Expected<Mesh> FromDraco(const draco::Mesh& dm, size_t max_vertices) {
  const draco::PointAttribute* pa = dm.GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (!pa || pa->num_components() != 3) return CorruptStream("I-frame has no 3D position attribute");
  if (dm.num_points() > max_vertices)
    return CorruptStream("I-frame decodes to " + std::to_string(dm.num_points()) +
                         " vertices, more than its source's " + std::to_string(max_vertices));
  Mesh mesh;
  mesh.positions.resize(dm.num_points());
  for (uint32_t p = 0; p < dm.num_points(); ++p) {
    if (!pa->ConvertValue<float, 3>(pa->mapped_index(draco::PointIndex(p)), mesh.positions[p].data()))
      return CorruptStream("I-frame position " + std::to_string(p) + " cannot be read");
    if (!mesh.positions[p].allFinite()) return CorruptStream("I-frame position " + std::to_string(p) + " is not finite");
  }
  mesh.faces.resize(dm.num_faces());
  for (uint32_t f = 0; f < dm.num_faces(); ++f) {
    const draco::Mesh::Face& df = dm.face(draco::FaceIndex(f));
    for (int k = 0; k < 3; ++k) {
      uint32_t v = df[k].value();
      if (v >= dm.num_points()) return CorruptStream("I-frame face " + std::to_string(f) + " index out of range");
      mesh.faces[f][k] = v;
    }
  }
  if (mesh.empty()) return CorruptStream("I-frame decodes to an empty mesh");
  return mesh;
}

// Draco 1.5.5 allocates from the counts in its connectivity header before checking them against
// the data (platform-facts.md: a 61-byte file asks for ~3.4 GB). Read those counts ourselves
// (Draco bitstream spec: ParseHeader, then ParseEdgebreakerConnectivityData or the sequential
// header) and bound them by the source's size before Draco sees the bytes.
Status CheckDracoHeader(const uint8_t* data, size_t size, size_t max_vertices) {
  ByteReader r(data, size);
  EDMC_ASSIGN_OR_RETURN(std::string_view magic, r.Bytes(5, "Draco header"));
  if (magic != "DRACO") return CorruptStream("I-frame is not a Draco bitstream");
  EDMC_ASSIGN_OR_RETURN(uint8_t major, r.U8("Draco version"));
  EDMC_ASSIGN_OR_RETURN(uint8_t minor, r.U8("Draco version"));
  EDMC_ASSIGN_OR_RETURN(uint8_t encoder_type, r.U8("Draco encoder type"));
  EDMC_ASSIGN_OR_RETURN(uint8_t method, r.U8("Draco method"));
  EDMC_ASSIGN_OR_RETURN(uint16_t flags, r.U16("Draco flags"));
  if (major != 2 || minor != 2 || encoder_type != 1 || (flags & 0x8000) || method > 1)
    return CorruptStream("unsupported Draco I-frame (version " + std::to_string(major) + "." + std::to_string(minor) +
                         ", type " + std::to_string(encoder_type) + ", method " + std::to_string(method) + ")");
  uint64_t vertices = 0, faces = 0;
  if (method == 1) {  // Edgebreaker: traversal type, then the vertex and face counts
    EDMC_RETURN_IF_ERROR(r.U8("Draco traversal type").status());
    EDMC_ASSIGN_OR_RETURN(vertices, r.VarU("Draco vertex count"));
    EDMC_ASSIGN_OR_RETURN(faces, r.VarU("Draco face count"));
  } else {  // sequential: face count, then point count
    EDMC_ASSIGN_OR_RETURN(faces, r.VarU("Draco face count"));
    EDMC_ASSIGN_OR_RETURN(vertices, r.VarU("Draco vertex count"));
  }
  // Draco spends bits on every vertex and face: 1/8 bit each is far below any real mesh (dancer
  // at qp 8: 7.8 bits a vertex), so a count past 64 per payload byte is a lie Draco would allocate.
  if (vertices > 64 * uint64_t(size) || faces > 128 * uint64_t(size))
    return CorruptStream("I-frame declares " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
                         " faces in " + std::to_string(size) + " bytes");
  if (vertices > max_vertices || faces > 8 * max_vertices)
    return CorruptStream("I-frame declares " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
                         " faces, beyond what its source of " + std::to_string(max_vertices) + " vertices allows");
  return Status::Ok();
}

}  // namespace

Status ValidateIFrameSettings(const IFrameSettings& s) {
  if (s.qp < 1 || s.qp > kMaxEncoderQp)
    return UsageError("--qp must be in 1.." + std::to_string(kMaxEncoderQp) + " (got " + std::to_string(s.qp) +
                      "; capped where Draco stays fast, see edmc encode --help)");
  if (s.level < 0 || s.level > 10) return UsageError("--level must be in 0..10 (got " + std::to_string(s.level) + ")");
  return Status::Ok();
}

namespace {

// Welds, then codes with the encoder `configure` set up (quantisation, speed).
template <typename Configure>
Expected<std::vector<uint8_t>> EncodeWithDraco(const Mesh& mesh, int level, const Configure& configure) {
  if (mesh.empty()) return BadInput("cannot encode an empty mesh with Draco");
  Mesh welded = WeldIdenticalPositions(mesh);
  if (welded.empty()) return BadInput("the mesh has no non-degenerate face");
  std::unique_ptr<draco::Mesh> dm = ToDraco(welded);
  draco::Encoder encoder;
  configure(encoder);
  encoder.SetSpeedOptions(10 - level, 10 - level);
  draco::EncoderBuffer buffer;
  draco::Status st = encoder.EncodeMeshToBuffer(*dm, &buffer);
  if (!st.ok()) return BadInput(std::string("Draco cannot encode the mesh: ") + st.error_msg());
  return std::vector<uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

}  // namespace

Expected<std::vector<uint8_t>> EncodeIFrame(const Mesh& mesh, const IFrameSettings& settings) {
  EDMC_RETURN_IF_ERROR(ValidateIFrameSettings(settings));
  return EncodeWithDraco(mesh, settings.level, [&](draco::Encoder& e) {
    e.SetAttributeQuantization(draco::GeometryAttribute::POSITION, settings.qp);
  });
}

Expected<std::vector<uint8_t>> EncodeMeshOnGrid(const Mesh& mesh, const GridSettings& grid) {
  EDMC_RETURN_IF_ERROR(ValidateIFrameSettings({grid.qp, grid.level}));
  if (!(grid.range > 0) || !std::isfinite(grid.range) || !grid.origin.allFinite())
    return UsageError("Draco grid: the range must be positive and finite");
  return EncodeWithDraco(mesh, grid.level, [&](draco::Encoder& e) {
    e.SetAttributeExplicitQuantization(draco::GeometryAttribute::POSITION, grid.qp, 3, grid.origin.data(), grid.range);
  });
}

Expected<Mesh> DecodeIFrame(const uint8_t* data, size_t size, size_t max_vertices) {
  // Draco 1.5.5 has no integrity check and can be driven to huge allocations by crafted bytes
  // (platform-facts.md): the container's CRC guards the first, this boundary the second.
  EDMC_RETURN_IF_ERROR(CheckDracoHeader(data, size, max_vertices));
  try {
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(data), size);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) return CorruptStream(std::string("Draco cannot decode the I-frame: ") + decoded.status().error_msg());
    return FromDraco(*decoded.value(), max_vertices);
  } catch (const std::bad_alloc&) {
    return CorruptStream("Draco ran out of memory decoding the I-frame (corrupt sizes)");
  }
}

}  // namespace edmc
