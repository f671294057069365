// edmc-bench rd: rate-distortion points of the ED codec at several node counts and GoF sizes next
// to Draco all-intra at qp 8, 10, 12, and P-frame encode / decode time per frame.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "codec/decoder.h"
#include "codec/encoder.h"
#include "codec/metrics/evaluation.h"
#include "codec/core/file_util.h"
#include "codec/io/sequence.h"
#include "bench/bench.h"
#include "bench/measure.h"

namespace edmc::bench {

namespace {

struct Point {
  std::string label;
  int gof = 0, nodes = 0, qp = 0;
  double bpvf = 0, rmse_over_diag = 0, hausdorff_over_diag = 0;
  double p_encode_ms = 0, p_decode_ms = 0;  // per P-frame
  double worst_ratio = 0;                   // max over P-frames of rms_sym / repeat-previous rms_sym
};

// Encodes, decodes and evaluates one setting.
Expected<Point> Measure(const std::vector<Mesh>& source, const EncoderSettings& s, const std::string& label) {
  EDMC_ASSIGN_OR_RETURN(Measured m, EncodeDecodeEvaluate(source, s));
  Point p{label, s.intra_only ? 1 : s.gof_size, s.intra_only ? 0 : s.nodes, s.iframe.qp,
          m.eval.bpvf(), m.eval.summary.rmse_seq_over_diag, m.eval.summary.hausdorff_over_diag};
  for (size_t t = 0; t < m.dec.frames.size(); ++t) {
    if (m.dec.frames[t].info.type != format::FrameType::kPredicted) continue;
    const double repeat = CompareFrames(source[t], m.dec.frames[t - 1].mesh).rms_sym;
    p.worst_ratio = std::max(p.worst_ratio, m.eval.frames[t].error.rms_sym / std::max(repeat, 1e-30));
  }
  p.p_encode_ms = MeanPFrameMs(m.enc.frames);
  p.p_decode_ms = MeanPFrameMs(m.dec.frames);
  return p;
}

std::string Row(const Point& p) {
  char buf[256];
  if (p.nodes == 0)
    std::snprintf(buf, sizeof buf, "| %s | 1 | - | %d | %.3f | %.3e | %.3e | - | - | - |\n", p.label.c_str(), p.qp,
                  p.bpvf, p.rmse_over_diag, p.hausdorff_over_diag);
  else
    std::snprintf(buf, sizeof buf, "| %s | %d | %d | %d | %.3f | %.3e | %.3e | %.0f | %.1f | %.3f |\n",
                  p.label.c_str(), p.gof, p.nodes, p.qp, p.bpvf, p.rmse_over_diag, p.hausdorff_over_diag,
                  p.p_encode_ms, p.p_decode_ms, p.worst_ratio);
  return buf;
}

std::string Table(const std::string& name, const Sequence& seq, const Options& o) {
  std::ostringstream out;
  size_t verts = 0;
  for (const Mesh& m : seq.frames) verts += m.vertex_count();
  out << "\n### " << name << " (" << seq.frames.size() << " frames, " << verts / seq.frames.size()
      << " vertices/frame on average)\n\n"
      << "| codec | GoF | nodes | qp | bpvf | RMSE/diag | Hausdorff/diag | P enc ms/frame | P dec ms/frame | worst P err / repeat err |\n"
      << "|---|---|---|---|---|---|---|---|---|---|\n";
  auto run = [&](EncoderSettings s, const std::string& label) {
    std::fprintf(stderr, "bench: %s %s gof %d nodes %d qp %d\n", name.c_str(), label.c_str(), s.gof_size, s.nodes, s.iframe.qp);
    Expected<Point> p = Measure(seq.frames, s, label);
    if (p.ok()) out << Row(*p);
    else out << "| " << label << " | failed: " << p.status().message() << " |\n";
  };
  for (int qp : {8, 10, 12}) {
    EncoderSettings s;
    s.intra_only = true;
    s.iframe.qp = qp;
    s.vertex_errors = false;
    run(s, "Draco all-intra");
  }
  for (int gof : {5, 10}) {
    for (int nodes : {50, 100, 150, 300}) {
      for (format::RtCoding coding : {format::RtCoding::kHuffmanFloat, format::RtCoding::kQuantizedAdaptive}) {
        if (coding == format::RtCoding::kQuantizedAdaptive && nodes != 150) continue;
        EncoderSettings s;
        s.gof_size = gof;
        s.nodes = nodes;
        s.iframe.qp = 10;
        s.rt_coding = coding;
        s.vertex_errors = false;
        run(s, coding == format::RtCoding::kHuffmanFloat ? "ED, Huffman float32" : "ED, adaptive quantised");
      }
    }
  }
  (void)o;
  return out.str();
}

}  // namespace

std::string RdReport(const Options& o) {
  return PerSequence(o, "rd",
                     "RMSE is the paper's sequence RMSE (method.md 8) over the bbox diagonal; P-frame times are per\n"
                     "frame on this machine (2 cores). The last column is the largest, over P-frames, of the frame's\n"
                     "symmetric RMS error divided by that of repeating the previous reconstructed frame.\n",
                     [&](const std::string& name, const Sequence& seq) { return Table(name, seq, o); });
}

}  // namespace edmc::bench
