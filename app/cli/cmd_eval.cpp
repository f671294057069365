// edmc eval SOURCE DECODED
#include <cstdio>
#include <optional>

#include "app/cli/commands.h"
#include "app/cli/eval_report.h"
#include "codec/export/output_folder.h"
#include "app/cli/progress_printer.h"
#include "app/common/args.h"
#include "app/common/exit_codes.h"
#include "codec/core/file_util.h"
#include "codec/core/parallel.h"
#include "codec/evaluate.h"

namespace edmc::cli {

namespace {

CommandSpec EvalSpec() {
  return {"eval", "SOURCE DECODED [options]",
          "Measures the distortion of DECODED against SOURCE (METRO-style surface distance, both\n"
          "directions) and, when DECODED is an .edm stream, its rate in bpvf. A stream is decoded one GoF at\n"
          "a time; its frame i is compared with SOURCE frame F + i, F being the first frame it was encoded\n"
          "from (--frames A:... at encode time). --mpeg adds MPEG's D1 (point-to-point) and D2\n"
          "(point-to-plane) PSNR on point clouds sampled as V-DMC's mmetric does (grid sampling over the\n"
          "source sequence's bounding box, plus the vertices), per frame and as the mean over frames.",
          2,
          {{"--json", "", "FILE|-", "write the report as JSON (- for stdout)"},
           {"--csv", "", "FILE", "write the per-frame table as CSV"},
           {"--frames", "", "A:B[:STEP]", "frames of SOURCE to compare (default: all, or for a stream the frames it holds)"},
           {"--samples", "", "N", "surface samples per face (default 10)"},
           {"--mpeg", "", "", "also D1/D2 MSE and PSNR (MPEG pc_error on mmetric-style grid samples)"},
           {"--peak", "", "P|side|diag", "PSNR peak: a number, the largest side of the source sequence's box\n"
                                          "(side, the default, as V-DMC's test model) or its diagonal (diag)"},
           {"--mpeg-grid", "", "N", "sampling grid lines along the box's largest side (default 1024, V-DMC's CTC)"},
           {"--threads", "", "N", "worker threads, 0 = every core (default 0); the figures are the same for any N"},
           {"--yes", "-y", "", "overwrite existing report files"}}};
}

Status WriteReport(const std::string& target, const std::string& text, bool overwrite) {
  if (target.empty()) return Status::Ok();
  if (target == "-") return std::fputs(text.c_str(), stdout), Status::Ok();
  return WriteFileAtomic(target, text, overwrite);
}

// --mpeg, --peak and --mpeg-grid into MPEG options (none without --mpeg; the others then refused).
Expected<std::optional<MpegOptions>> MpegFlags(const Args& args) {
  if (!args.has("--mpeg")) {
    for (const char* flag : {"--peak", "--mpeg-grid"})
      if (args.has(flag)) return UsageError(std::string(flag) + " needs --mpeg");
    return std::optional<MpegOptions>();
  }
  MpegOptions m;
  EDMC_ASSIGN_OR_RETURN(m.grid_size, args.GetInt("--mpeg-grid", m.grid_size));
  if (m.grid_size < 2 || m.grid_size > 8192) return UsageError("--mpeg-grid expects 2..8192");
  const std::string peak = args.get("--peak", "side");
  if (peak == "diag") {
    m.peak_rule = MpegOptions::PeakRule::kDiagonal;
  } else if (peak != "side") {
    EDMC_ASSIGN_OR_RETURN(m.peak, args.GetNumber("--peak", 0));
    if (!(m.peak > 0)) return UsageError("--peak expects a positive number, side or diag");
  }
  return std::optional<MpegOptions>(m);
}

}  // namespace

int RunEval(int argc, char** argv) {
  int exit_code = kExitOk;
  std::optional<Args> args = ParseCommand(EvalSpec(), argc, argv, &exit_code);
  if (!args) return exit_code;
  bool quiet = args->has("--quiet"), overwrite = args->has("--yes");
  Expected<FrameRange> range = ParseFrameRange(args->get("--frames", "::"));
  if (!range.ok()) return Fail(range.status());
  EvaluationOptions options;
  Expected<int> samples = args->GetInt("--samples", options.metro.samples_per_face);
  if (!samples.ok() || *samples < 1) return Fail(UsageError("--samples expects a positive integer"));
  options.metro.samples_per_face = *samples;
  Expected<std::optional<MpegOptions>> mpeg = MpegFlags(*args);
  if (!mpeg.ok()) return Fail(mpeg.status());
  options.mpeg = *mpeg;

  Expected<int> threads = args->GetInt("--threads", 0);
  if (!threads.ok() || *threads < 0) return Fail(UsageError("--threads expects a count >= 0"));
  for (const char* flag : {"--json", "--csv"})  // report files follow the output rule, checked before the work
    if (const std::string f = args->get(flag); !f.empty() && f != "-")
      if (Status s = CheckOutputFile(f, overwrite); !s.ok()) return Fail(s);

  Progress progress;
  Expected<SequenceEvaluation> e = InternalError("not run");
  {
    ProgressPrinter printer("eval", &progress, quiet);
    const std::string source = args->positionals()[0], decoded = args->positionals()[1];
    const std::optional<FrameRange> picked = args->has("--frames") ? std::optional<FrameRange>(*range) : std::nullopt;
    RunWithThreads(*threads, [&] { e = EvaluatePaths(source, decoded, picked, options, &progress); });
  }
  if (!e.ok()) return Fail(e.status());
  bool json_to_stdout = args->get("--json") == "-";
  if (!json_to_stdout) std::fputs(EvalTable(*e).c_str(), stdout);
  if (Status s = WriteReport(args->get("--json"), EvalJson(*e), overwrite); !s.ok()) return Fail(s);
  if (Status s = WriteReport(args->get("--csv"), EvalCsv(*e), overwrite); !s.ok()) return Fail(s);
  return kExitOk;
}

}  // namespace edmc::cli
