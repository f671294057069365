#include "app/studio/controller.h"

#include <cstdio>
#include <memory>

#include "app/studio/jobs.h"
#include "app/studio/recent.h"
#include "app/studio/ui/format.h"
#include "codec/decoder.h"

namespace edmc::studio {

namespace {

std::string Seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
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
  if (r->encode_seconds >= 0) text += ", " + Seconds(r->encode_seconds);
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
  return worker.Start("Decoding", job, OnException(model, "Decoding"));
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
  return worker.Start("Loading", job, OnException(model, "Loading"));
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
  return worker.Start("Encoding", job, OnException(model, "Encoding"));
}

int DracoRunAt(const Model& model, int qp) {
  for (const Run& r : model.runs.runs)
    if (r.intra() && r.settings.iframe.qp == qp) return r.id;
  return -1;
}

bool StartDracoReference(Model& model, Worker& worker) {
  const Run* a = model.runs.Find(model.runs.a);
  if (!model.sequence || worker.busy() || !a || DracoRunAt(model, a->settings.iframe.qp) >= 0) return false;
  std::shared_ptr<const LoadedSequence> seq = model.sequence;
  EncoderSettings settings = a->settings;
  settings.intra_only = true;
  auto job = [&model, seq, settings](Progress& progress, RunQueue& queue) {
    Expected<CodingResult> r = EncodeJob(*seq, settings, StudioMetricOptions(), progress, false);
    auto shared = r.ok() ? std::make_shared<const CodingResult>(std::move(*r)) : nullptr;
    queue.Post([&model, seq, shared, status = r.status()] {
      if (!shared) return ReportFailure(model, "Draco reference", status);
      if (model.sequence == seq) ApplyResult(model, shared, "Measured", RunOrigin::kSweep);
    });
  };
  return worker.Start("Draco reference", job, OnException(model, "Draco reference"));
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
  return worker.Start("Decoding A/B", job, OnException(model, "Decoding A/B"));
}

bool StartRdSweep(Model& model, Worker& worker) {
  if (!model.sequence || worker.busy()) return false;
  std::shared_ptr<const LoadedSequence> seq = model.sequence;
  const EncoderSettings base = model.settings;
  size_t min_vertices = SIZE_MAX;
  for (const Mesh& m : seq->frames) min_vertices = std::min(min_vertices, m.vertex_count());
  const std::vector<RdPoint> plan = PlanRdSweep(base, min_vertices);
  model.rd.planned = int(plan.size());
  model.rd.done = 0;
  model.rd.status = "starting";
  Worker* w = &worker;
  auto job = [&model, w, seq, base, plan](Progress& progress, RunQueue& queue) {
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
    queue.Post([&model] { model.rd.status = "done"; });
  };
  return worker.Start("RD sweep", job, OnException(model, "RD sweep"));
}

}  // namespace edmc::studio
