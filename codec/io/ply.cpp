// PLY reader (ascii, binary little and big endian) and binary little-endian writer.
// Reader: element "vertex" with scalar x, y, z of any type among other properties (skipped);
// element "face" with an integer list "vertex_indices" (or "vertex_index"); every other
// element and property is read past. Declared counts are checked against the bytes left
// before anything is allocated, as in Draco's decoders.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "codec/core/byte_io.h"
#include "codec/core/file_util.h"
#include "codec/io/mesh_io.h"
#include "codec/io/mesh_io_internal.h"
#include "codec/io/ply_header.h"

namespace edmc {

namespace {

using ply::Element;
using ply::Type;

constexpr const char* kEndsEarly = "file ends early";

// Scalars from a PLY body in either encoding. Read() returns nullptr or why it failed.
class BodyReader {
 public:
  BodyReader(const uint8_t* data, size_t size, ply::Format format)
      : p_(data), end_(data + size), format_(format) {}

  const char* Read(Type type, double* out) {
    return format_ == ply::Format::kAscii ? ReadAscii(type, out) : ReadBinary(type, out);
  }
  size_t remaining() const { return size_t(end_ - p_); }
  // Binary only; the caller checked that n bytes are left.
  void Skip(size_t n) { p_ += n; }

 private:
  const char* ReadBinary(Type type, double* out) {
    const size_t n = ply::TypeSize(type);
    if (remaining() < n) return kEndsEarly;
    uint64_t u = 0;
    for (size_t i = 0; i < n; ++i) {
      if (format_ == ply::Format::kBinaryLittleEndian) u |= uint64_t(p_[i]) << (8 * i);
      else u = (u << 8) | p_[i];
    }
    p_ += n;
    *out = FromBits(type, u);
    return nullptr;
  }

  static double FromBits(Type type, uint64_t u) {
    switch (type) {
      case Type::kInt8: return double(int8_t(uint8_t(u)));
      case Type::kUint8: return double(uint8_t(u));
      case Type::kInt16: return double(int16_t(uint16_t(u)));
      case Type::kUint16: return double(uint16_t(u));
      case Type::kInt32: return double(int32_t(uint32_t(u)));
      case Type::kUint32: return double(uint32_t(u));
      case Type::kFloat32: {
        const uint32_t bits = uint32_t(u);
        float f;
        std::memcpy(&f, &bits, 4);
        return double(f);
      }
      case Type::kFloat64: {
        double d;
        std::memcpy(&d, &u, 8);
        return d;
      }
    }
    return 0;
  }

  const char* ReadAscii(Type type, double* out) {
    const std::string_view token = NextToken();
    if (token.empty()) return kEndsEarly;
    if (type == Type::kFloat32) {
      float f = 0;
      const char* why = mesh_io::ParseFloatToken(token, &f);
      *out = f;
      return why;
    }
    if (type == Type::kFloat64) return mesh_io::ParseDoubleToken(token, out);
    int64_t v = 0;
    if (const char* why = mesh_io::ParseIntegerToken(token, &v)) return why;
    if (!FitsInteger(type, v)) return "is out of range for its type";
    *out = double(v);
    return nullptr;
  }

  static bool FitsInteger(Type type, int64_t v) {
    switch (type) {
      case Type::kInt8: return v >= INT8_MIN && v <= INT8_MAX;
      case Type::kUint8: return v >= 0 && v <= UINT8_MAX;
      case Type::kInt16: return v >= INT16_MIN && v <= INT16_MAX;
      case Type::kUint16: return v >= 0 && v <= UINT16_MAX;
      case Type::kInt32: return v >= INT32_MIN && v <= INT32_MAX;
      case Type::kUint32: return v >= 0 && v <= int64_t(UINT32_MAX);
      default: return false;
    }
  }

  std::string_view NextToken() {
    auto space = [](uint8_t c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; };
    while (p_ < end_ && space(*p_)) ++p_;
    const uint8_t* start = p_;
    while (p_ < end_ && !space(*p_)) ++p_;
    return std::string_view(reinterpret_cast<const char*>(start), size_t(p_ - start));
  }

