// edmc encode INPUT -o OUT.edm
#include <cstdio>
#include <filesystem>

#include "app/cli/commands.h"
#include "app/cli/progress_printer.h"
#include "app/common/encoder_flags.h"
#include "app/common/exit_codes.h"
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
  spec.flags.push_back({"--frames", "", "A:B[:STEP]", "frames [A, B) of the sorted list, every STEP-th"});
  spec.flags.push_back({"--yes", "-y", "", "overwrite OUT.edm if it exists"});
  return spec;
}

}  // namespace

int RunEncode(int argc, char** argv) {
  int exit_code = kExitOk;
  std::optional<Args> args = ParseCommand(EncodeSpec(), argc, argv, &exit_code);
  if (!args) return exit_code;
  std::string out = args->get("--output");
  if (out.empty()) return Fail(UsageError("edmc encode: -o OUT.edm is required"));
  bool overwrite = args->has("--yes"), quiet = args->has("--quiet");
  if (!overwrite && std::filesystem::exists(out)) return Fail(IoError(out + ": exists (use -y to overwrite)"));

  EncoderSettings settings;
  if (Status s = ApplyEncoderFlags(*args, &settings); !s.ok()) return Fail(s);
  Expected<FrameRange> range = ParseFrameRange(args->get("--frames", "::"));
  if (!range.ok()) return Fail(range.status());

  Progress progress;
  Expected<Sequence> seq = [&] {
    ProgressPrinter printer("load", &progress, quiet);
    return LoadSequence(args->positionals()[0], *range, [&](size_t done, size_t total) {
      progress.Set(Stage::kLoading, int(done), int(total));
      return true;
    });
  }();
  if (!seq.ok()) return Fail(seq.status());
  if (!quiet && seq->cleaning.dropped()) std::fprintf(stderr, "edmc: input cleaning: %s\n", seq->cleaning.Summary().c_str());

  Expected<EncodeResult> encoded = [&] {
    ProgressPrinter printer("encode", &progress, quiet);
    return EncodeSequence(seq->frames, settings, &progress);
  }();
  if (!encoded.ok()) return Fail(encoded.status());
  if (Status s = WriteFileAtomic(out, encoded->stream, overwrite); !s.ok()) return Fail(s);
  if (!quiet)
    std::fprintf(stderr, "edmc: %zu frames, %zu bytes, %.3f bpvf, %.2f s -> %s\n", encoded->frames.size(),
                 encoded->stream.size(), encoded->bpvf(), encoded->seconds, out.c_str());
  return kExitOk;
}

}  // namespace edmc::cli
