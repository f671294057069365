// The runs of edmc-bench layouts (layouts_runs.h).
#include "bench/layouts_runs.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "bench/measure.h"
#include "codec/core/parallel.h"
#include "codec/deform/admm_nodes.h"
#include "codec/deform/gof_model.h"
#include "codec/iframe/draco_iframe.h"
#include "codec/io/sequence.h"

namespace edmc::bench {

Stats Over(const std::vector<double>& values) {
  Stats s;
  if (values.empty()) return s;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  for (double v : values) s.mean += v;
  s.mean /= double(values.size());
  return s;
}

Stats Over(const std::vector<LayoutRun>& runs, double (*figure)(const LayoutRun&)) {
  std::vector<double> v;
  for (const LayoutRun& r : runs) v.push_back(figure(r));
  return Over(v);
}

EncoderSettings Paper(int nodes, EncoderSettings::NodeLayout layout, int seed) {
  EncoderSettings s = PaperSettings();
  s.gof_size = 10;
  s.iframe.qp = 10;
  s.nodes = nodes;
  s.node_layout = layout;
  s.node_seed = seed;
  s.vertex_errors = false;
  s.keep_frames = true;
  return s;
}

namespace {

// The GoFs of a fixed-GoF encode: [first, end) of each, from the I-frames.
std::vector<std::pair<size_t, size_t>> Gofs(const std::vector<EncodedFrame>& frames) {
  std::vector<std::pair<size_t, size_t>> out;
  for (size_t t = 0; t < frames.size(); ++t)
    if (frames[t].info.type == format::FrameType::kIntra) {
      if (!out.empty()) out.back().second = t;
      out.emplace_back(t, frames.size());
    }
  return out;
}

GofFigures OneGof(const Measured& m, size_t first, size_t end) {
  GofFigures g;
  g.first = first;
  const double diag = m.eval.summary.diag;
  const size_t key = std::min(end - 1, first + (end - first) / 2);  // the encoder's middle rule
  g.key_error = m.eval.frames[key].error.rms_sym / diag;
  double s2d = 0, d2s = 0;
  for (size_t t = first; t < end; ++t)
    s2d += m.eval.frames[t].error.rms_source_to_decoded, d2s += m.eval.frames[t].error.rms_decoded_to_source;
  g.rmse = std::max(s2d, d2s) / double(end - first) / diag;
  const EncodedFrame& i = m.enc.frames[first];
  g.fitted_frame = i.key_frame == UINT32_MAX ? key : i.key_frame;
  return g;
}

}  // namespace

Expected<LayoutRun> RunLayout(const std::string& name, const std::vector<Mesh>& frames, const EncoderSettings& s) {
  std::fprintf(stderr, "bench layouts: %s, %d nodes, %s, seed %d, %s\n", name.c_str(), s.nodes, NodeLayoutName(s.node_layout),
               s.node_seed, AdmmScheduleName(s.admm.schedule));
  EDMC_ASSIGN_OR_RETURN(Measured m, EncodeDecodeEvaluate(frames, s));
  LayoutRun r;
  r.encode_seconds = m.encode_seconds;
  r.bpvf = m.eval.bpvf();
  r.rmse = m.eval.summary.rmse_seq_over_diag;
  int p = 0;
  for (const FrameEvaluation& fe : m.eval.frames)
    if (fe.info.type == format::FrameType::kPredicted) r.mean_p += fe.error.rms_sym / m.eval.summary.diag, ++p;
  r.mean_p = p ? r.mean_p / p : 0;
  for (const EncodedFrame& ef : m.enc.frames) r.admm_seconds += ef.admm_seconds;
  for (const auto& [first, end] : Gofs(m.enc.frames)) {
    r.gofs.push_back(OneGof(m, first, end));
    r.mean_key += r.gofs.back().key_error;
  }
  r.mean_key /= double(std::max<size_t>(r.gofs.size(), 1));
  const EncodedFrame& f0 = m.enc.frames.front();
  if (f0.model) r.first_nodes = NodePositions(f0.mesh, f0.model->node_vertices);
  return r;
}

namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string CancelLatency(const std::vector<Mesh>& frames);

}  // namespace

std::string OptimiserTime(const Options& o) {
  Expected<Sequence> seq = LoadSequence(o.data + "/tvm/dancer", FrameRange{0, 10, 1});
  if (!seq.ok()) return "time: " + seq.status().message() + "\n";
  std::ostringstream out;
  out << "\n### Optimiser time (tvm/dancer GoF 0, 600 -> 150 nodes, --threads 1, each beside a uniform encode of the "
         "same GoF timed just before it)\n\n| schedule | optimiser s | uniform encode s | ratio | admm RMSE/diag |\n"
         "|---|---|---|---|---|\n";
  for (auto schedule : {AdmmSettings::Schedule::kBalanced, AdmmSettings::Schedule::kFine, AdmmSettings::Schedule::kSingle}) {
    if (schedule == AdmmSettings::Schedule::kSingle && !o.slow) continue;
    double uniform = 0, admm = 0, rmse = 0;
    Status st = Status::Ok();
    RunWithThreads(1, [&] {
      const auto t0 = std::chrono::steady_clock::now();
      Expected<EncodeResult> u = EncodeSequence(seq->frames, Paper(150, EncoderSettings::NodeLayout::kUniform, 0));
      uniform = Seconds(t0);
      if (!u.ok()) return void(st = u.status());
      EncoderSettings s = Paper(150, EncoderSettings::NodeLayout::kAdmm, 0);
      s.admm.schedule = schedule;
      Expected<Measured> a = EncodeDecodeEvaluate(seq->frames, s);
      if (!a.ok()) return void(st = a.status());
      admm = a->enc.frames.front().admm_seconds;
      rmse = a->eval.summary.rmse_seq_over_diag;
    });
    if (!st.ok()) return out.str() + "| failed: " + st.message() + " |\n";
    char row[256];
    std::snprintf(row, sizeof row, "| %s | %.2f | %.2f | %.2f | %.4e |\n", AdmmScheduleName(schedule), admm, uniform,
                  admm / uniform, rmse);
    out << row;
  }
  return out.str() + CancelLatency(seq->frames);
}

