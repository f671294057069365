// edmc decode IN.edm -o OUTDIR | --null
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "app/cli/commands.h"
#include "app/cli/output_folder.h"
#include "app/cli/progress_printer.h"
#include "app/common/args.h"
#include "app/common/exit_codes.h"
#include "codec/core/file_util.h"
#include "codec/core/parallel.h"
#include "codec/decoder.h"
#include "codec/geometry/topology.h"
#include "codec/io/mesh_io.h"
#include "codec/io/sequence.h"

namespace edmc::cli {

namespace {

CommandSpec DecodeSpec() {
  return {"decode", "IN.edm -o OUTDIR [options]",
          "Decodes the frames of a stream into OUTDIR as frame_0000.obj, frame_0001.obj, ... (numbered by\n"
          "their position in the stream). OUTDIR is created if missing (its parent must exist); the frames\n"
          "appear all at once, and a decode that fails leaves nothing behind. GoFs are decoded one at a\n"
          "time, so memory does not grow with the stream.",
          1,
          {{"--output", "-o", "OUTDIR", "folder for the frames (required unless --null)"},
           {"--format", "", "obj|ply", "mesh format of the frames (default obj; ply is binary)"},
           {"--frames", "", "A:B", "decode only frames [A, B) of the stream: only the GoFs that hold them"},
           {"--null", "", "", "decode and write nothing; print the decoding speed (benchmarks)"},
           {"--threads", "", "N", "worker threads, 0 = every core (default 0)"},
           {"--yes", "-y", "", "overwrite existing frame files"}}};
}

std::string FrameName(size_t t, const std::string& ext) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_%04zu.%s", t, ext.c_str());
  return name;
}

struct Range {
  size_t first = 0, end = 0;
};

Expected<Range> FramesToDecode(const std::string& text, size_t frames) {
  if (text.empty()) return Range{0, frames};
  EDMC_ASSIGN_OR_RETURN(FrameRange r, ParseFrameRange(text));
  if (r.step != 1) return UsageError("--frames: decode takes A:B without a step");
  const size_t end = r.end < 0 ? frames : std::min<size_t>(size_t(r.end), frames);
  if (size_t(r.first) >= end)
    return UsageError("--frames " + text + " selects none of the stream's " + std::to_string(frames) + " frames");
  return Range{size_t(r.first), end};
}

}  // namespace

int RunDecode(int argc, char** argv) {
  int exit_code = kExitOk;
  std::optional<Args> args = ParseCommand(DecodeSpec(), argc, argv, &exit_code);
  if (!args) return exit_code;
  const std::string dir = args->get("--output"), ext = args->get("--format", "obj"), in = args->positionals()[0];
  const bool null_sink = args->has("--null"), overwrite = args->has("--yes"), quiet = args->has("--quiet");
  if (dir.empty() && !null_sink) return Fail(UsageError("edmc decode: -o OUTDIR is required (or --null)"));
  if (ext != "obj" && ext != "ply") return Fail(UsageError("--format must be obj or ply (got '" + ext + "')"));
  Expected<int> threads = args->GetInt("--threads", 0);
  if (!threads.ok() || *threads < 0) return Fail(UsageError("--threads expects a count >= 0"));

  Expected<MappedFile> file = MappedFile::Open(in, format::kMaxStreamFileBytes);
  if (!file.ok()) return Fail(file.status());
  Expected<ParsedStream> stream = ParseStream(file->data(), file->size());
  if (!stream.ok()) return Fail(stream.status().WithContext(in));
  Expected<Range> range = FramesToDecode(args->get("--frames"), stream->content.frames.size());
  if (!range.ok()) return Fail(range.status());
  std::optional<OutputFolder> folder;
  if (!null_sink) {
    Expected<OutputFolder> opened = OutputFolder::Open(dir, overwrite);
    if (!opened.ok()) return Fail(opened.status());
    folder.emplace(std::move(opened).value());
  }

  Progress progress;
  size_t decoded = 0;
  const auto t0 = std::chrono::steady_clock::now();
  Status status = Status::Ok();
  {
    ProgressPrinter printer("decode", &progress, quiet || null_sink);
    RunWithThreads(*threads, [&] {
      status = DecodeFrames(*stream, range->first, range->end, [&](ReconstructedFrame&& f) -> Status {
        ++decoded;
        if (!folder) return Status::Ok();
        EDMC_ASSIGN_OR_RETURN(std::string path, folder->PathFor(FrameName(f.info.index, ext)));
        // Ghost vertices (in no face since its faces were deleted, method.md 7) are not output.
        return WriteMesh(path, WithoutUnreferencedVertices(f.mesh), true, /*sync=*/false);  // folder synced at Commit
      }, &progress);
    });
  }
  if (!status.ok()) return Fail(status.WithContext(in));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (folder)
    if (Status s = folder->Commit(); !s.ok()) return Fail(s);
  if (null_sink)
    std::printf("%zu frames decoded in %.3f s: %.1f frames/s\n", decoded, seconds, seconds > 0 ? decoded / seconds : 0.0);
  else if (!quiet)
    std::fprintf(stderr, "edmc: %zu frames decoded in %.2f s -> %s\n", decoded, seconds, dir.c_str());
  return kExitOk;
}

}  // namespace edmc::cli
