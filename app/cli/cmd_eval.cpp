// edmc eval SOURCE DECODED
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/eval_report.h"
#include "app/cli/report_file.h"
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
          "source sequence's bounding box, plus the vertices), per frame and as the mean over frames.\n"
          "DECODED read from mesh files has no rate of its own: --bits N or --rate-from FILES gives the\n"
          "size of what an external codec sent for those frames, so bits and bpvf are not 0.",
          2,
          {{"--json", "", "FILE|-", "write the report as JSON (- for stdout)"},
           {"--csv", "", "FILE", "write the per-frame table as CSV"},
           {"--bits", "", "N", "DECODED from files: the external codec's total bits for the frames evaluated"},
           {"--rate-from", "", "PATH[,PATH...]", "DECODED from files: the bits are 8x the size of these files (a folder:\n"
                                                 "its files, not recursive, hidden ones and manifest.json left out)"},
           {"--frames", "", "A:B[:STEP]", "frames of SOURCE to compare (default: all, or for a stream the frames it holds)"},
           {"--samples", "", "N", "surface samples per face (default 10)"},
           {"--mpeg", "", "", "also D1/D2 MSE and PSNR (MPEG pc_error on mmetric-style grid samples)"},
           {"--peak", "", "P|side|diag", "PSNR peak: a number, the largest side of the source sequence's box\n"
                                          "(side, the default, as V-DMC's test model) or its diagonal (diag)"},
           {"--mpeg-grid", "", "N", "sampling grid lines along the box's largest side (default 1024, V-DMC's CTC)"},
           {"--threads", "", "N", "worker threads, 0 = every core (default 0); the figures are the same for any N"},
           {"--yes", "-y", "", "overwrite existing report files"}}};
}

// Bytes of the files in a comma-separated list of files and folders (a folder: its regular files,
// not recursive, without hidden files or a manifest.json).
Expected<uint64_t> SizeOfFiles(const std::string& list) {
  namespace fs = std::filesystem;
  uint64_t bytes = 0;
  size_t files = 0;
  std::error_code ec;
  auto add = [&](const fs::path& p) {
    bytes += fs::file_size(p, ec);
    ++files;
    return !ec;
  };
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    if (fs::is_regular_file(item, ec)) {
      if (!add(item)) return BadInput("--rate-from: " + item + ": " + ec.message());
    } else if (fs::is_directory(item, ec)) {
      for (const fs::directory_entry& f : fs::directory_iterator(item, ec)) {
        const std::string name = f.path().filename().string();
        if (f.is_regular_file(ec) && name[0] != '.' && name != "manifest.json" && !add(f.path()))
          return BadInput("--rate-from: " + f.path().string() + ": " + ec.message());
      }
      if (ec) return BadInput("--rate-from: " + item + ": " + ec.message());
    } else {
      return BadInput("--rate-from: " + item + ": no such file or folder");
    }
  }
  if (!files) return BadInput("--rate-from " + list + ": no files");
  return bytes;
}

// The bits --bits or --rate-from give (nullopt: neither), refused for a stream, which has its own.
Expected<std::optional<uint64_t>> ExternalBits(const Args& args, const std::string& decoded) {
  const bool bits = args.has("--bits"), files = args.has("--rate-from");
  if (!bits && !files) return std::optional<uint64_t>();
  if (bits && files) return UsageError("give --bits or --rate-from, not both");
  if (IsStreamFile(decoded))
    return UsageError(std::string(bits ? "--bits" : "--rate-from") + ": " + decoded + " is a stream, which gives its own rate");
  if (files) {
    EDMC_ASSIGN_OR_RETURN(const uint64_t bytes, SizeOfFiles(args.get("--rate-from")));
    return std::optional<uint64_t>(8 * bytes);
  }
  const std::string text = args.get("--bits");
  uint64_t v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v == 0)
    return UsageError("--bits expects a positive integer, got '" + text + "'");
  return std::optional<uint64_t>(v);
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
    if (Status s = CheckReportTarget(args->get(flag), overwrite); !s.ok()) return Fail(s);
  const std::string source = args->positionals()[0], decoded = args->positionals()[1];
  Expected<std::optional<uint64_t>> external_bits = ExternalBits(*args, decoded);
  if (!external_bits.ok()) return Fail(external_bits.status());

  Progress progress;
  Expected<SequenceEvaluation> e = InternalError("not run");
  {
    ProgressPrinter printer("eval", &progress, quiet);
    const std::optional<FrameRange> picked = args->has("--frames") ? std::optional<FrameRange>(*range) : std::nullopt;
    RunWithThreads(*threads, [&] { e = EvaluatePaths(source, decoded, picked, options, &progress); });
  }
  if (!e.ok()) return Fail(e.status());
  if (*external_bits) e->bits = **external_bits;  // the frames keep no bits of their own (type '-')
  bool json_to_stdout = args->get("--json") == "-";
  if (!json_to_stdout) std::fputs(EvalTable(*e).c_str(), stdout);
  if (Status s = WriteReport(args->get("--json"), EvalJson(*e), overwrite); !s.ok()) return Fail(s);
  if (Status s = WriteReport(args->get("--csv"), EvalCsv(*e), overwrite); !s.ok()) return Fail(s);
  return kExitOk;
}

}  // namespace edmc::cli
