// The public API's evaluation (include/edmc/evaluate.h) over codec/evaluate.h, the code
// `edmc eval` runs.
#include "edmc/evaluate.h"

#include <cstdlib>

#include "api/convert.h"
#include "codec/core/file_util.h"
#include "codec/core/format.h"
#include "codec/core/parallel.h"
#include "codec/evaluate.h"

namespace edmc::api {
namespace {

edmc::Expected<EvaluationOptions> Options(const EvalOptions& o) {
  EvaluationOptions e;
  if (o.samples < 1) return UsageError("samples expects a positive integer");
  e.metro.samples_per_face = o.samples;
  if (!o.mpeg) return e;
  MpegOptions m;
  if (o.mpeg_grid < 2 || o.mpeg_grid > 8192) return UsageError("mpeg_grid expects 2..8192");
  m.grid_size = o.mpeg_grid;
  if (o.peak == "diag") {
    m.peak_rule = MpegOptions::PeakRule::kDiagonal;
  } else if (o.peak != "side") {
    char* end = nullptr;
    m.peak = std::strtod(o.peak.c_str(), &end);
    if (o.peak.empty() || *end || !(m.peak > 0)) return UsageError("peak expects a positive number, side or diag (got '" + o.peak + "')");
  }
  e.mpeg = m;
  return e;
}

std::optional<FrameRange> Range(const EvalOptions& o) {
  if (o.first == 0 && o.end < 0) return std::nullopt;
  return FrameRange{o.first, o.end, 1};
}

Evaluation ToEvaluation(const SequenceEvaluation& e) {
  Evaluation r;
  r.frames = e.frames.size();
  r.source_vertices = e.source_vertices;
  r.bits = e.bits;
  r.bpvf = e.bpvf();
  r.diag = e.summary.diag;
  r.rmse_seq = e.summary.rmse_seq;
  r.rmse_seq_over_diag = e.summary.rmse_seq_over_diag;
  r.hausdorff = e.summary.hausdorff;
  r.hausdorff_over_diag = e.summary.hausdorff_over_diag;
  if (e.mpeg) {
    r.mpeg = true;
    r.peak = e.mpeg->peak;
    r.grid_size = e.mpeg->grid_size;
    r.d1_psnr = e.mpeg->d1_psnr;
    r.d2_psnr = e.mpeg->d2_psnr;
    r.d1_mse = e.mpeg->d1_mse;
    r.d2_mse = e.mpeg->d2_mse;
  }
  for (const FrameEvaluation& f : e.frames) {
    FrameReport p;
    p.frame = f.info.index;
    p.type = e.bits ? FrameTypeLetter(f.info.type) : '-';
    p.bits = f.info.bits;
    p.vertices = f.info.source_vertices;
    p.decoded_vertices = f.decoded_vertices;
    p.rms_source_to_decoded = f.error.rms_source_to_decoded;
    p.rms_decoded_to_source = f.error.rms_decoded_to_source;
    p.rms_sym = f.error.rms_sym;
    p.hausdorff = f.error.hausdorff;
    if (const auto& m = f.mpeg) {
      p.source_points = m->source_to_decoded.points;
      p.decoded_points = m->decoded_to_source.points;
      p.d1_mse_source_to_decoded = m->source_to_decoded.d1;
      p.d1_mse_decoded_to_source = m->decoded_to_source.d1;
      p.d1_mse = m->d1_mse;
      p.d1_psnr = m->d1_psnr;
      p.d2_mse_source_to_decoded = m->source_to_decoded.d2;
      p.d2_mse_decoded_to_source = m->decoded_to_source.d2;
      p.d2_mse = m->d2_mse;
      p.d2_psnr = m->d2_psnr;
    }
    r.per_frame.push_back(p);
  }
  return r;
}

// Runs `fn` (returning Expected<SequenceEvaluation>) on the options' threads.
template <typename Fn>
Result<Evaluation> Run(const EvalOptions& options, Fn fn) {
  edmc::Expected<EvaluationOptions> o = Options(options);
  if (!o.ok()) return ToApi(o.status());
  edmc::Expected<SequenceEvaluation> e = InternalError("not run");
  RunWithThreads(options.threads, [&] { e = fn(*o); });
  if (!e.ok()) return ToApi(e.status());
  return ToEvaluation(*e);
}

}  // namespace

Result<Evaluation> Evaluate(const std::string& source, const std::string& decoded, const EvalOptions& options,
                            Progress* progress) {
  return Run(options, [&](const EvaluationOptions& o) {
    return EvaluatePaths(source, decoded, Range(options), o, Internal(progress));
  });
}

Result<Evaluation> Evaluate(const std::vector<Frame>& source, const std::vector<Frame>& decoded,
                            const EvalOptions& options, Progress* progress) {
  return Run(options, [&](const EvaluationOptions& o) -> edmc::Expected<SequenceEvaluation> {
    EDMC_ASSIGN_OR_RETURN(const std::vector<Mesh> a, ToMeshes(source, "source"));
    EDMC_ASSIGN_OR_RETURN(const std::vector<Mesh> b, ToMeshes(decoded, "decoded"));
    MemoryFrames fa(a), fb(b);
    return EvaluateFrames(fa, fb, o, Internal(progress));
  });
}

Result<Evaluation> Evaluate(const std::vector<Frame>& source, const std::string& decoded, const EvalOptions& options,
                            Progress* progress) {
  if (IsStreamFile(decoded)) {
    edmc::Expected<MappedFile> bytes = MappedFile::Open(decoded, format::kMaxStreamFileBytes);
    if (!bytes.ok()) return ToApi(bytes.status());
    return EvaluateStream(source, std::vector<uint8_t>(bytes->data(), bytes->data() + bytes->size()), options, progress);
  }
  Result<std::vector<Frame>> frames = ReadFrames(decoded, options.first, options.end);
  if (!frames.ok()) return frames.status();
  return Evaluate(source, *frames, options, progress);
}

Result<Evaluation> Evaluate(const std::string& source, const std::vector<Frame>& decoded, const EvalOptions& options,
                            Progress* progress) {
  Result<std::vector<Frame>> frames = ReadFrames(source, options.first, options.end);
  if (!frames.ok()) return frames.status();
  return Evaluate(*frames, decoded, options, progress);
}

Result<Evaluation> EvaluateStream(const std::vector<Frame>& source, const std::vector<uint8_t>& stream,
                                  const EvalOptions& options, Progress* progress) {
  return Run(options, [&](const EvaluationOptions& o) -> edmc::Expected<SequenceEvaluation> {
    EDMC_ASSIGN_OR_RETURN(const std::vector<Mesh> a, ToMeshes(source, "source"));
    EDMC_ASSIGN_OR_RETURN(const ParsedStream s, ParseStream(stream.data(), stream.size()));
    if (a.size() != s.content.frames.size())
      return BadInput("the source has " + std::to_string(a.size()) + " frames, the stream " +
                      std::to_string(s.content.frames.size()));
    std::vector<size_t> all(a.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = i;
    MemoryFrames fa(a);
    return edmc::EvaluateStream(fa, s, all, uint64_t(stream.size()) * 8, o, Internal(progress));
  });
}

Result<Evaluation> EvaluateStream(const std::string& source, const std::vector<uint8_t>& stream,
                                  const EvalOptions& options, Progress* progress) {
  return Run(options, [&](const EvaluationOptions& o) -> edmc::Expected<SequenceEvaluation> {
    EDMC_ASSIGN_OR_RETURN(const ParsedStream s, ParseStream(stream.data(), stream.size()));
    return EvaluateStreamAgainst(source, s, stream.size(), Range(options), o, Internal(progress));
  });
}

}  // namespace edmc::api
