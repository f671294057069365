// Decoded frames out to files players read: OBJ and PLY (codec/io), per-frame Draco (.drc) and
// glTF binary (.glb, optionally Draco-compressed), plus a manifest listing the files. What
// `edmc decode --format` and edmc::api::ExportFrames write.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codec/core/status.h"
#include "codec/export/draco_export.h"
#include "codec/geometry/mesh.h"

namespace edmc {

enum class ExportFormat { kObj, kPly, kDrc, kGlb };

// "obj", "ply", "drc", "glb" (kUsage naming the choices otherwise).
Expected<ExportFormat> ParseExportFormat(const std::string& name);
const char* ExportExtension(ExportFormat format);

struct ExportSettings {
  ExportFormat format = ExportFormat::kObj;
  DracoExportSettings draco;  // drc, and glb with glb_draco
  bool glb_draco = false;     // glb: KHR_draco_mesh_compression
};

// kUsage for Draco settings out of range or glb_draco with another format than glb.
Status ValidateExportSettings(const ExportSettings& settings);

// "frame_0007.glb": the name of the frame at position `index`, as `edmc decode` numbers them.
std::string ExportFileName(size_t index, ExportFormat format);

// Writes `mesh` to `path` in the settings' format, atomically (WriteFileAtomic's rules for
// overwrite and sync). kBadInput for a mesh the format cannot hold (an empty one).
Status WriteExportedFrame(const std::string& path, const Mesh& mesh, const ExportSettings& settings, bool overwrite,
                          bool sync = true);

// A frame as the manifest lists it.
struct ManifestFrame {
  uint32_t index = 0;  // position in the sequence
  std::string file;    // name inside the folder
  char type = '-';     // 'I' or 'P' when from a stream
};

// manifest.json, for players: {"generator", "format", "draco", "fps", "frame_count",
// "frames": [{"index", "file", "time", "type"}]} (docs/export.md).
inline constexpr char kManifestName[] = "manifest.json";
std::string ManifestJson(const std::vector<ManifestFrame>& frames, const ExportSettings& settings, double fps);

}  // namespace edmc
