#include "app/cli/eval_report.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/cli/report_file.h"

namespace edmc::cli {

namespace {

// A frame of a stream has bits of its own; one read from files (even with an external rate,
// eval --bits) has no type.
char TypeOf(const FrameEvaluation& f) { return f.info.bits ? FrameTypeLetter(f.info.type) : '-'; }

// D1/D2 per frame, as pc_error prints them: both directions' MSE, the symmetric (larger) one and
// its PSNR.
std::string MpegTable(const SequenceEvaluation& e) {
  const MpegSummary& m = *e.mpeg;
  std::string out = Format("\nMPEG D1 (point-to-point) and D2 (point-to-plane), grid %d, peak %.6g:\n", m.grid_size, m.peak);
  out += " frame  src_points  dec_points  D1 src->dec  D1 dec->src      D1 MSE  D1 PSNR  D2 src->dec  D2 dec->src"
         "      D2 MSE  D2 PSNR\n";
  for (const FrameEvaluation& f : e.frames) {
    const MpegFrameError& d = *f.mpeg;
    out += Format("%6u  %10llu  %10llu  %11.4e  %11.4e  %10.4e  %7.3f  %11.4e  %11.4e  %10.4e  %7.3f\n", f.info.index,
                  (unsigned long long)d.source_to_decoded.points, (unsigned long long)d.decoded_to_source.points,
                  d.source_to_decoded.d1, d.decoded_to_source.d1, d.d1_mse, d.d1_psnr, d.source_to_decoded.d2,
                  d.decoded_to_source.d2, d.d2_mse, d.d2_psnr);
  }
  out += Format("D1 PSNR (mean over frames) %.4f dB   D2 PSNR %.4f dB\n", m.d1_psnr, m.d2_psnr);
  return out;
}

using Json = nlohmann::ordered_json;

void AddMpeg(const MpegFrameError& d, Json& j) {
  j["source_points"] = d.source_to_decoded.points;
  j["decoded_points"] = d.decoded_to_source.points;
  j["d1_mse_source_to_decoded"] = d.source_to_decoded.d1;
  j["d1_mse_decoded_to_source"] = d.decoded_to_source.d1;
  j["d1_mse"] = d.d1_mse;
  j["d1_psnr"] = d.d1_psnr;
  j["d2_mse_source_to_decoded"] = d.source_to_decoded.d2;
  j["d2_mse_decoded_to_source"] = d.decoded_to_source.d2;
  j["d2_mse"] = d.d2_mse;
  j["d2_psnr"] = d.d2_psnr;
}

Json FrameJson(const FrameEvaluation& f) {
  Json j{{"frame", f.info.index},
         {"type", std::string(1, TypeOf(f))},
         {"bits", f.info.bits},
         {"vertices", f.info.source_vertices},
         {"decoded_vertices", f.decoded_vertices},
         {"rms_source_to_decoded", f.error.rms_source_to_decoded},
         {"rms_decoded_to_source", f.error.rms_decoded_to_source},
         {"rms_sym", f.error.rms_sym},
         {"hausdorff", f.error.hausdorff}};
  if (f.mpeg) AddMpeg(*f.mpeg, j);
  return j;
}

}  // namespace

std::string EvalTable(const SequenceEvaluation& e) {
  // The two directions by name (method.md 8): source_to_decoded shows missing surface,
  // decoded_to_source surface that should not be there.
  std::string out =
      " frame type       bits  src_verts  dec_verts  source_to_decoded  decoded_to_source     rms_sym   hausdorff\n";
  for (const FrameEvaluation& f : e.frames)
    out += Format("%6u    %c %10llu %10u %10u %18.4e %18.4e %11.4e %11.4e\n", f.info.index, TypeOf(f),
                  (unsigned long long)f.info.bits, f.info.source_vertices, f.decoded_vertices, f.error.rms_source_to_decoded,
                  f.error.rms_decoded_to_source, f.error.rms_sym, f.error.hausdorff);
  if (e.mpeg) out += MpegTable(e);
  const SequenceError& s = e.summary;
  out += Format("\nframes %zu, source vertices %llu, bbox diagonal %.6g\n", e.frames.size(),
                (unsigned long long)e.source_vertices, s.diag);
  if (e.bits) out += Format("bits %llu, bpvf %.4f\n", (unsigned long long)e.bits, e.bpvf());
  out += Format("RMSE (sequence) %.6e  (%.4e of diagonal)\n", s.rmse_seq, s.rmse_seq_over_diag);
  out += Format("Hausdorff       %.6e  (%.4e of diagonal)\n", s.hausdorff, s.hausdorff_over_diag);
  if (e.mpeg) out += Format("D1 PSNR         %.4f dB, D2 PSNR %.4f dB (peak %.6g)\n", e.mpeg->d1_psnr, e.mpeg->d2_psnr, e.mpeg->peak);
  return out;
}

std::string EvalJson(const SequenceEvaluation& e) {
  const SequenceError& s = e.summary;
  Json j{{"frames", e.frames.size()},
         {"source_vertices", e.source_vertices},
         {"bits", e.bits},
         {"bpvf", e.bpvf()},
         {"diag", s.diag},
         {"rmse_seq", s.rmse_seq},
         {"rmse_seq_over_diag", s.rmse_seq_over_diag},
         {"hausdorff", s.hausdorff},
         {"hausdorff_over_diag", s.hausdorff_over_diag}};
  if (e.mpeg) {
    j["peak"] = e.mpeg->peak;
    j["grid_size"] = e.mpeg->grid_size;
    j["d1_psnr"] = e.mpeg->d1_psnr;
    j["d2_psnr"] = e.mpeg->d2_psnr;
    j["d1_mse"] = e.mpeg->d1_mse;
    j["d2_mse"] = e.mpeg->d2_mse;
  }
  Json frames = Json::array();
  for (const FrameEvaluation& f : e.frames) frames.push_back(FrameJson(f));
  j["per_frame"] = std::move(frames);
  return j.dump(2) + "\n";
}

std::string EvalCsv(const SequenceEvaluation& e) {
  std::string out = "frame,type,bits,vertices,decoded_vertices,rms_source_to_decoded,rms_decoded_to_source,rms_sym,hausdorff";
  if (e.mpeg)
    out += ",source_points,decoded_points,d1_mse_source_to_decoded,d1_mse_decoded_to_source,d1_mse,d1_psnr,"
           "d2_mse_source_to_decoded,d2_mse_decoded_to_source,d2_mse,d2_psnr";
  out += "\n";
  for (const FrameEvaluation& f : e.frames) {
    out += Format("%u,%c,%llu,%u,%u,%.9g,%.9g,%.9g,%.9g", f.info.index, TypeOf(f),
                  (unsigned long long)f.info.bits, f.info.source_vertices, f.decoded_vertices, f.error.rms_source_to_decoded,
                  f.error.rms_decoded_to_source, f.error.rms_sym, f.error.hausdorff);
    if (const auto& d = f.mpeg)
      out += Format(",%llu,%llu,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", (unsigned long long)d->source_to_decoded.points,
                    (unsigned long long)d->decoded_to_source.points, d->source_to_decoded.d1, d->decoded_to_source.d1,
                    d->d1_mse, d->d1_psnr, d->source_to_decoded.d2, d->decoded_to_source.d2, d->d2_mse, d->d2_psnr);
    out += "\n";
  }
  return out;
}

}  // namespace edmc::cli