namespace {

// How long the optimiser takes to return once cancelled (the studio's Cancel), over cancels at
// several points of a run: dancer's decoded I-frame to its key frame, 600 -> 150.
std::string CancelLatency(const std::vector<Mesh>& frames) {
  IFrameSettings is;
  is.qp = 10;
  Expected<std::vector<uint8_t>> bytes = EncodeIFrame(frames[0], is);
  if (!bytes.ok()) return "cancel: " + bytes.status().message() + "\n";
  Expected<Mesh> ref = DecodeIFrame(bytes->data(), bytes->size(), MaxIFrameVertices(frames[0].vertex_count()));
  if (!ref.ok()) return "cancel: " + ref.status().message() + "\n";
  const SurfaceIndex key(frames[5]);
  double worst = 0;
  int cancelled = 0, trials = 0;
  for (double delay = 0.05; delay < 6; delay *= 1.6, ++trials) {
    std::atomic<bool> cancel{false};
    AdmmOptions ao;
    ao.cancel = &cancel;
    std::chrono::steady_clock::time_point asked;
    double latency = 0;
    bool was_cancelled = false;
    std::thread worker([&] {
      Expected<AdmmResult> r = OptimiseKeyNodes(*ref, key, ao, [&](int, int, double) { return !cancel.load(); });
      latency = Seconds(asked);
      was_cancelled = !r.ok() && r.status().code() == ErrorCode::kCancelled;
    });
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    asked = std::chrono::steady_clock::now();
    cancel = true;
    worker.join();
    if (was_cancelled) worst = std::max(worst, latency), ++cancelled;
  }
  char line[256];
  std::snprintf(line, sizeof line,
                "\nCancel: %d of %d runs cancelled at 0.05..5 s after their start returned within %.3f s at most "
                "(the others had finished).\n", cancelled, trials, worst);
  return line;
}

}  // namespace

std::string Ablation(const Options& o) {
  struct Variant {
    const char* name;
    void (*apply)(AdmmSettings&);
  };
  const Variant variants[] = {
      {"default (balanced, no dual, area-weighted)", [](AdmmSettings&) {}},
      {"schedule fine (2% throughout)", [](AdmmSettings& a) { a.schedule = AdmmSettings::Schedule::kFine; }},
      {"dual on", [](AdmmSettings& a) { a.dual = true; }},
      {"vertex-weighted (area off)", [](AdmmSettings& a) { a.area_weighted = false; }},
      {"target-to-source term on", [](AdmmSettings& a) { a.target_to_source = true; }},
  };
  std::ostringstream out;
  out << "\n### The optimiser's choices, one at a time (150 nodes, sequence RMSE / diag, change against the default)\n\n"
      << "| variant |";
  std::vector<std::vector<Mesh>> data;
  for (const std::string& name : o.ablation) {
    Expected<Sequence> seq = LoadSequence(o.data + "/" + name, FrameRange{0, -1, 1});
    if (!seq.ok()) return "ablation: " + seq.status().message() + "\n";
    data.push_back(std::move(seq->frames));
    out << " " << name << " |";
  }
  out << "\n|---|";
  for (size_t k = 0; k < o.ablation.size(); ++k) out << "---|";
  out << "\n";
  std::vector<double> base(o.ablation.size(), 0);
  for (const Variant& v : variants) {
    out << "| " << v.name << " |";
    for (size_t k = 0; k < data.size(); ++k) {
      EncoderSettings s = Paper(150, EncoderSettings::NodeLayout::kAdmm, 0);
      v.apply(s.admm);
      Expected<LayoutRun> r = RunLayout(o.ablation[k], data[k], s);
      if (!r.ok()) return out.str() + " failed: " + r.status().message() + " |\n";
      if (&v == &variants[0]) base[k] = r->rmse;
      char cell[64];
      std::snprintf(cell, sizeof cell, " %.4e (%+.1f%%) |", r->rmse, 100 * (r->rmse / base[k] - 1));
      out << cell;
    }
    out << "\n";
  }
  return out.str();
}

std::string Fig4(const Options& o) {
  Expected<Sequence> seq = LoadSequence(o.data + "/tvm/dancer", FrameRange{0, 10, 1});
  if (!seq.ok()) return "fig4: " + seq.status().message() + "\n";
  std::ostringstream out;
  out << "\n### Fig. 4 data (tvm/dancer GoF 0): node CSVs in " << (o.plots.empty() ? "(no --plots dir)" : o.plots) << "\n";
  for (auto layout : {EncoderSettings::NodeLayout::kAdmm, EncoderSettings::NodeLayout::kUniform})
    for (int n : {150, 70, 50}) {
      Expected<LayoutRun> r = RunLayout("tvm/dancer", seq->frames, Paper(n, layout, 0));
      if (!r.ok()) return out.str() + "fig4: " + r.status().message() + "\n";
      if (o.plots.empty()) continue;
      std::ofstream csv(o.plots + "/fig4_" + NodeLayoutName(layout) + "_" + std::to_string(n) + ".csv");
      csv << "node,vertex,x,y,z\n";
      for (size_t j = 0; j < r->first_nodes.size(); ++j) {
        const Vec3& p = r->first_nodes[j];
        csv << j << ",0," << p.x() << "," << p.y() << "," << p.z() << "\n";
      }
    }
  return out.str();
}

}  // namespace edmc::bench
