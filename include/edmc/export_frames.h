// edmc public API: frames out to the files volumetric-video players read, as `edmc decode
// --format` writes them (docs/export.md):
//
//   edmc::api::ExportOptions o;
//   o.glb_draco = true;
//   edmc::api::Status s = edmc::api::ExportFrames(frames, "out", "glb", o);
//
// Formats: "obj" (9 significant digits), "ply" (binary), "drc" (one Draco bitstream per frame,
// which Draco's own draco_decoder reads) and "glb" (glTF 2.0 binary, valid under the Khronos
// glTF-Validator; with glb_draco its mesh is Draco-compressed, KHR_draco_mesh_compression).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "edmc/export.h"
#include "edmc/frame.h"
#include "edmc/status.h"

namespace edmc::api {

struct ExportOptions {
  // Draco ("drc", and "glb" with glb_draco): position quantisation bits (1..20) and compression
  // level (0..10). `edmc decode` takes a stream's own I-frame values; 11 and 7 are the encoder's
  // defaults.
  int draco_qp = 11;
  int draco_level = 7;
  bool glb_draco = false;     // "glb" only: KHR_draco_mesh_compression
  bool manifest = false;      // also write manifest.json (the files in order, their times)
  double fps = 30;            // the manifest's frame rate (> 0)
  uint32_t first_index = 0;   // the number of frames[0] in the file names (frame_%04d)
  bool overwrite = false;     // replace files of the same names already in the folder
};

// Writes frames[i] as folder/frame_%04d.<format>, numbered from options.first_index. The
// folder is created if missing (its parent must exist); the files appear at once, and a call
// that fails leaves none behind. Each frame is written as given (indices checked, nothing
// cleaned). kUsage for an unknown format or options out of range, kBadInput for no frames or a
// malformed frame, kIoError when the folder cannot be written or a file exists (!overwrite).
EDMC_API Status ExportFrames(const std::vector<Frame>& frames, const std::string& folder, const std::string& format,
                             const ExportOptions& options = {});

}  // namespace edmc::api
