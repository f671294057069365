#include "app/studio/controller.h"

#include <cstdio>
#include <memory>

#include "app/studio/jobs.h"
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

void ApplyResult(Model& model, std::shared_ptr<const CodingResult> r, const char* verb) {
  std::string text = std::string(verb) + " " + r->label + ": " + std::to_string(r->frame_count()) + " frames, " +
                     Number(r->bpvf()) + " bpvf";
  if (r->evaluated) text += ", RMSE " + Number(r->summary.rmse_seq);
  if (r->encode_seconds >= 0) text += ", " + Seconds(r->encode_seconds);
  model.SetResult(std::move(r));
  model.Info(text);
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
    queue.Post([&model, shared, source, status = r.status(), note] {
      if (!shared) return ReportFailure(model, "Decoding", status);
      if (source != model.sequence) model.SetSequence(source);
      if (!note.empty()) model.Info(note);
      const SolverOptions solver = model.settings.solver;  // not in the stream: keep the studio's
      model.settings = shared->settings;
      model.settings.solver = solver;
      ApplyResult(model, shared, "Opened");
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
    queue.Post([&model, shared, status = loaded.status()] {
      if (!shared) return ReportFailure(model, "Loading", status);
      model.SetSequence(shared);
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

bool StartRdSweep(Model& model, Worker& worker) {
  if (!model.sequence || worker.busy()) return false;
  std::shared_ptr<const LoadedSequence> seq = model.sequence;
  const EncoderSettings base = model.settings;
  size_t min_vertices = SIZE_MAX;
  for (const Mesh& m : seq->frames) min_vertices = std::min(min_vertices, m.vertex_count());
  const std::vector<RdPoint> plan = PlanRdSweep(base, min_vertices);
  model.rd.points.clear();
  model.rd.planned = int(plan.size());
  auto job = [&model, seq, base, plan](Progress& progress, RunQueue& queue) {
    for (size_t i = 0; i < plan.size(); ++i) {
      queue.Post([&model, i, n = plan.size()] { model.rd.status = "point " + std::to_string(i + 1) + " of " + std::to_string(n); });
      Expected<RdPoint> p = RdPointJob(*seq, base, plan[i], StudioMetricOptions(), progress);
      if (!p.ok()) {
        queue.Post([&model, s = p.status()] {
          model.rd.status = s.code() == ErrorCode::kCancelled ? "cancelled" : "failed";
          ReportFailure(model, "RD sweep", s);
        });
        return;
      }
      queue.Post([&model, seq, point = *p] {
        if (model.sequence == seq) model.rd.points.push_back(point);
      });
    }
    queue.Post([&model] { model.rd.status = "done"; });
  };
  return worker.Start("RD sweep", job, OnException(model, "RD sweep"));
}

}  // namespace edmc::studio
