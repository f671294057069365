// edmc encode INPUT -o OUT.edm
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "api/encode_options.h"
#include "app/cli/commands.h"
#include "codec/export/output_folder.h"
#include "app/cli/progress_printer.h"
#include "app/common/encoder_flags.h"
#include "app/common/exit_codes.h"
#include "codec/core/parallel.h"
#include "codec/encoder.h"
#include "codec/core/file_util.h"
#include "codec/io/sequence.h"

namespace edmc::cli {

namespace {

CommandSpec EncodeSpec() {
  CommandSpec spec{"encode", "INPUT -o OUT.edm [options]",
                   "Encodes a sequence: a folder of .obj/.ply frames, a printf pattern such as\n"
                   "dir/frame_%04d.obj, or one mesh file. Frames are taken in numeric order.",
                   1, EncoderFlagSpecs()};
  spec.flags.push_back({"--output", "-o", "OUT.edm", "the stream to write (required)"});
  for (const FlagSpec& f : EncoderInputFlagSpecs()) spec.flags.push_back(f);  // --frames, --bbox-from
  spec.flags.push_back({"--yes", "-y", "", "overwrite OUT.edm if it exists"});
  return spec;
}

// Frames the GoF size made P-frames but the encoder sent as I-frames: the safety net is a
// warning (the prediction failed), the others a count on stderr (mode decision, quality target).
void ReportDecisions(const EncodeResult& r, bool quiet) {
  size_t decided = 0;
  for (const EncodedFrame& f : r.frames) {
    if (f.decision.empty()) continue;
    if (f.decision.find("passes the bound") != std::string::npos)
      std::fprintf(stderr, "edmc: warning: frame %u coded as an I-frame: %s\n", f.info.index, f.decision.c_str());
    else
      ++decided;
  }
  if (decided && !quiet)
    std::fprintf(stderr, "edmc: %zu frames coded as I-frames by the mode decision or the quality target (edmc info)\n",
                 decided);
}

}  // namespace

int RunEncode(int argc, char** argv) {
  int exit_code = kExitOk;
  std::optional<Args> args = ParseCommand(EncodeSpec(), argc, argv, &exit_code);
  if (!args) return exit_code;
  std::string out = args->get("--output");
  if (out.empty()) return Fail(UsageError("edmc encode: -o OUT.edm is required"));
  bool overwrite = args->has("--yes"), quiet = args->has("--quiet");
  if (Status s = CheckOutputFile(out, overwrite); !s.ok()) return Fail(s);  // before minutes of work

  EncoderSettings settings;
  settings.vertex_errors = false;  // the CLI never shows a per-vertex error map
  settings.keep_frames = false;    // nor the reconstruction: memory follows the GoF
  if (Status s = ApplyEncoderFlags(*args, &settings); !s.ok()) return Fail(s);
  // An explicit --nodes past a quarter of the vertices is refused, not run for minutes (the
  // default 150 is left to the encoder, which clamps it on a small mesh as it always did).
  if (args->has("--nodes")) settings.max_node_share = 0.25;
  Expected<FrameRange> range = ParseFrameRange(args->get("--frames", "::"));
  if (!range.ok()) return Fail(range.status());
  settings.first_frame = uint32_t(range->first);
  Expected<std::vector<std::string>> paths = ListSequenceFrames(args->positionals()[0], *range);
  if (!paths.ok()) return Fail(paths.status());

  Progress progress;
  Expected<EncodeResult> encoded = [&]() -> Expected<EncodeResult> {
    ProgressPrinter printer("encode", &progress, quiet);
    Expected<EncodeResult> r = InternalError("not run");
    RunWithThreads(settings.threads, [&] {
      if (args->has("--bbox-from")) {
        Expected<Aabb> box = SequenceBoundingBox(args->get("--bbox-from"), &progress);
        if (!box.ok()) return void(r = box.status().WithContext("--bbox-from"));
        settings.bbox = *box;
      }
      FileFrames frames(*paths, size_t(settings.gof_size) + 1);
      r = EncodeSequence(frames, settings, EncodeTarget{out, overwrite}, &progress);
      if (r.ok() && !quiet && frames.cleaning().dropped())
        std::fprintf(stderr, "edmc: input cleaning: %s\n", frames.cleaning().Summary().c_str());
    });
    return r;
  }();
  if (!encoded.ok()) return Fail(encoded.status());
  ReportDecisions(*encoded, quiet);
  if (!quiet)
    std::fprintf(stderr, "edmc: %zu frames, %llu bytes, %.3f bpvf, %.2f s -> %s\n", encoded->frames.size(),
                 (unsigned long long)encoded->stream_bytes, encoded->bpvf(), encoded->seconds, out.c_str());
  return kExitOk;
}

}  // namespace edmc::cli
