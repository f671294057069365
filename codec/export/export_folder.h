// A folder of exported frames (frame_0000.glb, ...) and, on request, their manifest, appearing
// whole or not at all (OutputFolder): what `edmc decode` and edmc::api::ExportFrames write.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "codec/core/status.h"
#include "codec/export/frame_export.h"
#include "codec/export/output_folder.h"

namespace edmc {

class ExportFolder {
 public:
  // kUsage for invalid settings; OutputFolder::Open's errors otherwise.
  static Expected<ExportFolder> Open(const std::string& dir, const ExportSettings& settings, bool overwrite);

  // Writes the frame at sequence position `index` (type 'I', 'P' or '-' for the manifest).
  Status Add(uint32_t index, const Mesh& mesh, char type = '-');
  // With `manifest_fps`, first writes manifest.json at that frame rate; then moves every file
  // into place.
  Status Commit(std::optional<double> manifest_fps);

 private:
  ExportFolder(OutputFolder folder, const ExportSettings& settings) : folder_(std::move(folder)), settings_(settings) {}
  OutputFolder folder_;
  ExportSettings settings_;
  std::vector<ManifestFrame> frames_;
};

}  // namespace edmc
