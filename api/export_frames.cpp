// The public API's export (include/edmc/export_frames.h) over codec/export.
#include "edmc/export_frames.h"

#include "api/convert.h"
#include "codec/export/export_folder.h"

namespace edmc::api {

namespace {

edmc::Status Export(const std::vector<Frame>& frames, const std::string& folder, const std::string& format,
                    const ExportOptions& o) {
  edmc::ExportSettings settings;
  EDMC_ASSIGN_OR_RETURN(settings.format, edmc::ParseExportFormat(format));
  settings.draco = {o.draco_qp, o.draco_level};
  settings.glb_draco = o.glb_draco;
  if (o.manifest && !(o.fps > 0)) return edmc::UsageError("fps must be positive");
  if (frames.empty()) return edmc::BadInput("export: no frames");
  EDMC_ASSIGN_OR_RETURN(edmc::ExportFolder out, edmc::ExportFolder::Open(folder, settings, o.overwrite));
  for (size_t i = 0; i < frames.size(); ++i) {
    EDMC_ASSIGN_OR_RETURN(const Mesh mesh, ToMesh(frames[i], "frame " + std::to_string(i), /*clean=*/false));
    EDMC_RETURN_IF_ERROR(out.Add(o.first_index + uint32_t(i), mesh));
  }
  return out.Commit(o.manifest ? std::optional<double>(o.fps) : std::nullopt);
}

}  // namespace

Status ExportFrames(const std::vector<Frame>& frames, const std::string& folder, const std::string& format,
                    const ExportOptions& options) {
  return ToApi(Export(frames, folder, format, options));
}

}  // namespace edmc::api
