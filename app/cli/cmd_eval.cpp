// edmc eval SOURCE DECODED
#include <cstdio>
#include <cstring>
#include <fstream>

#include "app/cli/commands.h"
#include "app/cli/eval_report.h"
#include "app/cli/progress_printer.h"
#include "app/common/args.h"
#include "app/common/exit_codes.h"
#include "codec/decoder.h"
#include "codec/metrics/evaluation.h"
#include "codec/core/file_util.h"
#include "codec/core/format.h"
#include "codec/io/sequence.h"

namespace edmc::cli {

namespace {

CommandSpec EvalSpec() {
  return {"eval", "SOURCE DECODED [options]",
          "Measures the distortion of DECODED against SOURCE (METRO-style surface distance, both\n"
          "directions) and, when DECODED is an .edm stream (decoded in memory), its rate in bpvf.",
          2,
          {{"--json", "", "FILE|-", "write the report as JSON (- for stdout)"},
           {"--csv", "", "FILE", "write the per-frame table as CSV"},
           {"--frames", "", "A:B[:STEP]", "frames of SOURCE to compare (default all)"},
           {"--samples", "", "N", "surface samples per face (default 10)"},
           {"--yes", "-y", "", "overwrite existing report files"}}};
}

// A stream is recognised by its magic, whatever its name; folders and patterns are sequences.
bool IsStream(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  return in.read(head, 8) && !std::memcmp(head, format::kMagic, 8);
}

struct Decoded {
  std::vector<Mesh> meshes;
  std::vector<FrameInfo> infos;
  uint64_t bits = 0;
};

Expected<Decoded> LoadDecoded(const std::string& path, const FrameRange& range, Progress* progress) {
  Decoded d;
  if (IsStream(path)) {
    EDMC_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes, ReadFileBytes(path));
    Expected<DecodeResult> r = DecodeSequence(bytes, progress);
    if (!r.ok()) return r.status().WithContext(path);
    for (ReconstructedFrame& f : r->frames) {
      d.infos.push_back(f.info);
      d.meshes.push_back(std::move(f.mesh));
    }
    d.bits = uint64_t(bytes.size()) * 8;
    return d;
  }
  EDMC_ASSIGN_OR_RETURN(Sequence s, LoadSequence(path, range));
  d.meshes = std::move(s.frames);
  return d;
}

Status WriteReport(const std::string& target, const std::string& text, bool overwrite) {
  if (target.empty()) return Status::Ok();
  if (target == "-") return std::fputs(text.c_str(), stdout), Status::Ok();
  return WriteFileAtomic(target, text, overwrite);
}

}  // namespace

int RunEval(int argc, char** argv) {
  int exit_code = kExitOk;
  std::optional<Args> args = ParseCommand(EvalSpec(), argc, argv, &exit_code);
  if (!args) return exit_code;
  bool quiet = args->has("--quiet"), overwrite = args->has("--yes");
  Expected<FrameRange> range = ParseFrameRange(args->get("--frames", "::"));
  if (!range.ok()) return Fail(range.status());
  MetricOptions options;
  Expected<int> samples = args->GetInt("--samples", options.samples_per_face);
  if (!samples.ok() || *samples < 1) return Fail(UsageError("--samples expects a positive integer"));
  options.samples_per_face = *samples;

  Progress progress;
  ProgressPrinter printer("eval", &progress, quiet);
  Expected<Sequence> source = LoadSequence(args->positionals()[0], *range);
  if (!source.ok()) return Fail(source.status());
  Expected<Decoded> decoded = LoadDecoded(args->positionals()[1], *range, &progress);
  if (!decoded.ok()) return Fail(decoded.status());
  std::vector<const Mesh*> views;
  for (const Mesh& m : decoded->meshes) views.push_back(&m);
  Expected<SequenceEvaluation> e = EvaluateSequence(source->frames, views, decoded->infos, decoded->bits, options, &progress);
  if (!e.ok()) return Fail(e.status());
  bool json_to_stdout = args->get("--json") == "-";
  if (!json_to_stdout) std::fputs(EvalTable(*e).c_str(), stdout);
  if (Status s = WriteReport(args->get("--json"), EvalJson(*e), overwrite); !s.ok()) return Fail(s);
  if (Status s = WriteReport(args->get("--csv"), EvalCsv(*e), overwrite); !s.ok()) return Fail(s);
  return kExitOk;
}

}  // namespace edmc::cli
