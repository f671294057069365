// edmc-bench layouts: the key-node layouts of issue 8 (the paper's Fig. 6 and its convergence
// claim) on prediction alone (the paper's codec: no residuals, fixed GoFs), GoF 10, qp 10: the
// sequence RMSE and the mean P-frame error against the node count for uniform, simplify and
// admm; the two key-frame rules; the optimiser's time per stage; the solver's convergence.
#include <chrono>
#include <cstdio>
#include <sstream>

#include "bench/bench.h"
#include "bench/measure.h"
#include "codec/decoder.h"
#include "codec/deform/admm_nodes.h"
#include "codec/deform/gof_model.h"
#include "codec/deform/simplify_nodes.h"
#include "codec/deform/uniform_nodes.h"
#include "codec/encoder.h"
#include "codec/iframe/draco_iframe.h"
#include "codec/io/sequence.h"
#include "codec/metrics/evaluation.h"

namespace edmc::bench {

namespace {

struct Figures {
  double bpvf = 0, rmse = 0, mean_p = 0, seconds = 0, admm_seconds = 0;
  int optimised_sets = 0;  // GoFs whose nodes the optimiser laid (admm)
};

Expected<Figures> Run(const std::vector<Mesh>& frames, const EncoderSettings& s) {
  EDMC_ASSIGN_OR_RETURN(Measured m, EncodeDecodeEvaluate(frames, s));
  Figures f;
  f.seconds = m.encode_seconds;
  f.bpvf = m.eval.bpvf();
  f.rmse = m.eval.summary.rmse_seq_over_diag;
  int p = 0;
  for (const FrameEvaluation& fe : m.eval.frames)
    if (fe.info.type == format::FrameType::kPredicted) f.mean_p += fe.error.rms_sym / m.eval.summary.diag, ++p;
  f.mean_p = p ? f.mean_p / p : 0;
  for (const EncodedFrame& ef : m.enc.frames) f.admm_seconds += ef.admm_seconds, f.optimised_sets += ef.key_frame != UINT32_MAX;
  return f;
}

EncoderSettings Paper(int nodes, EncoderSettings::NodeLayout layout) {
  EncoderSettings s = PaperSettings();
  s.gof_size = 10;
  s.iframe.qp = 10;
  s.nodes = nodes;
  s.node_layout = layout;
  s.vertex_errors = false;
  s.keep_frames = true;
  return s;
}

std::string Fig6(const std::string& name, const std::vector<Mesh>& frames) {
  std::ostringstream out;
  out << "\n#### " << name << " (" << frames.size() << " frames)\n\n"
      << "| nodes | uniform RMSE/diag | simplify | admm | uniform mean P rms/diag | simplify | admm | bpvf (uniform) | admm s/GoF |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
  for (int nodes : {50, 100, 150, 200, 300}) {
    Figures f[3];
    for (int l = 0; l < 3; ++l) {
      std::fprintf(stderr, "bench layouts: %s %d nodes %s\n", name.c_str(), nodes, NodeLayoutName(EncoderSettings::NodeLayout(l)));
      Expected<Figures> r = Run(frames, Paper(nodes, EncoderSettings::NodeLayout(l)));
      if (r.ok()) f[l] = *r;
      else return out.str() + "| failed: " + r.status().message() + " |\n";
    }
    char row[512];
    std::snprintf(row, sizeof row, "| %d | %.4e | %.4e | **%.4e** | %.4e | %.4e | %.4e | %.3f | %.2f |\n", nodes, f[0].rmse,
                  f[1].rmse, f[2].rmse, f[0].mean_p, f[1].mean_p, f[2].mean_p, f[0].bpvf, f[2].admm_seconds);
    out << row;
  }
  return out.str();
}

std::string KeyFrameRules(const std::string& name, const std::vector<Mesh>& frames) {
  char row[256];
  Figures f[2];
  for (int rule = 0; rule < 2; ++rule) {
    EncoderSettings s = Paper(150, EncoderSettings::NodeLayout::kAdmm);
    s.key_frame = EncoderSettings::KeyFrame(rule);
    Expected<Figures> r = Run(frames, s);
    if (!r.ok()) return "| " + name + " | failed: " + r.status().message() + " |\n";
    f[rule] = *r;
  }
  std::snprintf(row, sizeof row, "| %s | %.4e | %.4e |\n", name.c_str(), f[0].rmse, f[1].rmse);
  return row;
}

// One frame pair (the decoded I-frame to the key frame) with the three layouts: the solver's
// mean residual after every correspondence round, and the optimiser's stages.
std::string Convergence(const std::vector<Mesh>& frames) {
  IFrameSettings is;
  is.qp = 10;
  Expected<std::vector<uint8_t>> bytes = EncodeIFrame(frames[0], is);
  if (!bytes.ok()) return "convergence: " + bytes.status().message() + "\n";
  Expected<Mesh> ref = DecodeIFrame(bytes->data(), bytes->size(), MaxIFrameVertices(frames[0].vertex_count()));
  const Mesh& key = frames[std::min<size_t>(5, frames.size() - 1)];
  const SurfaceIndex index(key);
  const double diag = BoundingBox(key).diagonal();
  AdmmOptions o;
  o.target_nodes = 150;
  Expected<AdmmResult> admm = OptimiseKeyNodes(*ref, index, o);
  if (!admm.ok()) return "convergence: " + admm.status().message() + "\n";
  std::ostringstream out;
  out << "\nADMM 600 -> 150 nodes (I-frame to frame 5): " << admm->seconds << " s in " << admm->trace.size()
      << " iterations, stopped by " << admm->stopped_by << ". Per iteration (nodes before it, removed, seconds):";
  for (const AdmmIteration& it : admm->trace) out << " " << it.nodes << "/-" << it.removed << "/" << it.seconds;
  out << "\n\n| layout (150 nodes) | mean residual / diag after each correspondence round (solver D, default schedule) |\n|---|---|\n";
  for (int l = 0; l < 3; ++l) {
    const std::vector<uint32_t> nodes = l == 0 ? SampleUniformNodes(*ref, 150) : l == 1 ? SimplificationNodes(*ref, 150) : admm->nodes;
    const GofModel m = BuildGofModel(*ref, nodes, 4, true);
    SolverOptions so;
    so.trace = true;
    Expected<SolveResult> r = SolveDeformation(*ref, m.node_vertices, m.binding, m.graph, key, so);
    if (!r.ok()) return out.str() + "failed: " + r.status().message() + "\n";
    out << "| " << NodeLayoutName(EncoderSettings::NodeLayout(l)) << " |";
    char num[32];
    for (double x : r->stats.residual_trace) std::snprintf(num, sizeof num, " %.3e", x / diag), out << num;
    out << " |\n";
  }
  return out.str();
}

// Node-set reuse (paper section 3) on one sequence: bits and RMSE with a fresh set every GoF,
// and with reuse (every K GoFs for uniform; admm while the carried set stays within tolerance).
std::string Reuse(const std::string& name, const std::vector<Mesh>& frames) {
  std::ostringstream out;
  out << "\n### Node-set reuse (" << name << ", " << frames.size() << " frames, 150 nodes)\n\n"
      << "| layout | reuse | bpvf | RMSE/diag | optimised sets | encode s |\n|---|---|---|---|---|---|\n";
  for (auto layout : {EncoderSettings::NodeLayout::kUniform, EncoderSettings::NodeLayout::kAdmm}) {
    for (int reuse : {0, 5}) {
      EncoderSettings s = Paper(150, layout);
      s.node_reuse = reuse;
      std::fprintf(stderr, "bench layouts: reuse %s %d\n", NodeLayoutName(layout), reuse);
      Expected<Figures> f = Run(frames, s);
      if (!f.ok()) return out.str() + "| failed: " + f.status().message() + " |\n";
      const int fresh = layout == EncoderSettings::NodeLayout::kAdmm ? f->optimised_sets : -1;
      char row[256];
      std::snprintf(row, sizeof row, "| %s | %s | %.4f | %.4e | %s | %.1f |\n", NodeLayoutName(layout),
                    reuse ? "every 5 GoFs at most" : "none", f->bpvf, f->rmse,
                    fresh < 0 ? "-" : std::to_string(fresh).c_str(), f->seconds);
      out << row;
    }
  }
  return out.str();
}

}  // namespace

std::string LayoutsReport(const Options& o) {
  std::ostringstream out;
  out << "Prediction alone (the paper's codec: `--residual off --max-drift 0 --no-mode-decision`), GoF 10, qp 10,\n"
         "R/T Huffman float32. RMSE is the sequence RMSE (method.md 8) over the bbox diagonal; mean P is the mean\n"
         "symmetric RMS of the P-frames.\n";
  std::string rules = "\n| sequence | admm, key frame = middle | key frame = farthest |\n|---|---|---|\n";
  std::vector<Mesh> first;
  for (const std::string& name : o.sequences) {
    Expected<Sequence> seq = LoadSequence(o.data + "/" + name, FrameRange{0, o.frames, 1});
    if (!seq.ok()) return "layouts: " + seq.status().message() + "\n";
    if (first.empty()) first = seq->frames;
    out << Fig6(name, seq->frames);
    std::fprintf(stderr, "bench layouts: %s key-frame rules\n", name.c_str());
    rules += KeyFrameRules(name, seq->frames);
  }
  out << "\n### Key-frame rule (admm, 150 nodes; sequence RMSE / diag)\n" << rules;
  out << "\n### Convergence and the optimiser's time (" << o.sequences.front() << ")\n" << Convergence(first);
  Expected<Sequence> samba = LoadSequence(o.data + "/samba", FrameRange{0, 50, 1});
  if (samba.ok()) out << Reuse("samba", samba->frames);
  return out.str();
}

}  // namespace edmc::bench
