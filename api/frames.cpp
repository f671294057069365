// The public API's frames, progress and version (include/edmc/frame.h, edmc.h).
#include <cstring>

#include "api/convert.h"
#include "codec/io/clean.h"
#include "codec/io/mesh_io.h"
#include "codec/io/mesh_io_internal.h"
#include "codec/io/sequence.h"
#include "edmc/edmc.h"

namespace edmc::api {

Status ToApi(const edmc::Status& s) {
  switch (s.code()) {
    case edmc::ErrorCode::kOk: return {};
    case edmc::ErrorCode::kUsage: return {ErrorCode::kUsage, s.message()};
    case edmc::ErrorCode::kBadInput: return {ErrorCode::kBadInput, s.message()};
    case edmc::ErrorCode::kCorruptStream: return {ErrorCode::kCorruptStream, s.message()};
    case edmc::ErrorCode::kIoError: return {ErrorCode::kIoError, s.message()};
    case edmc::ErrorCode::kCancelled: return {ErrorCode::kCancelled, s.message()};
    case edmc::ErrorCode::kInternal: break;
  }
  return {ErrorCode::kInternal, s.message()};
}

edmc::Expected<Mesh> ToMesh(const Frame& frame, const std::string& name, bool clean) {
  if (frame.positions.size() % 3 || frame.faces.size() % 3)
    return BadInput(name + ": positions and faces must hold 3 numbers per vertex and per triangle (got " +
                    std::to_string(frame.positions.size()) + " and " + std::to_string(frame.faces.size()) + ")");
  Mesh mesh;
  mesh.positions.resize(frame.vertex_count());
  for (size_t v = 0; v < mesh.positions.size(); ++v)
    mesh.positions[v] = Vec3(frame.positions[3 * v], frame.positions[3 * v + 1], frame.positions[3 * v + 2]);
  mesh.faces.resize(frame.face_count());
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    mesh.faces[f] = {frame.faces[3 * f], frame.faces[3 * f + 1], frame.faces[3 * f + 2]};
  if (!clean) {
    EDMC_RETURN_IF_ERROR(ValidateMesh(mesh, name));
    return mesh;
  }
  EDMC_ASSIGN_OR_RETURN(mesh, mesh_io::FinishMesh(std::move(mesh), name, {}, nullptr));
  EDMC_RETURN_IF_ERROR(CheckCoordinateRange(mesh, name));
  return mesh;
}

edmc::Expected<std::vector<Mesh>> ToMeshes(const std::vector<Frame>& frames, const char* what) {
  if (frames.empty()) return BadInput(std::string(what) + ": no frames");
  std::vector<Mesh> meshes;
  meshes.reserve(frames.size());
  for (size_t t = 0; t < frames.size(); ++t) {
    EDMC_ASSIGN_OR_RETURN(Mesh m, ToMesh(frames[t], std::string(what) + " frame " + std::to_string(t)));
    meshes.push_back(std::move(m));
  }
  return meshes;
}

Frame ToFrame(const Mesh& mesh) {
  Frame f;
  f.positions.resize(3 * mesh.vertex_count());
  if (!mesh.positions.empty()) std::memcpy(f.positions.data(), mesh.position_data(), f.positions.size() * sizeof(float));
  f.faces.reserve(3 * mesh.face_count());
  for (const Face& face : mesh.faces) f.faces.insert(f.faces.end(), face.begin(), face.end());
  return f;
}

FrameFacts ToFacts(const FrameInfo& info) {
  FrameFacts f;
  f.index = info.index;
  f.type = info.type == format::FrameType::kIntra ? FrameType::kIntra : FrameType::kPredicted;
  f.gof = info.gof;
  f.bits = info.bits;
  f.residual_bits = info.residual_bits;
  f.source_vertices = info.source_vertices;
  return f;
}

Result<std::vector<Frame>> ReadFrames(const std::string& input, int64_t first, int64_t end) {
  edmc::Expected<std::vector<std::string>> paths = ListSequenceFrames(input, FrameRange{first, end, 1});
  if (!paths.ok()) return ToApi(paths.status());
  std::vector<Frame> frames;
  for (const std::string& path : *paths) {
    edmc::Expected<Mesh> m = ReadMesh(path);
    if (!m.ok()) return ToApi(m.status());
    frames.push_back(ToFrame(*m));
  }
  return frames;
}

Status WriteFrame(const std::string& path, const Frame& frame, bool overwrite) {
  edmc::Expected<Mesh> m = ToMesh(frame, path, /*clean=*/false);
  if (!m.ok()) return ToApi(m.status());
  return ToApi(WriteMesh(path, *m, overwrite));
}

Progress::Progress() : impl_(std::make_unique<Impl>()) {}
Progress::~Progress() = default;
void Progress::Cancel() { impl_->progress.cancel.store(true); }
bool Progress::cancelled() const { return impl_->progress.cancelled(); }
std::string Progress::stage() const { return StageName(edmc::Stage(impl_->progress.stage.load())); }
int Progress::done() const { return impl_->progress.done.load(); }
int Progress::total() const { return impl_->progress.total.load(); }

const char* Version() { return EDMC_VERSION_STRING; }

}  // namespace edmc::api
