#include "app/studio/controller.h"

#include <chrono>
#include <cstdio>
#include <algorithm>
#include <map>
#include <memory>

#include "app/studio/caption.h"
#include "app/studio/jobs.h"
#include "app/studio/recent.h"
#include "app/studio/ui/format.h"
#include "codec/decoder.h"
#include "codec/encoder.h"

namespace edmc::studio {

namespace {

std::string Seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// What an encode goes through, for its ETA: code, (decode,) METRO, heatmaps.
std::vector<JobPart> EncodeParts(bool intra, bool timed_decode) {
  std::vector<JobPart> parts = {intra ? JobPart::kCodeIntra : JobPart::kCode};
  if (timed_decode) parts.push_back(JobPart::kDecode);
  parts.insert(parts.end(), {JobPart::kMeasure, JobPart::kHeatmaps});
  return parts;
}

void SizeOf(const LoadedSequence* seq, JobPlan* p) {
  if (!seq || seq->frames.empty()) return;
  p->frames = int(seq->frames.size());
  p->kvertices = double(seq->vertices) / double(seq->frames.size()) / 1000;
}

JobPlan EncodePlan(const LoadedSequence& seq, bool intra, bool timed_decode, int steps = 1) {
  JobPlan p = JobPlan::Of(EncodeParts(intra, timed_decode), steps);
  SizeOf(&seq, &p);
  return p;
}

// A stream: decode, METRO, heatmaps (frames known once it is read; the open sequence's size
// meanwhile). Loading the source first, when given.
JobPlan DecodePlan(const LoadedSequence* seq, int steps, bool load_source) {
  JobPlan p = JobPlan::Of({JobPart::kDecode, JobPart::kMeasure, JobPart::kHeatmaps}, steps);
  if (load_source) p.steps[0].insert(p.steps[0].begin(), JobPart::kLoad);
  SizeOf(seq, &p);
  return p;
}

// Reports a failed job: cancellation is not an error.
void ReportFailure(Model& model, const std::string& what, const Status& status) {
  if (status.code() == ErrorCode::kCancelled) model.Info(what + " cancelled");
  else model.Error(what + " failed: " + status.message(), status.code());
}

std::function<void(std::string)> OnException(Model& model, std::string what) {
  return [&model, what](std::string e) { model.Error(what + " failed: " + e); };
}

void ApplyResult(Model& model, std::shared_ptr<const CodingResult> r, const char* verb,
                 RunOrigin origin = RunOrigin::kEncode) {
  std::string text = std::string(verb) + " " + r->label + ": " + std::to_string(r->frame_count()) + " frames, " +
                     Number(r->bpvf()) + " bpvf";
  if (r->evaluated) text += ", RMSE " + Number(r->summary.rmse_seq);
  if (r->encode_seconds >= 0) text += ", encode " + Seconds(r->encode_seconds);
  // The whole job, not only the encoder: decoding and measuring can take longer than coding.
  if (r->job_seconds >= 0) text += ", whole job " + Seconds(r->job_seconds);
  const int id = model.AddResult(std::move(r), origin);
  model.Info("run #" + std::to_string(id) + ": " + text);
}

// Loads `source_path` if given (else takes `current`), decodes `path` against it.
Expected<CodingResult> DecodeAgainst(const std::string& path, const std::string& source_path, const FrameRange& range,
                                     std::shared_ptr<const LoadedSequence>* source, Progress& progress,
                                     std::string* note) {
  if (!source_path.empty() && !*source) {
    Expected<LoadedSequence> loaded = LoadSequenceJob(source_path, range, progress);
    if (!loaded.ok()) return loaded.status().WithContext("loading the source");
    *source = std::make_shared<const LoadedSequence>(std::move(*loaded));
  }
  return DecodeJob(path, source->get(), /*check_box=*/source_path.empty(), StudioMetricOptions(), progress, note);
}

bool StartOpenStream(Model& model, Worker& worker, const std::string& path, const std::string& source_path) {
  std::shared_ptr<const LoadedSequence> current = model.sequence;
  auto job = [&model, path, source_path, current](Progress& progress, RunQueue& queue) {
    std::shared_ptr<const LoadedSequence> source;
    if (!source_path.empty()) {
      Expected<LoadedSequence> loaded = LoadSequenceJob(source_path, FrameRange{}, progress);
      if (!loaded.ok()) {
        queue.Post([&model, s = loaded.status()] { ReportFailure(model, "Loading the source", s); });
        return;
      }
      source = std::make_shared<const LoadedSequence>(std::move(*loaded));
    } else if (current) {
      source = current;
    }
    std::string note;
    Expected<CodingResult> r =
        DecodeJob(path, source.get(), /*check_box=*/source_path.empty(), StudioMetricOptions(), progress, &note);
    if (r.ok() && !r->evaluated) source.reset();  // not its source: show the stream alone
    auto shared = r.ok() ? std::make_shared<const CodingResult>(std::move(*r)) : nullptr;
    queue.Post([&model, path, shared, source, status = r.status(), note] {
      if (!shared) return ReportFailure(model, "Decoding", status);
      if (source != model.sequence) model.SetSequence(source);
      NoteRecent(model.recent, path);
      if (!note.empty()) model.Info(note);
      const SolverOptions solver = model.settings.solver;  // not in the stream: keep the studio's
      model.settings = shared->settings;
      model.settings.solver = solver;
      ApplyResult(model, shared, "Opened", RunOrigin::kStream);
    });
  };
  return worker.Start("Decoding", job, OnException(model, "Decoding"), DecodePlan(current.get(), 1, !source_path.empty()));
}

}  // namespace

MetricOptions StudioMetricOptions() { return MetricOptions{}; }

bool StartOpen(Model& model, Worker& worker, const std::string& path, const FrameRange& range,
               const std::string& source) {
  if (IsStreamPath(path)) return StartOpenStream(model, worker, path, source);
  auto job = [&model, path, range](Progress& progress, RunQueue& queue) {
    Expected<LoadedSequence> loaded = LoadSequenceJob(path, range, progress);
    auto shared = loaded.ok() ? std::make_shared<const LoadedSequence>(std::move(*loaded)) : nullptr;
    queue.Post([&model, path, shared, status = loaded.status()] {
      if (!shared) return ReportFailure(model, "Loading", status);
      model.SetSequence(shared);
      NoteRecent(model.recent, path);
      model.Info("Opened " + shared->name + ": " + std::to_string(shared->frames.size()) + " frames, " +
                 FormatCount(shared->vertices) + " vertices");
    });
  };
  return worker.Start("Loading", job, OnException(model, "Loading"), JobPlan::Of({JobPart::kLoad}));
}

bool StartEncode(Model& model, Worker& worker) {
  if (!model.sequence) return false;
  std::shared_ptr<const LoadedSequence> seq = model.sequence;
  const EncoderSettings settings = model.settings;
  auto job = [&model, seq, settings](Progress& progress, RunQueue& queue) {
    Expected<CodingResult> r = EncodeJob(*seq, settings, StudioMetricOptions(), progress);
    auto shared = r.ok() ? std::make_shared<const CodingResult>(std::move(*r)) : nullptr;
    queue.Post([&model, seq, shared, status = r.status()] {
      if (!shared) return ReportFailure(model, "Encoding", status);
      if (model.sequence != seq) return model.Info("Encoding finished for a sequence no longer open; dropped");
      ApplyResult(model, shared, "Encoded");
    });
  };
  return worker.Start("Encoding", job, OnException(model, "Encoding"), EncodePlan(*seq, settings.intra_only, true));
}

int DracoRunAt(const Model& model, int qp) {
  for (const Run& r : model.runs.runs)
    if (r.intra() && r.settings.iframe.qp == qp) return r.id;
  return -1;
}

bool StartDracoReference(Model& model, Worker& worker, int qp) {
  const Run* a = model.runs.Find(model.runs.a);
  if (!model.sequence || worker.busy() || !a) return false;
  if (qp < 0) qp = a->settings.iframe.qp;
  if (DracoRunAt(model, qp) >= 0) return false;
  std::shared_ptr<const LoadedSequence> seq = model.sequence;
  EncoderSettings settings = a->settings;
  settings.intra_only = true;
  settings.iframe.qp = qp;
  auto job = [&model, seq, settings](Progress& progress, RunQueue& queue) {
    Expected<CodingResult> r = EncodeJob(*seq, settings, StudioMetricOptions(), progress, false);
    auto shared = r.ok() ? std::make_shared<const CodingResult>(std::move(*r)) : nullptr;
    queue.Post([&model, seq, shared, status = r.status()] {
      if (!shared) return ReportFailure(model, "Draco reference", status);
      if (model.sequence == seq) ApplyResult(model, shared, "Measured", RunOrigin::kSweep);
    });
  };
  return worker.Start("Draco reference", job, OnException(model, "Draco reference"), EncodePlan(*seq, true, false));
}

bool StartCompare(Model& model, Worker& worker, const std::string& a, const std::string& b,
                  const std::string& source_path, const FrameRange& range) {
  std::shared_ptr<const LoadedSequence> current = source_path.empty() ? model.sequence : nullptr;
  Worker* w = &worker;
  auto job = [&model, w, a, b, source_path, range, current](Progress& progress, RunQueue& queue) {
    std::shared_ptr<const LoadedSequence> source = current;
    std::string note_a, note_b;
    w->SetStep(0, 2);  // the ETA counts both streams
    Expected<CodingResult> ra = DecodeAgainst(a, source_path, range, &source, progress, &note_a);
    w->SetStep(1, 2);
    if (!ra.ok()) return queue.Post([&model, s = ra.status()] { ReportFailure(model, "Decoding A", s); });
    Expected<CodingResult> rb = DecodeAgainst(b, source_path, range, &source, progress, &note_b);
    if (!rb.ok()) return queue.Post([&model, s = rb.status()] { ReportFailure(model, "Decoding B", s); });
    if (!ra->evaluated && !rb->evaluated) source.reset();  // not their source: the streams alone
    auto sa = std::make_shared<const CodingResult>(std::move(*ra));
    auto sb = std::make_shared<const CodingResult>(std::move(*rb));
    queue.Post([&model, sa, sb, source, note_a, note_b] {
      if (source != model.sequence) model.SetSequence(source);
      for (const std::string& n : {note_a, note_b})
        if (!n.empty()) model.Info(n);
      model.SetCompare(false);
      ApplyResult(model, sa, "Opened", RunOrigin::kStream);
      ApplyResult(model, sb, "Opened", RunOrigin::kStream);  // A becomes B: swap back below
      model.SetPair(model.runs.b, model.runs.a);
      model.SetCompare(true);
      const SolverOptions solver = model.settings.solver;
      model.settings = sa->settings;
      model.settings.solver = solver;
    });
  };
  return worker.Start("Decoding A/B", job, OnException(model, "Decoding A/B"),
                      DecodePlan(current.get(), 2, !source_path.empty()));
}

namespace {

// A and B from a job: listed, made the pair and compared on the pair's own scale.
void ShowPair(Model& model, int a, const std::shared_ptr<const CodingResult>& b_result, const char* verb) {
  ApplyResult(model, b_result, verb, RunOrigin::kSweep);
  model.SetCompare(false);
  model.SetPair(a, model.runs.runs.back().id);
  model.SetCompare(true);
}

}  // namespace

bool StartDracoPair(Model& model, Worker& worker, DracoMatch match) {
  const Run* a = model.runs.Find(model.runs.a);
  const bool quality = match == DracoMatch::kQuality;
  if (!model.sequence || worker.busy() || !a || a->intra() || !(a->bpvf > 0)) return false;
  if (quality && !(a->evaluated && a->rmse > 0)) return false;
  std::shared_ptr<const LoadedSequence> seq = model.sequence;
  const EncoderSettings base = a->settings;
  const double target = quality ? a->rmse : a->bpvf;
  const int a_id = a->id;
  // Draco runs already listed are free probes.
  std::vector<std::pair<int, double>> known;
  std::map<int, int> run_at;  // qp -> listed Draco run
  for (const Run& r : model.runs.runs)
    if (r.intra() && r.settings.iframe.level == base.iframe.level && r.bpvf > 0 && r.evaluated)
      known.push_back({r.settings.iframe.qp, quality ? r.rmse : r.bpvf}), run_at[r.settings.iframe.qp] = r.id;
  Worker* w = &worker;
  constexpr int kProbes = 5;
  const char* what = quality ? "Equal-quality Draco" : "Equal-rate Draco";
  // Equal quality: Draco's error at A's qp is the I-frames' own, below A's (its P-frames drift):
  // start one qp bit coarser. Equal rate: Draco at A's qp costs ~3x A's bits: start 3 bits lower.
  const int start_qp = base.iframe.qp - (quality ? 1 : 3);
  auto job = [&model, w, seq, base, target, a_id, known, run_at, quality, start_qp, what](Progress& progress,
                                                                                        RunQueue& queue) {
    std::vector<std::pair<int, double>> probes = known;
    for (int i = 0; i < kProbes; ++i) {
      const int qp = quality ? NextQualityProbe(probes, target, start_qp, 1, 20)
                             : NextRateProbe(probes, target, start_qp, 1, 20);
      if (qp < 0) break;
      w->SetStep(i, kProbes + 1);
      Expected<DracoProbe> p = ProbeDraco(*seq, base, qp, quality, StudioMetricOptions(), progress);
      if (!p.ok()) return queue.Post([&model, st = p.status(), what] { ReportFailure(model, what, st); });
      probes.push_back({qp, quality ? p->rmse : p->bpvf});
    }
    const auto best = NearestProbe(probes, target, quality);
    w->SetStep(kProbes, kProbes + 1);
    const DracoMatch match = quality ? DracoMatch::kQuality : DracoMatch::kRate;
    if (auto it = run_at.find(best.first); it != run_at.end())  // measured already: compare it
      return queue.Post([&model, seq, a_id, b = it->second, match, probes] {
        if (model.sequence != seq || !model.runs.Find(a_id) || !model.runs.Find(b)) return;
        model.SetCompare(false);
        model.SetPair(a_id, b);
        model.SetCompare(true);
        model.draco_pair = {a_id, b, match, probes};
        model.Info(DracoPairText(model));
      });
    EncoderSettings s = base;
    s.intra_only = true;
    s.iframe.qp = best.first;
    Expected<CodingResult> r = EncodeJob(*seq, s, StudioMetricOptions(), progress, /*timed_decode=*/false);
    auto shared = r.ok() ? std::make_shared<const CodingResult>(std::move(*r)) : nullptr;
    queue.Post([&model, seq, a_id, shared, status = r.status(), match, probes, what] {
      if (!shared) return ReportFailure(model, what, status);
      if (model.sequence != seq || !model.runs.Find(a_id)) return;
      ShowPair(model, a_id, shared, match == DracoMatch::kQuality ? "Equal quality:" : "Equal rate:");
      model.draco_pair = {a_id, model.runs.b, match, probes};
      model.Info(DracoPairText(model));
    });
  };
  // Quality probes are measured (METRO), rate probes only coded.
  JobPlan plan = JobPlan::Of(quality ? std::vector<JobPart>{JobPart::kCodeIntra, JobPart::kMeasure}
                                     : std::vector<JobPart>{JobPart::kCodeIntra},
                             kProbes);
  plan.steps.push_back(EncodeParts(true, false));
  SizeOf(seq.get(), &plan);
  return worker.Start(what, job, OnException(model, what), plan);
}

bool StartEqualRateDraco(Model& model, Worker& worker) { return StartDracoPair(model, worker, DracoMatch::kRate); }

bool StartFixedRerun(Model& model, Worker& worker) {
  const Run* a = model.runs.Find(model.runs.a);
  const Run* b = model.runs.Find(model.runs.b);
  if (!model.sequence || worker.busy() || !a || !b) return false;
  std::shared_ptr<const LoadedSequence> seq = model.sequence;
  const EncoderSettings sa = WithFixedGofs(a->settings), sb = WithFixedGofs(b->settings);
  Worker* w = &worker;
  auto job = [&model, w, seq, sa, sb](Progress& progress, RunQueue& queue) {
    std::shared_ptr<const CodingResult> out[2];
    for (int i = 0; i < 2; ++i) {
      w->SetStep(i, 2);
      Expected<CodingResult> r = EncodeJob(*seq, i == 0 ? sa : sb, StudioMetricOptions(), progress, /*timed_decode=*/false);
      if (!r.ok()) return queue.Post([&model, st = r.status()] { ReportFailure(model, "Fixed-GoF re-run", st); });
      out[i] = std::make_shared<const CodingResult>(std::move(*r));
    }
    queue.Post([&model, seq, ra = out[0], rb = out[1]] {
      if (model.sequence != seq) return;
      ApplyResult(model, ra, "Fixed GoFs:", RunOrigin::kSweep);
      const int a_id = model.runs.runs.back().id;
      ShowPair(model, a_id, rb, "Fixed GoFs:");
    });
  };
  JobPlan plan = EncodePlan(*seq, false, false, 2);
  return worker.Start("Fixed-GoF re-run", job, OnException(model, "Fixed-GoF re-run"), plan);
}

bool StartRdSweep(Model& model, Worker& worker) {
  if (!model.sequence || worker.busy()) return false;
  std::shared_ptr<const LoadedSequence> seq = model.sequence;
  // Fixed structure: node counts compared without the I/P decision moving the GoFs.
  const EncoderSettings base = model.rd.fixed_structure ? WithFixedGofs(model.settings) : model.settings;
  size_t min_vertices = SIZE_MAX;
  for (const Mesh& m : seq->frames) min_vertices = std::min(min_vertices, m.vertex_count());
  const std::vector<RdPoint> plan = PlanRdSweep(base, min_vertices);
  model.rd.planned = int(plan.size());
  model.rd.done = 0;
  model.rd.status = "starting";
  Worker* w = &worker;
  auto job = [&model, w, seq, base, plan](Progress& progress, RunQueue& queue) {
    const auto t0 = std::chrono::steady_clock::now();
    for (size_t i = 0; i < plan.size(); ++i) {
      w->SetStep(int(i), int(plan.size()));
      const EncoderSettings s = RdPointSettings(base, plan[i]);
      Expected<CodingResult> r = EncodeJob(*seq, s, StudioMetricOptions(), progress, /*timed_decode=*/false);
      if (!r.ok()) {
        queue.Post([&model, s = r.status()] {
          model.rd.status = s.code() == ErrorCode::kCancelled ? "cancelled" : "failed";
          ReportFailure(model, "RD sweep", s);
        });
        return;
      }
      auto shared = std::make_shared<const CodingResult>(std::move(*r));
      queue.Post([&model, seq, shared, i, n = plan.size()] {
        if (model.sequence != seq) return;
        model.AddResult(shared, RunOrigin::kSweep);
        model.rd.done = int(i + 1);
        model.rd.status = std::to_string(i + 1) + " of " + std::to_string(n);
      });
    }
    queue.Post([&model, n = plan.size(), seconds = SecondsSince(t0)] {
      model.rd.status = "done";
      model.Info("Sweep finished: " + std::to_string(n) + " points in " + Seconds(seconds));
    });
  };
  return worker.Start("RD sweep", job, OnException(model, "RD sweep"), EncodePlan(*seq, false, false, int(plan.size())));
}

}  // namespace edmc::studio
