// edmc decode IN.edm -o OUTDIR [--format obj|ply|drc|glb] | --null
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "app/cli/commands.h"
#include "app/cli/progress_printer.h"
#include "app/common/args.h"
#include "app/common/exit_codes.h"
#include "codec/core/file_util.h"
#include "codec/core/parallel.h"
#include "codec/decoder.h"
#include "codec/export/export_folder.h"
#include "codec/geometry/topology.h"
#include "codec/io/sequence.h"

namespace edmc::cli {

namespace {

CommandSpec DecodeSpec() {
  return {"decode", "IN.edm -o OUTDIR [options]",
          "Decodes the frames of a stream into OUTDIR as frame_0000.obj, frame_0001.obj, ... (numbered by\n"
          "their position in the stream). OUTDIR is created if missing (its parent must exist); the frames\n"
          "appear all at once, and a decode that fails leaves nothing behind. GoFs are decoded one at a\n"
          "time, so memory does not grow with the stream.\n"
          "For players (docs/export.md): drc writes each frame as a Draco bitstream, glb as a glTF 2.0\n"
          "binary (with --glb-draco its data Draco-compressed, KHR_draco_mesh_compression). Draco codes\n"
          "at the stream's own I-frame quantisation (qp bits) and level unless --draco-qp/--draco-level say\n"
          "otherwise: an I-frame then re-codes to the same grid, a P-frame is quantised on its own box.",
          1,
          {{"--output", "-o", "OUTDIR", "folder for the frames (required unless --null)"},
           {"--format", "", "obj|ply|drc|glb", "file format of the frames (default obj; ply is binary)"},
           {"--glb-draco", "--draco", "", "glb: compress each frame's mesh with Draco (KHR_draco_mesh_compression)"},
           {"--draco-qp", "", "N", "drc, --glb-draco: position quantisation bits (default: the stream's qp)"},
           {"--draco-level", "", "N", "drc, --glb-draco: Draco compression level 0..10 (default: the stream's)"},
           {"--manifest", "", "", "also write manifest.json: the frame files in order, their times and types"},
           {"--fps", "", "F", "frame rate the manifest states (default 30; the stream records none)"},
           {"--frames", "", "A:B", "decode only frames [A, B) of the stream: only the GoFs that hold them"},
           {"--null", "", "", "decode and write nothing; print the decoding speed (benchmarks)"},
           {"--threads", "", "N", "worker threads, 0 = every core (default 0)"},
           {"--yes", "-y", "", "overwrite existing frame files"}}};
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

// What to write: format, Draco settings (the stream's I-frame settings by default), manifest.
struct Output {
  ExportSettings settings;
  bool manifest = false;
  double fps = 30;
};

Expected<Output> OutputFlags(const Args& args, const SequenceHeader& header) {
  Output o;
  EDMC_ASSIGN_OR_RETURN(o.settings.format, ParseExportFormat(args.get("--format", "obj")));
  o.settings.glb_draco = args.has("--glb-draco");
  const bool draco = o.settings.format == ExportFormat::kDrc || o.settings.glb_draco;
  for (const char* flag : {"--draco-qp", "--draco-level"})
    if (args.has(flag) && !draco) return UsageError(std::string(flag) + " needs --format drc or --glb-draco");
  EDMC_ASSIGN_OR_RETURN(o.settings.draco.qp, args.GetInt("--draco-qp", header.qp));
  EDMC_ASSIGN_OR_RETURN(o.settings.draco.level, args.GetInt("--draco-level", header.level));
  // A stream may hold I-frames finer than the encoder takes today (up to qp 30): cap the default.
  if (!args.has("--draco-qp")) o.settings.draco.qp = std::min(o.settings.draco.qp, kMaxEncoderQp);
  EDMC_RETURN_IF_ERROR(ValidateExportSettings(o.settings));
  o.manifest = args.has("--manifest");
  if (args.has("--fps") && !o.manifest) return UsageError("--fps needs --manifest");
  EDMC_ASSIGN_OR_RETURN(o.fps, args.GetNumber("--fps", o.fps));
  if (!(o.fps > 0)) return UsageError("--fps expects a positive number");
  return o;
}

// Decodes [range) into `folder` (none: --null).
Status DecodeInto(const ParsedStream& stream, Range range, int threads, ExportFolder* folder, Progress* progress,
                  size_t* decoded) {
  Status status = Status::Ok();
  RunWithThreads(threads, [&] {
    status = DecodeFrames(stream, range.first, range.end, [&](ReconstructedFrame&& f) -> Status {
      ++*decoded;
      if (!folder) return Status::Ok();
      // Ghost vertices (in no face since its faces were deleted, method.md 7) are not output.
      return folder->Add(f.info.index, WithoutUnreferencedVertices(f.mesh), FrameTypeLetter(f.info.type));
    }, progress);
  });
  return status;
}

}  // namespace

int RunDecode(int argc, char** argv) {
  int exit_code = kExitOk;
  std::optional<Args> args = ParseCommand(DecodeSpec(), argc, argv, &exit_code);
  if (!args) return exit_code;
  const std::string dir = args->get("--output"), in = args->positionals()[0];
  const bool null_sink = args->has("--null"), overwrite = args->has("--yes"), quiet = args->has("--quiet");
  if (dir.empty() && !null_sink) return Fail(UsageError("edmc decode: -o OUTDIR is required (or --null)"));
  if (Expected<ExportFormat> f = ParseExportFormat(args->get("--format", "obj")); !f.ok()) return Fail(f.status());
  Expected<int> threads = args->GetInt("--threads", 0);
  if (!threads.ok() || *threads < 0) return Fail(UsageError("--threads expects a count >= 0"));

  Expected<MappedFile> file = MappedFile::Open(in, format::kMaxStreamFileBytes);
  if (!file.ok()) return Fail(file.status());
  Expected<ParsedStream> stream = ParseStream(file->data(), file->size());
  if (!stream.ok()) return Fail(stream.status().WithContext(in));
  Expected<Output> out = OutputFlags(*args, stream->content.header);
  if (!out.ok()) return Fail(out.status());
  Expected<Range> range = FramesToDecode(args->get("--frames"), stream->content.frames.size());
  if (!range.ok()) return Fail(range.status());
  std::optional<ExportFolder> folder;
  if (!null_sink) {
    Expected<ExportFolder> opened = ExportFolder::Open(dir, out->settings, overwrite);
    if (!opened.ok()) return Fail(opened.status());
    folder.emplace(std::move(opened).value());
  }

  Progress progress;
  size_t decoded = 0;
  const auto t0 = std::chrono::steady_clock::now();
  Status status = Status::Ok();
  {
    ProgressPrinter printer("decode", &progress, quiet || null_sink);
    status = DecodeInto(*stream, *range, *threads, folder ? &*folder : nullptr, &progress, &decoded);
  }
  if (!status.ok()) return Fail(status.WithContext(in));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (folder)
    if (Status s = folder->Commit(out->manifest ? std::optional<double>(out->fps) : std::nullopt); !s.ok()) return Fail(s);
  if (null_sink)
    std::printf("%zu frames decoded in %.3f s: %.1f frames/s\n", decoded, seconds, seconds > 0 ? decoded / seconds : 0.0);
  else if (!quiet)
    std::fprintf(stderr, "edmc: %zu frames decoded in %.2f s -> %s\n", decoded, seconds, dir.c_str());
  return kExitOk;
}

}  // namespace edmc::cli
