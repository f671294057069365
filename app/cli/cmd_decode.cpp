// edmc decode IN.edm -o OUTDIR
#include <cstdio>
#include <filesystem>

#include "app/cli/commands.h"
#include "app/cli/progress_printer.h"
#include "app/common/args.h"
#include "app/common/exit_codes.h"
#include "codec/decoder.h"
#include "codec/core/file_util.h"
#include "codec/io/mesh_io.h"

namespace edmc::cli {

namespace {

namespace fs = std::filesystem;

CommandSpec DecodeSpec() {
  return {"decode", "IN.edm -o OUTDIR [options]",
          "Decodes every frame of a stream into OUTDIR as frame_0000.obj, frame_0001.obj, ...",
          1,
          {{"--output", "-o", "OUTDIR", "folder for the frames (created if missing; required)"},
           {"--format", "", "obj|ply", "mesh format of the frames (default obj; ply is binary)"},
           {"--yes", "-y", "", "overwrite existing frame files"}}};
}

std::string FramePath(const std::string& dir, size_t t, const std::string& ext) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_%04zu.%s", t, ext.c_str());
  return (fs::path(dir) / name).string();
}

}  // namespace

int RunDecode(int argc, char** argv) {
  int exit_code = kExitOk;
  std::optional<Args> args = ParseCommand(DecodeSpec(), argc, argv, &exit_code);
  if (!args) return exit_code;
  std::string dir = args->get("--output"), ext = args->get("--format", "obj");
  if (dir.empty()) return Fail(UsageError("edmc decode: -o OUTDIR is required"));
  if (ext != "obj" && ext != "ply") return Fail(UsageError("--format must be obj or ply (got '" + ext + "')"));
  bool overwrite = args->has("--yes"), quiet = args->has("--quiet");

  Expected<std::vector<uint8_t>> bytes = ReadFileBytes(args->positionals()[0]);
  if (!bytes.ok()) return Fail(CorruptStream(bytes.status().message()));
  Progress progress;
  Expected<DecodeResult> decoded = [&] {
    ProgressPrinter printer("decode", &progress, quiet);
    return DecodeSequence(*bytes, &progress);
  }();
  if (!decoded.ok()) return Fail(decoded.status().WithContext(args->positionals()[0]));

  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir)) return Fail(IoError(dir + ": cannot create folder"));
  // Check every target first, so a refusal leaves nothing half-written.
  for (size_t t = 0; t < decoded->frames.size() && !overwrite; ++t)
    if (fs::exists(FramePath(dir, t, ext))) return Fail(IoError(FramePath(dir, t, ext) + ": exists (use -y to overwrite)"));
  for (size_t t = 0; t < decoded->frames.size(); ++t)
    if (Status s = WriteMesh(FramePath(dir, t, ext), decoded->frames[t].mesh, true); !s.ok()) return Fail(s);
  if (!quiet)
    std::fprintf(stderr, "edmc: %zu frames decoded in %.2f s -> %s\n", decoded->frames.size(), decoded->seconds, dir.c_str());
  return kExitOk;
}

}  // namespace edmc::cli