  const uint8_t* p_;
  const uint8_t* end_;
  ply::Format format_;
};

// Where the mesh lives in the header's elements and properties (-1 = absent).
struct Layout {
  int vertex = -1, face = -1;
  int x = -1, y = -1, z = -1;
  int indices = -1;
};

Expected<Layout> FindLayout(const ply::Header& header, const std::string& prefix) {
  const std::string unsupported = prefix + "unsupported PLY layout: ";
  Layout layout;
  for (size_t e = 0; e < header.elements.size(); ++e) {
    const Element& element = header.elements[e];
    for (const ply::Property& p : element.properties)
      if (p.is_list && !ply::IsInteger(p.count_type))
        return BadInput(unsupported + "element " + element.name + ": list " + p.name + " has a non-integer count type");
    int* slot = element.name == "vertex" ? &layout.vertex : element.name == "face" ? &layout.face : nullptr;
    if (!slot) continue;
    if (*slot >= 0) return BadInput(unsupported + "two '" + element.name + "' elements");
    *slot = int(e);
  }
  if (layout.vertex < 0) return BadInput(unsupported + "no vertex element");
  const Element& vertex = header.elements[size_t(layout.vertex)];
  int* axes[3] = {&layout.x, &layout.y, &layout.z};
  for (int k = 0; k < 3; ++k) {
    const std::string axis(1, char('x' + k));
    *axes[k] = vertex.Find(axis);
    if (*axes[k] < 0 || vertex.properties[size_t(*axes[k])].is_list)
      return BadInput(unsupported + "element vertex has no scalar property " + axis);
  }
  if (layout.face < 0) return layout;  // FinishMesh reports "no faces"
  const Element& face = header.elements[size_t(layout.face)];
  layout.indices = face.Find("vertex_indices");
  if (layout.indices < 0) layout.indices = face.Find("vertex_index");
  if (layout.indices < 0 || !face.properties[size_t(layout.indices)].is_list)
    return BadInput(unsupported + "element face has no vertex_indices list");
  if (!ply::IsInteger(face.properties[size_t(layout.indices)].type))
    return BadInput(unsupported + "face vertex_indices are not integers");
  return layout;
}

// Every element needs a minimum number of bytes (binary: its scalars and list counts; ascii:
// a character and a separator per value), so the counts must fit in what follows the header.
Status CheckCounts(const ply::Header& header, size_t body_bytes, const std::string& prefix) {
  size_t left = body_bytes;
  for (const Element& e : header.elements) {
    if (e.name == "vertex" && e.count > UINT32_MAX)
      return BadInput(prefix + "element vertex: absurd count " + std::to_string(e.count));
    const bool ascii = header.format == ply::Format::kAscii;
    const size_t each = ascii ? 2 * e.properties.size() : e.MinBinarySize();
    if (each == 0) continue;
    const size_t room = ascii ? left + 1 : left;  // the last ascii value needs no separator
    if (e.count > room / each)
      return BadInput(prefix + "element " + e.name + ": header promises " + std::to_string(e.count) +
                      " elements, but the " + std::to_string(left) + " bytes left hold at most " +
                      std::to_string(room / each));
    left -= std::min(left, size_t(e.count) * each);
  }
  return Status::Ok();
}

// Reads one element: scalars into (*values)[p]; the items of list property `keep` (-1: none)
// into *items; other lists are read past. On failure returns why and sets *failed_property.
const char* ReadElement(BodyReader& r, const Element& e, int keep, std::vector<double>* values,
                        std::vector<double>* items, size_t* failed_property) {
  items->clear();
  for (size_t p = 0; p < e.properties.size(); ++p) {
    const ply::Property& prop = e.properties[p];
    *failed_property = p;
    double& value = (*values)[p];
    if (const char* why = r.Read(prop.is_list ? prop.count_type : prop.type, &value)) return why;
    if (!prop.is_list) continue;
    if (value < 0) return "negative list length";
    for (double n = 0; n < value; ++n) {
      double item;
      if (const char* why = r.Read(prop.type, &item)) return why;
      if (int(p) == keep) items->push_back(item);
    }
  }
  return nullptr;
}

Status ElementError(const std::string& prefix, const Element& e, uint64_t i, size_t property,
                    const std::string& why) {
  return BadInput(prefix + "element " + e.name + " " + std::to_string(i) + " (of " + std::to_string(e.count) +
                  "): property " + e.properties[property].name + ": " + why);
}

// Turns one face's index list into corners; "" or why it is wrong.
std::string FaceCorners(const std::vector<double>& items, uint64_t vertex_count,
                        std::vector<uint32_t>* corners) {
  corners->clear();
  for (double v : items) {
    if (v < 0) return "negative index " + std::to_string(int64_t(v));
    if (v >= double(vertex_count))
      return "index " + std::to_string(int64_t(v)) + " out of range (" + std::to_string(vertex_count) +
             " vertices)";
    corners->push_back(uint32_t(v));
  }
  return "";
}

Status ReadVertices(BodyReader& r, const Element& e, const Layout& layout, const std::string& prefix,
                    Mesh* mesh) {
  mesh->positions.reserve(size_t(e.count));  // CheckCounts bounded it by the file size
  std::vector<double> values(e.properties.size()), items;
  const int axes[3] = {layout.x, layout.y, layout.z};
  size_t failed = 0;
  for (uint64_t i = 0; i < e.count; ++i) {
    if (const char* why = ReadElement(r, e, -1, &values, &items, &failed))
      return ElementError(prefix, e, i, failed, why);
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      const double v = values[size_t(axes[k])];
      // Converting a finite double beyond the float range is undefined behaviour.
      if (std::isfinite(v) && std::abs(v) > double(std::numeric_limits<float>::max()))
        return ElementError(prefix, e, i, size_t(axes[k]), "value does not fit a float");
      p[k] = float(v);
    }
    mesh->positions.push_back(p);
  }
  return Status::Ok();
}

Status ReadFaces(BodyReader& r, const Element& e, const Layout& layout, uint64_t vertex_count,
                 const std::string& prefix, Mesh* mesh, MeshCleanReport* parsed) {
  std::vector<double> values(e.properties.size()), items;
  std::vector<uint32_t> corners;
  size_t failed = 0;
  for (uint64_t i = 0; i < e.count; ++i) {
    if (const char* why = ReadElement(r, e, layout.indices, &values, &items, &failed))
      return ElementError(prefix, e, i, failed, why);
    std::string why = FaceCorners(items, vertex_count, &corners);
    if (!why.empty()) return ElementError(prefix, e, i, size_t(layout.indices), why);
    mesh_io::AppendPolygon(corners, mesh, parsed);
  }
  return Status::Ok();
}

Status SkipElement(BodyReader& r, const Element& e, ply::Format format, const std::string& prefix) {
  if (e.properties.empty()) return Status::Ok();  // nothing to read, however large the count
  const bool has_list = std::any_of(e.properties.begin(), e.properties.end(),
                                    [](const ply::Property& p) { return p.is_list; });
  if (format != ply::Format::kAscii && !has_list) {
    const size_t each = e.MinBinarySize();
    if (e.count > r.remaining() / each)
      return BadInput(prefix + "element " + e.name + ": " + kEndsEarly);
    r.Skip(size_t(e.count) * each);
    return Status::Ok();
  }
  std::vector<double> values(e.properties.size()), items;
  size_t failed = 0;
  for (uint64_t i = 0; i < e.count; ++i) {
    if (const char* why = ReadElement(r, e, -1, &values, &items, &failed))
      return ElementError(prefix, e, i, failed, why);
  }
  return Status::Ok();
}

}  // namespace

