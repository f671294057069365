#include "codec/export/frame_export.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iterator>

#include "codec/core/file_util.h"
#include "codec/export/gltf_export.h"
#include "codec/io/mesh_io.h"
#include "edmc/version.h"

namespace edmc {

namespace {

constexpr const char* kExtensions[] = {"obj", "ply", "drc", "glb"};

bool UsesDraco(const ExportSettings& s) {
  return s.format == ExportFormat::kDrc || (s.format == ExportFormat::kGlb && s.glb_draco);
}

}  // namespace

Expected<ExportFormat> ParseExportFormat(const std::string& name) {
  for (size_t i = 0; i < std::size(kExtensions); ++i)
    if (name == kExtensions[i]) return ExportFormat(i);
  return UsageError("--format must be obj, ply, drc or glb (got '" + name + "')");
}

const char* ExportExtension(ExportFormat format) { return kExtensions[size_t(format)]; }

Status ValidateExportSettings(const ExportSettings& s) {
  if (s.glb_draco && s.format != ExportFormat::kGlb) return UsageError("--glb-draco (Draco-compressed glTF) needs --format glb");
  if (!UsesDraco(s)) return Status::Ok();
  if (s.draco.qp < 1 || s.draco.qp > kMaxEncoderQp || s.draco.level < 0 || s.draco.level > 10)
    return UsageError("Draco export: quantisation bits must be in 1.." + std::to_string(kMaxEncoderQp) +
                      " and the level in 0..10 (got " + std::to_string(s.draco.qp) + " and " +
                      std::to_string(s.draco.level) + ")");
  return Status::Ok();
}

std::string ExportFileName(size_t index, ExportFormat format) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_%04zu.%s", index, ExportExtension(format));
  return name;
}

Status WriteExportedFrame(const std::string& path, const Mesh& mesh, const ExportSettings& s, bool overwrite,
                          bool sync) {
  EDMC_RETURN_IF_ERROR(ValidateExportSettings(s));
  switch (s.format) {
    case ExportFormat::kObj:
    case ExportFormat::kPly: return WriteMesh(path, mesh, overwrite, sync);  // the extension picks the format
    case ExportFormat::kDrc: {
      EDMC_ASSIGN_OR_RETURN(const std::vector<uint8_t> bytes, EncodeDrc(mesh, s.draco));
      return WriteFileAtomic(path, bytes, overwrite, sync);
    }
    case ExportFormat::kGlb: {
      EDMC_ASSIGN_OR_RETURN(const std::vector<uint8_t> bytes, EncodeGlb(mesh, {s.glb_draco, s.draco}));
      return WriteFileAtomic(path, bytes, overwrite, sync);
    }
  }
  return InternalError("unknown export format");
}

std::string ManifestJson(const std::vector<ManifestFrame>& frames, const ExportSettings& s, double fps) {
  nlohmann::ordered_json j;
  j["generator"] = "edmc " EDMC_VERSION_STRING;
  j["format"] = ExportExtension(s.format);
  j["draco"] = UsesDraco(s) ? nlohmann::ordered_json{{"quantization_bits", s.draco.qp}, {"level", s.draco.level}}
                            : nlohmann::ordered_json(nullptr);
  j["fps"] = fps;
  j["frame_count"] = frames.size();
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (size_t i = 0; i < frames.size(); ++i)
    list.push_back({{"index", frames[i].index}, {"file", frames[i].file}, {"time", double(i) / fps},
                    {"type", std::string(1, frames[i].type)}});
  j["frames"] = std::move(list);
  return j.dump(2) + "\n";
}

}  // namespace edmc
