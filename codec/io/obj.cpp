// Wavefront OBJ: `v` and `f` lines (normals, texture coordinates, groups, materials ignored).
//
// Our own strict one-pass parser over the file mapped in place (no copy). It reads what
// tinyobjloader's callback API read before it (the same lines, the same vertices and faces for
// every valid file), but refuses what tinyobjloader silently bent: unparsable coordinates
// ("nan", "1e999", a missing z), index tokens that are not integers, and indices of 2^32 and
// more (tinyobjloader's atoi wrapped them into range). Binary garbage fails at its first NUL
// byte or at the line-length guard, not after the whole file was read.
#include <charconv>
#include <cmath>
#include <cstring>

#include "codec/core/file_util.h"
#include "codec/core/format.h"
#include "codec/io/mesh_io.h"
#include "codec/io/mesh_io_internal.h"

namespace edmc {

namespace {

using mesh_io::Prefix;

// The longest line we read: a polygon of ~5000 corners. Longer ones are not OBJ text.
constexpr size_t kMaxLineBytes = 1 << 16;

bool IsBlank(char c) { return c == ' ' || c == '\t'; }

// Next whitespace-separated token of `line` from *pos, or "" at the end.
std::string_view NextToken(std::string_view line, size_t* pos) {
  while (*pos < line.size() && IsBlank(line[*pos])) ++*pos;
  const size_t start = *pos;
  while (*pos < line.size() && !IsBlank(line[*pos])) ++*pos;
  return line.substr(start, *pos - start);
}

// Faces as parsed: corners (0-based) and where each polygon ends. The range check against the
// vertex count waits for the end of the file (a face may name a vertex defined after it).
struct ObjFaces {
  std::vector<uint32_t> corners;
  std::vector<size_t> ends;
  std::string error;  // the first face that is wrong whatever the vertex count (stops storing)
};

class ObjParser {
 public:
  ObjParser(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  Status Run(Mesh* mesh, ObjFaces* faces) {
    std::string_view line;
    while (true) {
      EDMC_ASSIGN_OR_RETURN(bool more, NextLine(&line));
      if (!more) return Status::Ok();
      size_t pos = 0;
      while (pos < line.size() && IsBlank(line[pos])) ++pos;
      if (line.size() < pos + 2 || !IsBlank(line[pos + 1])) continue;
      if (line[pos] == 'v') EDMC_RETURN_IF_ERROR(Vertex(line, pos + 2, mesh));
      else if (line[pos] == 'f' && faces->error.empty()) Face(line, pos + 2, faces);
    }
  }

 private:
  std::string Where() const { return Prefix(name_) + "line " + std::to_string(line_number_) + ": "; }

  // Lines end at "\n", "\r\n" or a lone "\r" (as tinyobjloader split them). memchr does the
  // scanning: this loop is most of the parse time of a large frame.
  Expected<bool> NextLine(std::string_view* line) {
    if (pos_ >= text_.size()) return false;
    ++line_number_;
    const char* begin = text_.data() + pos_;
    const size_t left = text_.size() - pos_, limit = std::min(left, kMaxLineBytes + 1);
    const void* newline = std::memchr(begin, '\n', limit);
    size_t n = newline ? size_t(static_cast<const char*>(newline) - begin) : limit;
    if (const void* cr = std::memchr(begin, '\r', n)) n = size_t(static_cast<const char*>(cr) - begin);
    if (std::memchr(begin, '\0', n)) return BadInput(Where() + "NUL byte: binary data, not an OBJ text file");
    if (n > kMaxLineBytes)
      return BadInput(Where() + "longer than " + std::to_string(kMaxLineBytes) + " bytes: not an OBJ text file");
    *line = std::string_view(begin, n);
    pos_ += n;
    if (pos_ < text_.size()) pos_ += (text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n') ? 2 : 1;
    return true;
  }

  // `v x y z [w | r g b]`: three finite floats, the rest ignored.
  Status Vertex(std::string_view line, size_t pos, Mesh* mesh) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      const std::string_view token = NextToken(line, &pos);
      auto where = [&] { return Where() + "vertex " + std::to_string(mesh->positions.size()) + ": "; };
      if (token.empty()) return BadInput(where() + "has fewer than 3 coordinates");
      const char* why = mesh_io::ParseFloatToken(token, &p[k]);
      if (!why && !std::isfinite(p[k])) why = "is not finite";
      if (why) return BadInput(where() + "coordinate '" + std::string(token.substr(0, 40)) + "' " + why);
    }
    mesh->positions.push_back(p);
    return Status::Ok();
  }