Expected<Mesh> DecodePly(const uint8_t* data, size_t size, const std::string& name,
                         MeshCleanReport* report) {
  const std::string prefix = mesh_io::Prefix(name);
  EDMC_ASSIGN_OR_RETURN(const ply::Header header, ply::ParseHeader(data, size, name));
  EDMC_ASSIGN_OR_RETURN(const Layout layout, FindLayout(header, prefix));
  const size_t body_bytes = size - header.body_offset;
  EDMC_RETURN_IF_ERROR(CheckCounts(header, body_bytes, prefix));
  BodyReader reader(data + header.body_offset, body_bytes, header.format);
  const uint64_t vertex_count = header.elements[size_t(layout.vertex)].count;
  Mesh mesh;
  MeshCleanReport parsed;
  for (size_t e = 0; e < header.elements.size(); ++e) {
    const Element& element = header.elements[e];
    if (int(e) == layout.vertex) {
      EDMC_RETURN_IF_ERROR(ReadVertices(reader, element, layout, prefix, &mesh));
    } else if (int(e) == layout.face) {
      EDMC_RETURN_IF_ERROR(ReadFaces(reader, element, layout, vertex_count, prefix, &mesh, &parsed));
    } else {
      EDMC_RETURN_IF_ERROR(SkipElement(reader, element, header.format, prefix));
    }
  }
  return mesh_io::FinishMesh(std::move(mesh), name, parsed, report);
}

Expected<Mesh> ReadPly(const std::string& path, MeshCleanReport* report) {
  EDMC_ASSIGN_OR_RETURN(const MappedFile file, MappedFile::Open(path, kMaxMeshFileBytes));
  return DecodePly(file.data(), file.size(), path, report);
}

std::vector<uint8_t> EncodePly(const Mesh& mesh) {
  ByteWriter out;
  out.Bytes("ply\nformat binary_little_endian 1.0\ncomment written by edmc\n");
  out.Bytes("element vertex " + std::to_string(mesh.vertex_count()) + "\n");
  out.Bytes("property float x\nproperty float y\nproperty float z\n");
  out.Bytes("element face " + std::to_string(mesh.face_count()) + "\n");
  out.Bytes("property list uchar int vertex_indices\nend_header\n");
  for (const Vec3& p : mesh.positions)
    for (int k = 0; k < 3; ++k) out.F32(p[k]);
  for (const Face& f : mesh.faces) {
    out.U8(3);
    for (uint32_t v : f) out.U32(v);  // "int": two's complement, same bits below 2^31
  }
  return out.take();
}

}  // namespace edmc
