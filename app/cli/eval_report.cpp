#include "app/cli/eval_report.h"

#include <cstdarg>
#include <cstdio>

namespace edmc::cli {

namespace {

std::string Format(const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  return buf;
}

char TypeOf(const FrameEvaluation& f, const SequenceEvaluation& e) {
  return e.bits ? FrameTypeLetter(f.info.type) : '-';
}

}  // namespace

std::string EvalTable(const SequenceEvaluation& e) {
  // The two directions by name (method.md 8): source_to_decoded shows missing surface,
  // decoded_to_source surface that should not be there.
  std::string out =
      " frame type       bits  src_verts  dec_verts  source_to_decoded  decoded_to_source     rms_sym   hausdorff\n";
  for (const FrameEvaluation& f : e.frames)
    out += Format("%6u    %c %10llu %10u %10u %18.4e %18.4e %11.4e %11.4e\n", f.info.index, TypeOf(f, e),
                  (unsigned long long)f.info.bits, f.info.source_vertices, f.decoded_vertices, f.error.rms_source_to_decoded,
                  f.error.rms_decoded_to_source, f.error.rms_sym, f.error.hausdorff);
  const SequenceError& s = e.summary;
  out += Format("\nframes %zu, source vertices %llu, bbox diagonal %.6g\n", e.frames.size(),
                (unsigned long long)e.source_vertices, s.diag);
  if (e.bits) out += Format("bits %llu, bpvf %.4f\n", (unsigned long long)e.bits, e.bpvf());
  out += Format("RMSE (sequence) %.6e  (%.4e of diagonal)\n", s.rmse_seq, s.rmse_seq_over_diag);
  out += Format("Hausdorff       %.6e  (%.4e of diagonal)\n", s.hausdorff, s.hausdorff_over_diag);
  return out;
}

std::string EvalJson(const SequenceEvaluation& e) {
  const SequenceError& s = e.summary;
  std::string out = "{\n";
  out += Format("  \"frames\": %zu,\n  \"source_vertices\": %llu,\n  \"bits\": %llu,\n  \"bpvf\": %.9g,\n",
                e.frames.size(), (unsigned long long)e.source_vertices, (unsigned long long)e.bits, e.bpvf());
  out += Format("  \"diag\": %.9g,\n  \"rmse_seq\": %.9g,\n  \"rmse_seq_over_diag\": %.9g,\n", s.diag, s.rmse_seq,
                s.rmse_seq_over_diag);
  out += Format("  \"hausdorff\": %.9g,\n  \"hausdorff_over_diag\": %.9g,\n  \"per_frame\": [\n", s.hausdorff,
                s.hausdorff_over_diag);
  for (size_t i = 0; i < e.frames.size(); ++i) {
    const FrameEvaluation& f = e.frames[i];
    out += Format("    {\"frame\": %u, \"type\": \"%c\", \"bits\": %llu, \"vertices\": %u, \"decoded_vertices\": %u, "
                  "\"rms_source_to_decoded\": %.9g, \"rms_decoded_to_source\": %.9g, \"rms_sym\": %.9g, \"hausdorff\": %.9g}%s\n",
                  f.info.index, TypeOf(f, e), (unsigned long long)f.info.bits, f.info.source_vertices,
                  f.decoded_vertices, f.error.rms_source_to_decoded, f.error.rms_decoded_to_source, f.error.rms_sym, f.error.hausdorff,
                  i + 1 < e.frames.size() ? "," : "");
  }
  return out + "  ]\n}\n";
}

std::string EvalCsv(const SequenceEvaluation& e) {
  std::string out = "frame,type,bits,vertices,decoded_vertices,rms_source_to_decoded,rms_decoded_to_source,rms_sym,hausdorff\n";
  for (const FrameEvaluation& f : e.frames)
    out += Format("%u,%c,%llu,%u,%u,%.9g,%.9g,%.9g,%.9g\n", f.info.index, TypeOf(f, e),
                  (unsigned long long)f.info.bits, f.info.source_vertices, f.decoded_vertices, f.error.rms_source_to_decoded,
                  f.error.rms_decoded_to_source, f.error.rms_sym, f.error.hausdorff);
  return out;
}

}  // namespace edmc::cli