  // `f v[/vt[/vn]] ...`: a line without corners is no face at all (tinyobjloader skipped it).
  void Face(std::string_view line, size_t pos, ObjFaces* faces) {
    const size_t face = faces->ends.size(), start = faces->corners.size();
    for (std::string_view token = NextToken(line, &pos); !token.empty(); token = NextToken(line, &pos)) {
      std::string why = Corner(token, &faces->corners);
      if (!why.empty()) {
        faces->error = "face " + std::to_string(face) + ": " + why;
        faces->corners.resize(start);
        return;
      }
    }
    if (faces->corners.size() > start) faces->ends.push_back(faces->corners.size());
  }

  // One corner: the vertex index (1-based, positive) and optional texture / normal indices.
  static std::string Corner(std::string_view token, std::vector<uint32_t>* corners) {
    const size_t slash = token.find('/');
    const std::string_view v = token.substr(0, slash);
    int64_t index = 0;
    if (!PlainIndex(v, &index)) {  // signs, overflow, junk: the careful parser names the fault
      const char* why = mesh_io::ParseIntegerToken(v, &index);
      if (why) return "index '" + std::string(v.substr(0, 40)) + "' " + why;
    }
    if (index == 0) return "index 0 (OBJ indices start at 1)";
    if (index < 0) return "negative index " + std::to_string(index) + " (relative indices are not supported)";
    if (index > int64_t(format::kMaxVerticesPerFrame))
      return "index " + std::to_string(index) + " out of range (at most " + std::to_string(format::kMaxVerticesPerFrame) +
             " vertices a frame)";
    if (slash != std::string_view::npos && !ValidExtras(token.substr(slash + 1)))
      return "corner '" + std::string(token.substr(0, 40)) + "' is not v, v/vt, v//vn or v/vt/vn";
    corners->push_back(uint32_t(index - 1));
    return "";
  }

  // 1 to 9 digits (below 2^31, cannot overflow): the common case, without from_chars.
  static bool PlainIndex(std::string_view v, int64_t* out) {
    if (v.empty() || v.size() > 9) return false;
    int64_t x = 0;
    for (char c : v) {
      if (c < '0' || c > '9') return false;
      x = x * 10 + (c - '0');
    }
    *out = x;
    return true;
  }

  // "vt", "vt/vn" or "/vn" after the first slash: integers or empty.
  static bool ValidExtras(std::string_view rest) {
    const size_t slash = rest.find('/');
    if (slash != std::string_view::npos && rest.find('/', slash + 1) != std::string_view::npos) return false;
    for (std::string_view part : {rest.substr(0, slash), slash == std::string_view::npos ? std::string_view() : rest.substr(slash + 1)}) {
      int64_t ignored = 0;
      if (!part.empty() && mesh_io::ParseIntegerToken(part, &ignored)) return false;
    }
    return true;
  }

  std::string_view text_;
  const std::string& name_;
  size_t pos_ = 0, line_number_ = 0;
};

std::string CheckRange(const ObjFaces& faces, size_t vertex_count) {
  size_t begin = 0;
  for (size_t f = 0; f < faces.ends.size(); begin = faces.ends[f++])
    for (size_t i = begin; i < faces.ends[f]; ++i)
      if (faces.corners[i] >= vertex_count)
        return "face " + std::to_string(f) + ": index " + std::to_string(uint64_t(faces.corners[i]) + 1) +
               " out of range (" + std::to_string(vertex_count) + " vertices)";
  return faces.error;  // after every stored face, which all come before it
}

}  // namespace

Expected<Mesh> DecodeObj(std::string_view text, const std::string& name, MeshCleanReport* report) {
  Mesh mesh;
  ObjFaces faces;
  EDMC_RETURN_IF_ERROR(ObjParser(text, name).Run(&mesh, &faces));
  const std::string why = CheckRange(faces, mesh.positions.size());
  if (!why.empty()) return BadInput(Prefix(name) + why);
  MeshCleanReport parsed;
  mesh.faces.reserve(faces.corners.size() / 3);
  size_t begin = 0;
  for (size_t end : faces.ends) {
    mesh_io::AppendPolygon(std::span<const uint32_t>(faces.corners.data() + begin, end - begin), &mesh, &parsed);
    begin = end;
  }
  return mesh_io::FinishMesh(std::move(mesh), name, parsed, report);
}

Expected<Mesh> ReadObj(const std::string& path, MeshCleanReport* report) {
  EDMC_ASSIGN_OR_RETURN(const MappedFile file, MappedFile::Open(path, kMaxMeshFileBytes));
  return DecodeObj(file.text(), path, report);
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
