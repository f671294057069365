// Wavefront OBJ: `v` and `f` lines (normals, texture coordinates, groups, materials ignored).
//
// Faces come from tinyobjloader's callback API, which hands over the face indices as written,
// so 0, negative (relative) and out-of-range indices can be rejected here; rc10 itself only
// warns about them. Vertices are parsed by our own strict pass: tinyobjloader turns a
// coordinate it cannot parse ("nan", "inf", "1e999", a missing z) into 0 without a word.
#include <tiny_obj_loader.h>

#include <charconv>
#include <cmath>
#include <sstream>

#include "codec/core/file_util.h"
#include "codec/io/mesh_io.h"
#include "codec/io/mesh_io_internal.h"

namespace edmc {

namespace {

using mesh_io::Prefix;

bool IsBlank(char c) { return c == ' ' || c == '\t'; }

// Next whitespace-separated token of `line` from *pos, or "" at the end.
std::string_view NextToken(std::string_view line, size_t* pos) {
  while (*pos < line.size() && IsBlank(line[*pos])) ++*pos;
  const size_t start = *pos;
  while (*pos < line.size() && !IsBlank(line[*pos])) ++*pos;
  return line.substr(start, *pos - start);
}

// Lines split the way tinyobjloader splits them: "\n", "\r\n" or a lone "\r".
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  bool Next(std::string_view* line) {
    if (pos_ >= text_.size()) return false;
    size_t end = text_.find_first_of("\r\n", pos_);
    if (end == std::string_view::npos) end = text_.size();
    *line = text_.substr(pos_, end - pos_);
    pos_ = end;
    if (pos_ < text_.size()) {
      const bool crlf = text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n';
      pos_ += crlf ? 2 : 1;
    }
    ++number_;
    return true;
  }
  size_t number() const { return number_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  size_t number_ = 0;
};

// Every `v x y z [w | r g b]` line, in order, or kBadInput naming the line and the vertex.
Expected<std::vector<Vec3>> ParseVertices(std::string_view text, const std::string& name) {
  std::vector<Vec3> positions;
  LineCursor lines(text);
  std::string_view line;
  while (lines.Next(&line)) {
    size_t pos = 0;
    while (pos < line.size() && IsBlank(line[pos])) ++pos;
    if (line.size() < pos + 2 || line[pos] != 'v' || !IsBlank(line[pos + 1])) continue;
    pos += 2;
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      const std::string_view token = NextToken(line, &pos);
      auto where = [&] {  // only built on an error
        return Prefix(name) + "line " + std::to_string(lines.number()) + ": vertex " +
               std::to_string(positions.size()) + ": ";
      };
      if (token.empty()) return BadInput(where() + "has fewer than 3 coordinates");
      const char* why = mesh_io::ParseFloatToken(token, &p[k]);
      if (!why && !std::isfinite(p[k])) why = "is not finite";
      if (why) return BadInput(where() + "coordinate '" + std::string(token.substr(0, 40)) + "' " + why);
    }
    positions.push_back(p);
  }
  return positions;
}

// What the face callback builds; the first error stops further work (callbacks cannot abort).
struct FaceSink {
  Mesh* mesh = nullptr;
  MeshCleanReport* parsed = nullptr;
  size_t face_number = 0;
  size_t callback_vertices = 0;
  std::vector<uint32_t> corners;
  std::string error;
};

std::string CheckObjIndex(int index, size_t vertex_count) {
  if (index == 0) return "index 0 (OBJ indices start at 1)";
  if (index < 0) return "negative index " + std::to_string(index) + " (relative indices are not supported)";
  if (size_t(index) > vertex_count)
    return "index " + std::to_string(index) + " out of range (" + std::to_string(vertex_count) +
           " vertices)";
  return "";
}

void OnFace(void* user, tinyobj::index_t* indices, int count) {
  auto* sink = static_cast<FaceSink*>(user);
  const size_t face = sink->face_number++;
  if (!sink->error.empty()) return;
  sink->corners.clear();
  for (int i = 0; i < count; ++i) {
    std::string why = CheckObjIndex(indices[i].vertex_index, sink->mesh->positions.size());
    if (!why.empty()) {
      sink->error = "face " + std::to_string(face) + ": " + why;
      return;
    }
    sink->corners.push_back(uint32_t(indices[i].vertex_index - 1));
  }
  mesh_io::AppendPolygon(sink->corners, sink->mesh, sink->parsed);
}

void OnVertex(void* user, tinyobj::real_t, tinyobj::real_t, tinyobj::real_t, tinyobj::real_t) {
  ++static_cast<FaceSink*>(user)->callback_vertices;
}

}  // namespace

Expected<Mesh> DecodeObj(std::string_view text, const std::string& name, MeshCleanReport* report) {
  Mesh mesh;
  EDMC_ASSIGN_OR_RETURN(mesh.positions, ParseVertices(text, name));
  MeshCleanReport parsed;
  FaceSink sink;
  sink.mesh = &mesh;
  sink.parsed = &parsed;
  tinyobj::callback_t callbacks;
  callbacks.vertex_cb = OnVertex;
  callbacks.index_cb = OnFace;
  std::istringstream in{std::string(text)};
  std::string warning, error;
  if (!tinyobj::LoadObjWithCallback(in, callbacks, &sink, nullptr, &warning, &error))
    return BadInput(Prefix(name) + "cannot parse OBJ: " + error);
  if (!sink.error.empty()) return BadInput(Prefix(name) + sink.error);
  if (sink.callback_vertices != mesh.positions.size())
    return BadInput(Prefix(name) + "inconsistent vertex lines (tinyobjloader saw " +
                    std::to_string(sink.callback_vertices) + ", our parser " +
                    std::to_string(mesh.positions.size()) + "; NUL bytes?)");
  return mesh_io::FinishMesh(std::move(mesh), name, parsed, report);
}

Expected<Mesh> ReadObj(const std::string& path, MeshCleanReport* report) {
  EDMC_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes, ReadFileBytes(path));
  return DecodeObj(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path,
                   report);
}

std::string EncodeObj(const Mesh& mesh) {
  std::string out = "# written by edmc: " + std::to_string(mesh.vertex_count()) + " vertices, " +
                    std::to_string(mesh.face_count()) + " faces\n";
  out.reserve(out.size() + mesh.vertex_count() * 40 + mesh.face_count() * 24);
  char buf[64];
  for (const Vec3& p : mesh.positions) {
    out += 'v';
    for (int k = 0; k < 3; ++k) {
      // 9 significant digits identify every float; to_chars ignores the C locale.
      auto result = std::to_chars(buf, buf + sizeof buf, p[k], std::chars_format::general, 9);
      out += ' ';
      out.append(buf, result.ptr);
    }
    out += '\n';
  }
  for (const Face& f : mesh.faces) {
    out += 'f';
    for (uint32_t v : f) {
      auto result = std::to_chars(buf, buf + sizeof buf, uint64_t(v) + 1);
      out += ' ';
      out.append(buf, result.ptr);
    }
    out += '\n';
  }
  return out;
}

}  // namespace edmc
