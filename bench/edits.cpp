// edmc-bench edits: reconstructions that follow the capture (issue 16, method.md 7) against
// Draco all-intra qp 8..12 and against the codec without edits (the start: refinement,
// patches and deleted faces off), in one run per sequence: rate, both error directions,
// Hausdorff, how often each mode fires, encode and decode time per P-frame; per-frame errors of
// the defaults; and the open-loop oracles that motivated the edits (resolution, coverage).
#include <algorithm>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>

#include "bench/bench.h"
#include "bench/measure.h"
#include "codec/geometry/bvh.h"
#include "codec/geometry/surface_index.h"
#include "codec/io/sequence.h"
#include "codec/metrics/metro.h"
#include "codec/patch/patch.h"
#include "codec/refine/refine.h"
#include "codec/residual/residual.h"

namespace edmc::bench {

namespace {

// What a run's frames did, averaged over the sequence.
struct EditRow {
  double bpvf = 0, rmse = 0, s2d = 0, d2s = 0, hausdorff = 0, enc_ms = 0, dec_ms = 0;
  int iframes = 0, refined = 0, patched = 0, deleted = 0;
  size_t max_vertices = 0, max_source_vertices = 0;
};

EditRow Summarise(const Measured& m) {
  EditRow r;
  const double diag = m.eval.summary.diag;
  r.bpvf = m.eval.bpvf();
  r.rmse = m.eval.summary.rmse_seq_over_diag;
  r.hausdorff = m.eval.summary.hausdorff_over_diag;
  for (const FrameEvaluation& f : m.eval.frames) {
    r.s2d += f.error.rms_source_to_decoded / diag / double(m.eval.frames.size());
    r.d2s += f.error.rms_decoded_to_source / diag / double(m.eval.frames.size());
    r.iframes += f.info.type == format::FrameType::kIntra;
    r.refined += f.info.refinement_bits > 0;
    r.patched += f.info.patch_bits > 0;
    r.deleted += f.info.deletion_bits > 0;
    r.max_vertices = std::max<size_t>(r.max_vertices, f.decoded_vertices);
    r.max_source_vertices = std::max<size_t>(r.max_source_vertices, f.info.source_vertices);
  }
  r.enc_ms = MeanPFrameMs(m.enc.frames);
  r.dec_ms = MeanPFrameMs(m.dec.frames);
  return r;
}

std::string Line(const std::string& label, const EditRow& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "| %s | %.3f | %.3e | %.3e | %.3e | %.3e | %d | %d / %d / %d | %.2f | %.0f | %.1f |\n", label.c_str(), r.bpvf,
                r.rmse, r.s2d, r.d2s, r.hausdorff, r.iframes, r.refined, r.patched, r.deleted,
                r.max_source_vertices ? double(r.max_vertices) / double(r.max_source_vertices) : 0.0, r.enc_ms, r.dec_ms);
  return buf;
}

// The CLI's defaults at GoF 10 (the operating point), without per-vertex errors.
EncoderSettings Defaults() {
  EncoderSettings s;
  s.vertex_errors = false;
  return s;
}

EncoderSettings NoEdits() {
  EncoderSettings s = Defaults();
  s.patches = false;
  s.refine_levels = 0;
  return s;
}

// ---- the oracles (issue 16): open loop, on the decoded P-frames without mode decision ----------

// Every vertex onto its closest source point: a perfect 3-D residual.
Mesh Snap(const Mesh& m, const TriangleBvh& source) {
  Mesh out = m;
  for (Vec3& p : out.positions) p = source.Closest(p).point;
  return out;
}

// One midpoint subdivision of every edge (no displacement; the snap that follows places them).
Mesh SubdivideAll(const Mesh& m) {
  const ResidualTopology topo = BuildResidualTopology(m);
  const EdgeCandidates c = ListEdgeCandidates(m, topo, 0);
  Refinement r;
  r.q.assign(c.edge.size(), 1);  // split every candidate, zero step: no displacement
  Binding b;
  b.q = 0;  // no bindings to extend
  const std::vector<Vec3> normals(topo.order.size(), Vec3::Zero());
  Mesh out = m;
  ApplyRefinement(&out, &b, normals, topo, c, r, nullptr, 1);
  return out;
}

// The source regions farther than tau from `m` (components of 10+ faces, grown by a ring), added.
Mesh Patched(const Mesh& m, const Mesh& source, float tau) {
  PatchOptions po;
  po.tau = tau;
  const PatchRegions regions = FindUncoveredRegions(source, TriangleBvh(m), po);
  Mesh out = m;
  Binding b;
  b.q = 0;
  AppendPatch(&out, &b, regions.mesh, nullptr, 2);
  return out;
}

std::string Oracles(const std::string& name, const std::vector<Mesh>& frames) {
  EncoderSettings s = NoEdits();
  s.gof_size = std::min<int>(10, int(frames.size()));
  s.mode_decision = false;
  s.max_drift_over_diag = 0;
  Expected<Measured> m = EncodeDecodeEvaluate({frames.begin(), frames.begin() + s.gof_size}, s);
  if (!m.ok()) return "oracles: " + m.status().message() + "\n";
  const double diag = m->eval.summary.diag;
  std::ostringstream out;
  out << "\n#### Oracles on " << name << " (decoded qp 11 P-frames of GoF 0, no edits, no mode decision; "
         "S->D = source to decoded, D->S = decoded to source, over the diagonal)\n\n"
         "| frame | variant | S->D | D->S | Hausdorff | vertices |\n|---|---|---|---|---|---|\n";
  for (int t : {1, 5, 9}) {
    if (t >= int(m->dec.frames.size())) break;
    const Mesh& source = frames[size_t(t)];
    const TriangleBvh source_bvh(source);
    const Mesh& decoded = m->dec.frames[size_t(t)].mesh;
    auto row = [&](const char* label, const Mesh& x) {
      const FrameError e = CompareFrames(source, x);
      char buf[256];
      std::snprintf(buf, sizeof buf, "| %d | %s | %.3e | %.3e | %.3e | %zu |\n", t, label, e.rms_source_to_decoded / diag,
                    e.rms_decoded_to_source / diag, e.hausdorff / diag, x.vertex_count());
      out << buf;
    };
    row("decoded", decoded);
    const Mesh snap = Snap(decoded, source_bvh);
    row("snap", snap);
    const Mesh sub1 = Snap(SubdivideAll(decoded), source_bvh);
    row("subdivide 1 + snap", sub1);
    row("subdivide 2 + snap", Snap(SubdivideAll(SubdivideAll(decoded)), source_bvh));
    row("subdivide 1 + snap + patch (tau 4e-4)", Patched(sub1, source, float(4e-4 * diag)));
  }
  return out.str();
}

std::string Report(const std::string& name, const std::vector<Mesh>& frames, bool oracles) {
  std::ostringstream out, per_frame;
  out << "\n### " << name << " (" << frames.size() << " frames)\n\n"
      << "| codec | bpvf | RMSE/diag | S->D | D->S | Hausdorff/diag | I-frames | refined / patched / deleted frames | "
         "max vertices / source | P enc ms | P dec ms |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto run = [&](const std::string& label, const EncoderSettings& s) -> std::optional<Measured> {
    std::fprintf(stderr, "bench edits: %s %s\n", name.c_str(), label.c_str());
    Expected<Measured> m = EncodeDecodeEvaluate(frames, s);
    if (!m.ok()) return out << "| " << label << " | failed: " << m.status().message() << " |\n", std::nullopt;
    out << Line(label, Summarise(*m));
    return std::move(*m);
  };
  for (int qp = 8; qp <= 12; ++qp) {
    EncoderSettings s = Defaults();
    s.intra_only = true;
    s.iframe.qp = qp;
    run("Draco all-intra qp " + std::to_string(qp), s);
  }
  run("no edits (the issue's start)", NoEdits());
  const std::optional<Measured> defaults = run("defaults (edits auto)", Defaults());
  for (float step : {7e-4f, 5e-4f, 3.5e-4f}) {
    EncoderSettings s = Defaults();
    s.residual = EncoderSettings::Residual::kStep;
    s.residual_step_over_diag = step;
    char label[64];
    std::snprintf(label, sizeof label, "edits auto, residual %.2g", double(step));
    run(label, s);
  }
  EncoderSettings qp10 = Defaults();
  qp10.iframe.qp = 10;
  qp10.residual = EncoderSettings::Residual::kStep;
  qp10.residual_step_over_diag = 3.5e-4f;
  run("edits auto, qp 10, residual 0.00035", qp10);
  if (defaults) {
    per_frame << "\nPer frame, defaults (type, S->D | D->S over the diagonal): ";
    const double diag = defaults->eval.summary.diag;
    for (const FrameEvaluation& f : defaults->eval.frames) {
      char b[96];
      std::snprintf(b, sizeof b, "%s%u %c %.2e | %.2e", f.info.index ? "; " : "", f.info.index, FrameTypeLetter(f.info.type),
                    f.error.rms_source_to_decoded / diag, f.error.rms_decoded_to_source / diag);
      per_frame << b;
    }
    per_frame << "\n";
  }
  return out.str() + per_frame.str() + (oracles ? Oracles(name, frames) : std::string());
}

}  // namespace

std::string EditsReport(const Options& o) {
  return PerSequence(
      o, "edits",
      "The CLI's defaults (GoF 10 with mode decision, 150 uniform nodes, qp 11, residual auto) unless said. RMSE is\n"
      "the sequence's symmetric METRO RMS (method.md 8); S->D and D->S are the frames' mean per direction; the mode\n"
      "counts are frames whose stream carries a refinement, a patch or deleted faces; vertices are the decoded\n"
      "frames' (ghosts dropped) over the source's, largest frame; P times are per P-frame, every core.\n",
      [](const std::string& name, const Sequence& seq) {
        return Report(name, seq.frames, name.find("dancer") != std::string::npos);
      });
}

}  // namespace edmc::bench
