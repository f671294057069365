// edmc eval SOURCE DECODED
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>

#include "app/cli/commands.h"
#include "app/cli/output_folder.h"
#include "app/cli/eval_report.h"
#include "app/cli/progress_printer.h"
#include "app/common/args.h"
#include "app/common/exit_codes.h"
#include "codec/core/parallel.h"
#include "codec/decoder.h"
#include "codec/io/frame_source.h"
#include "codec/metrics/evaluation.h"
#include "codec/core/file_util.h"
#include "codec/core/format.h"
#include "codec/io/sequence.h"

namespace edmc::cli {

namespace {

CommandSpec EvalSpec() {
  return {"eval", "SOURCE DECODED [options]",
          "Measures the distortion of DECODED against SOURCE (METRO-style surface distance, both\n"
          "directions) and, when DECODED is an .edm stream, its rate in bpvf. A stream is decoded one GoF at\n"
          "a time; its frame i is compared with SOURCE frame F + i, F being the first frame it was encoded\n"
          "from (--frames A:... at encode time).",
          2,
          {{"--json", "", "FILE|-", "write the report as JSON (- for stdout)"},
           {"--csv", "", "FILE", "write the per-frame table as CSV"},
           {"--frames", "", "A:B[:STEP]", "frames of SOURCE to compare (default: all, or for a stream the frames it holds)"},
           {"--samples", "", "N", "surface samples per face (default 10)"},
           {"--threads", "", "N", "worker threads, 0 = every core (default 0); the figures are the same for any N"},
           {"--yes", "-y", "", "overwrite existing report files"}}};
}

// A stream is recognised by its magic, whatever its name; folders and patterns are sequences.
bool IsStream(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  return in.read(head, 8) && !std::memcmp(head, format::kMagic, 8);
}

// Compares a stream's frames with their source, one GoF at a time (memory O(GoF)). Stream frame
// i is source position header.first_frame + i; --frames picks source positions, and only the
// GoFs holding them are decoded.
Expected<SequenceEvaluation> EvaluateStream(const std::string& source_input, const std::string& path,
                                            const std::optional<FrameRange>& range, const MetricOptions& options,
                                            Progress* progress) {
  EDMC_ASSIGN_OR_RETURN(const MappedFile bytes, MappedFile::Open(path, format::kMaxStreamFileBytes));
  Expected<ParsedStream> stream = ParseStream(bytes.data(), bytes.size());
  if (!stream.ok()) return stream.status().WithContext(path);
  const size_t frames = stream->content.frames.size(), first = stream->content.header.first_frame;
  FrameRange wanted = range.value_or(FrameRange{int64_t(first), int64_t(first + frames), 1});
  EDMC_ASSIGN_OR_RETURN(std::vector<std::string> paths, ListSequenceFrames(source_input, wanted));
  std::vector<size_t> positions;  // source position of each listed path
  for (int64_t p = wanted.first; positions.size() < paths.size(); p += wanted.step) positions.push_back(size_t(p));
  for (size_t p : positions)
    if (p < first || p >= first + frames)
      return BadInput(path + ": holds source frames " + std::to_string(first) + ".." + std::to_string(first + frames - 1) +
                      ", not frame " + std::to_string(p));
  FileFrames source(std::move(paths), 2);
  SequenceEvaluator evaluator(options);
  size_t next = 0;  // index into positions
  uint64_t frame_bits = 0;
  EDMC_RETURN_IF_ERROR(DecodeFrames(*stream, positions.front() - first, positions.back() - first + 1,
                                    [&](ReconstructedFrame&& f) -> Status {
    if (next == positions.size() || f.info.index != positions[next] - first) return Status::Ok();  // skipped by STEP
    Report(progress, Stage::kEvaluating, int(next), int(positions.size()));
    EDMC_ASSIGN_OR_RETURN(const Mesh* src, source.Get(next));
    EDMC_RETURN_IF_ERROR(evaluator.Add(*src, f.mesh, f.info));
    frame_bits += f.info.bits;
    source.Release(++next);
    return Status::Ok();
  }, progress));
  // The rate of what was compared: the whole file, or for a part of it the chunks of its frames.
  return evaluator.Finish(range ? frame_bits : uint64_t(bytes.size()) * 8);
}

// Decoded frames from files: --frames applies to both sequences alike.
Expected<SequenceEvaluation> EvaluateFiles(const std::string& source_input, const std::string& decoded_input,
                                           const FrameRange& range, const MetricOptions& options, Progress* progress) {
  EDMC_ASSIGN_OR_RETURN(std::vector<std::string> source_paths, ListSequenceFrames(source_input, range));
  EDMC_ASSIGN_OR_RETURN(std::vector<std::string> decoded_paths, ListSequenceFrames(decoded_input, range));
  if (source_paths.size() != decoded_paths.size())
    return BadInput("the source has " + std::to_string(source_paths.size()) + " frames, the decoded sequence " +
                    std::to_string(decoded_paths.size()));
  FileFrames source(std::move(source_paths), 2), decoded(std::move(decoded_paths), 2);
  SequenceEvaluator evaluator(options);
  for (size_t t = 0; t < source.size(); ++t) {
    if (IsCancelled(progress)) return Cancelled();
    Report(progress, Stage::kEvaluating, int(t), int(source.size()));
    EDMC_ASSIGN_OR_RETURN(const Mesh* a, source.Get(t));
    EDMC_ASSIGN_OR_RETURN(const Mesh* b, decoded.Get(t));
    EDMC_RETURN_IF_ERROR(evaluator.Add(*a, *b, FrameInfo{}));
    source.Release(t + 1);
    decoded.Release(t + 1);
  }
  return evaluator.Finish(0);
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
    RunWithThreads(*threads, [&] {
      if (IsStream(decoded))
        e = EvaluateStream(source, decoded, args->has("--frames") ? std::optional<FrameRange>(*range) : std::nullopt,
                           options, &progress);
      else
        e = EvaluateFiles(source, decoded, *range, options, &progress);
    });
  }
  if (!e.ok()) return Fail(e.status());
  bool json_to_stdout = args->get("--json") == "-";
  if (!json_to_stdout) std::fputs(EvalTable(*e).c_str(), stdout);
  if (Status s = WriteReport(args->get("--json"), EvalJson(*e), overwrite); !s.ok()) return Fail(s);
  if (Status s = WriteReport(args->get("--csv"), EvalCsv(*e), overwrite); !s.ok()) return Fail(s);
  return kExitOk;
}

}  // namespace edmc::cli
