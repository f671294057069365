// Format dispatch by extension, and what both readers share: number tokens, polygon fans,
// and the validate-then-clean tail.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "codec/core/file_util.h"
#include "codec/io/mesh_io.h"
#include "codec/io/mesh_io_internal.h"

namespace edmc {

namespace {

std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

bool IsMeshFileName(const std::string& path) {
  const std::string ext = LowerExtension(path);
  return ext == ".obj" || ext == ".ply";
}

Expected<Mesh> ReadMesh(const std::string& path, MeshCleanReport* report) {
  const std::string ext = LowerExtension(path);
  if (ext != ".obj" && ext != ".ply")
    return BadInput(path + ": unsupported mesh format '" + ext + "' (expected .obj or .ply)");
  EDMC_ASSIGN_OR_RETURN(Mesh mesh, ext == ".obj" ? ReadObj(path, report) : ReadPly(path, report));
  // A frame for the codec (DecodeObj / DecodePly stay faithful to any finite float).
  EDMC_RETURN_IF_ERROR(CheckCoordinateRange(mesh, path));
  return mesh;
}

Status WriteMesh(const std::string& path, const Mesh& mesh, bool overwrite, bool sync) {
  const std::string ext = LowerExtension(path);
  if (ext != ".obj" && ext != ".ply")
    return UsageError(path + ": cannot write mesh format '" + ext + "' (use .obj or .ply)");
  Status valid = ValidateMesh(mesh, path);
  if (!valid.ok()) return InternalError("refusing to write an invalid mesh: " + valid.message());
  if (ext == ".obj") return WriteFileAtomic(path, EncodeObj(mesh), overwrite, sync);
  return WriteFileAtomic(path, EncodePly(mesh), overwrite, sync);
}

namespace mesh_io {

namespace {

constexpr const char* kOutOfRange = "is out of range";

std::string_view StripPlus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+') token.remove_prefix(1);  // from_chars refuses '+'
  return token;
}

template <typename T>
const char* ParseWhole(std::string_view token, T* out) {
  token = StripPlus(token);
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, *out);
  if (ec == std::errc::result_out_of_range) return kOutOfRange;
  if (ec != std::errc() || ptr != end) return "is not a number";
  return nullptr;
}

// from_chars says "out of range" for underflow as well as overflow; underflow (a negative
// exponent) is a number that rounds to zero, so it is accepted as a signed zero.
template <typename T>
const char* ParseReal(std::string_view token, T* out, const char* overflow) {
  const char* why = ParseWhole(token, out);
  if (why != kOutOfRange) return why;
  const size_t e = token.find_first_of("eE");
  if (e == std::string_view::npos || e + 1 >= token.size() || token[e + 1] != '-') return overflow;
  *out = token[0] == '-' ? T(-0.0) : T(0.0);
  return nullptr;
}

}  // namespace

const char* ParseFloatToken(std::string_view token, float* out) {
  return ParseReal(token, out, "overflows a float");
}

const char* ParseDoubleToken(std::string_view token, double* out) {
  return ParseReal(token, out, "overflows a double");
}

const char* ParseIntegerToken(std::string_view token, int64_t* out) {
  return ParseWhole(token, out);
}

void AppendPolygon(std::span<const uint32_t> corners, Mesh* mesh, MeshCleanReport* report) {
  if (corners.size() < 3) {
    ++report->degenerate_faces;
    return;
  }
  if (corners.size() > 3) ++report->polygons_triangulated;
  for (size_t i = 1; i + 1 < corners.size(); ++i)
    mesh->faces.push_back({corners[0], corners[i], corners[i + 1]});
}

Expected<Mesh> FinishMesh(Mesh mesh, const std::string& name, const MeshCleanReport& parsed,
                          MeshCleanReport* report) {
  const std::string prefix = Prefix(name);
  if (mesh.positions.empty()) return BadInput(prefix + "no vertices");
  if (mesh.faces.empty())
    return BadInput(prefix + "no faces (point clouds and line sets are not supported)");
  EDMC_RETURN_IF_ERROR(ValidateMesh(mesh, name));
  MeshCleanReport total = parsed;
  mesh = CleanMesh(std::move(mesh), &total);
  if (mesh.faces.empty()) return BadInput(prefix + "no faces left after cleaning (" + total.Summary() + ")");
  if (report) report->Add(total);
  return mesh;
}

}  // namespace mesh_io

}  // namespace edmc
