// edmc-bench residuals: the rate-distortion curves of issue 9 (residual coding, mode decision,
// quality target) against Draco all-intra at qp 8..12, in one run per sequence: residual steps
// and node counts at GoF 10, qp 10, adaptive R/T; the bit split; drift along each GoF with and
// without residuals; how often the mode decision fires; encode and decode time per frame.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "bench/bench.h"
#include "bench/measure.h"
#include "codec/io/sequence.h"

namespace edmc::bench {

namespace {

struct Row {
  std::string label;
  double bpvf = 0, intra_bpvf = 0, motion_bpvf = 0, residual_bpvf = 0, rmse = 0, hausdorff = 0, worst = 0;
  double drift = 0;  // mean over GoFs with >= 2 P-frames of last P rms / first P rms
  int iframes = 0, decisions = 0;
  double enc_ms = 0, dec_ms = 0;
  std::vector<double> per_frame;  // rms_sym / diag
};

Row Summarise(const std::string& label, const Measured& m) {
  Row r;
  r.label = label;
  r.bpvf = m.eval.bpvf();
  r.rmse = m.eval.summary.rmse_seq_over_diag;
  r.hausdorff = m.eval.summary.hausdorff_over_diag;
  const double diag = m.eval.summary.diag;
  uint64_t intra = 0, motion = 0, residual = 0;
  for (const FrameEvaluation& f : m.eval.frames) {
    const double e = f.error.rms_sym / diag;
    r.per_frame.push_back(e);
    r.worst = std::max(r.worst, e);
    r.iframes += f.info.type == format::FrameType::kIntra;
    if (f.info.type == format::FrameType::kPredicted) motion += f.info.bits - f.info.residual_bits;
    else intra += f.info.bits;
    residual += f.info.residual_bits;
  }
  const double v = double(std::max<uint64_t>(m.eval.source_vertices, 1));
  r.intra_bpvf = double(intra) / v;
  r.motion_bpvf = double(motion) / v;
  r.residual_bpvf = double(residual) / v;
  for (const EncodedFrame& f : m.enc.frames) r.decisions += !f.decision.empty();
  // Drift: each GoF's last P-frame error over its first.
  double sum = 0;
  int gofs = 0;
  for (size_t t = 0; t < m.eval.frames.size();) {
    size_t end = t + 1;
    while (end < m.eval.frames.size() && m.eval.frames[end].info.type == format::FrameType::kPredicted) ++end;
    if (end - t >= 3) sum += r.per_frame[end - 1] / std::max(r.per_frame[t + 1], 1e-30), ++gofs;
    t = end;
  }
  r.drift = gofs ? sum / gofs : 0;
  r.enc_ms = MeanPFrameMs(m.enc.frames);
  r.dec_ms = MeanPFrameMs(m.dec.frames);
  return r;
}

std::string Line(const Row& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "| %s | %.3f | %.3f | %.3f | %.3f | %.3e | %.3e | %.3e | %.2f | %d | %d | %.0f | %.1f |\n", r.label.c_str(),
                r.bpvf, r.intra_bpvf, r.motion_bpvf, r.residual_bpvf, r.rmse, r.hausdorff, r.worst, r.drift, r.iframes,
                r.decisions, r.enc_ms, r.dec_ms);
  return buf;
}

EncoderSettings Base() {
  EncoderSettings s;
  s.gof_size = 10;
  s.nodes = 150;
  s.iframe.qp = 10;
  s.rt_coding = format::RtCoding::kQuantizedAdaptive;
  s.vertex_errors = false;
  return s;
}

// The auto step (the qp-10 quantisation step, bbox max side / 1023) over the diagonal.
double AutoStepOverDiag(const std::vector<Mesh>& frames) {
  Aabb b;
  for (const Mesh& m : frames) b.extend(BoundingBox(m));
  const Vec3 side = b.max - b.min;
  return double(side.maxCoeff()) / 1023.0 / double(b.diagonal());
}

std::string Report(const std::string& name, const std::vector<Mesh>& frames) {
  std::ostringstream out, drift;
  out << "\n### " << name << " (" << frames.size() << " frames)\n\n"
      << "| codec | bpvf | I-frames | P motion | P residual | RMSE/diag | Hausdorff/diag | worst frame/diag | drift | I-frames | "
         "mode decisions | P enc ms | P dec ms |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<Row> rows;
  auto run = [&](const std::string& label, const EncoderSettings& s) {
    std::fprintf(stderr, "bench residuals: %s %s\n", name.c_str(), label.c_str());
    Expected<Measured> m = EncodeDecodeEvaluate(frames, s);
    if (!m.ok()) return void(out << "| " << label << " | failed: " << m.status().message() << " |\n");
    rows.push_back(Summarise(label, *m));
    out << Line(rows.back());
  };
  for (int qp = 8; qp <= 12; ++qp) {
    EncoderSettings s = Base();
    s.intra_only = true;
    s.iframe.qp = qp;
    run("Draco all-intra qp " + std::to_string(qp), s);
  }
  EncoderSettings off = Base();
  off.residual = EncoderSettings::Residual::kOff;
  run("ED 150, residual off (paper)", off);
  const double step = AutoStepOverDiag(frames);
  for (double k : {4.0, 2.0, 1.0, 0.5, 0.25}) {
    EncoderSettings s = Base();
    s.residual = EncoderSettings::Residual::kStep;
    s.residual_step_over_diag = float(k * step);
    char label[96];
    std::snprintf(label, sizeof label, "ED 150, residual %.2gx auto (%.2e)", k, k * step);
    run(label, s);
  }
  EncoderSettings no_decision = Base();
  no_decision.mode_decision = false;
  run("ED 150, residual auto, no mode decision", no_decision);
  for (int nodes : {50, 100, 300}) {
    EncoderSettings s = Base();
    s.nodes = nodes;
    run("ED " + std::to_string(nodes) + ", residual auto", s);
  }
  EncoderSettings target = Base();
  target.max_error_over_diag = 5e-4f;
  run("ED 150, --max-error 0.0005", target);
  // Drift: per-frame error with and without residuals (the paper's codec vs auto).
  drift << "\nPer-frame symmetric RMS / diag (" << name << "): residual off | auto 1x\n\n";
  if (rows.size() > 8)
    for (size_t t = 0; t < rows[5].per_frame.size() && t < rows[8].per_frame.size(); ++t) {
      char b[96];
      std::snprintf(b, sizeof b, "%s%zu: %.3e | %.3e", t ? "; " : "", t, rows[5].per_frame[t], rows[8].per_frame[t]);
      drift << b;
    }
  return out.str() + drift.str() + "\n";
}

}  // namespace

std::string ResidualsReport(const Options& o) {
  return PerSequence(
      o, "residuals",
      "GoF 10 (the longest; the mode decision may cut it), qp 10, 150 nodes unless said, adaptive R/T, uniform\n"
      "nodes. bpvf = I-frames + P motion (node sets, R/T) + P residual, plus headers; drift = mean over GoFs of the last P-frame's\n"
      "symmetric RMS over the first's; P times are per frame, all threads.\n",
      [](const std::string& name, const Sequence& seq) { return Report(name, seq.frames); });
}

}  // namespace edmc::bench
