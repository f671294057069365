#include "codec/export/export_folder.h"

#include "codec/core/file_util.h"

namespace edmc {

Expected<ExportFolder> ExportFolder::Open(const std::string& dir, const ExportSettings& settings, bool overwrite) {
  EDMC_RETURN_IF_ERROR(ValidateExportSettings(settings));
  EDMC_ASSIGN_OR_RETURN(OutputFolder folder, OutputFolder::Open(dir, overwrite));
  return ExportFolder(std::move(folder), settings);
}

Status ExportFolder::Add(uint32_t index, const Mesh& mesh, char type) {
  const std::string name = ExportFileName(index, settings_.format);
  EDMC_ASSIGN_OR_RETURN(const std::string path, folder_.PathFor(name));
  frames_.push_back({index, name, type});
  return WriteExportedFrame(path, mesh, settings_, true, /*sync=*/false);  // the folder is synced at Commit
}

Status ExportFolder::Commit(std::optional<double> manifest_fps) {
  if (manifest_fps) {
    if (!(*manifest_fps > 0)) return UsageError("the manifest's frame rate must be positive");
    EDMC_ASSIGN_OR_RETURN(const std::string path, folder_.PathFor(kManifestName));
    EDMC_RETURN_IF_ERROR(WriteFileAtomic(path, ManifestJson(frames_, settings_, *manifest_fps), true, /*sync=*/false));
  }
  return folder_.Commit();
}

}  // namespace edmc
