#include "app/studio/model.h"

#include "app/studio/camera_home.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace edmc::studio {

int Model::frame_count() const {
  if (result) return std::max(result->frame_count(), result_b ? result_b->frame_count() : 0);
  return sequence ? int(sequence->frames.size()) : 0;
}

const Mesh* Model::source_frame() const {
  if (!sequence || frame() < 0 || frame() >= int(sequence->frames.size())) return nullptr;
  return &sequence->frames[size_t(frame())];
}

const EncodedFrame* Model::coded_frame(int side) const {
  const CodingResult* r = result_of(side);
  if (!r || frame() < 0 || frame() >= r->frame_count()) return nullptr;
  return &r->frames[size_t(frame())];
}

const GofOverlay* Model::overlay(int side) const {
  const CodingResult* r = result_of(side);
  if (!r || frame() < 0 || frame() >= int(r->overlay.size())) return nullptr;
  return r->overlay[size_t(frame())].get();
}

double Model::diag() const {
  double d = 0;
  if (sequence) d = sequence->diag;
  if (!(d > 0) && result) d = result->summary.diag;
  if (!(d > 0) && coded_frame()) d = BoundingBox(coded_frame()->mesh).diagonal();
  return d > 0 ? d : 1.0;  // never 0: it divides and scales
}

void Model::SetSequence(std::shared_ptr<const LoadedSequence> seq) {
  sequence = std::move(seq);
  result.reset();
  ++sequence_generation;
  ++result_generation;
  hovered_node = selected_node = -1;
  const bool log_axes = rd.log_axes;
  rd = RdSweep{};  // its points measured the old sequence, and so did the runs
  rd.log_axes = log_axes;
  runs = RunList{};
  result_b.reset();
  compare = CompareState{};
  SeekFrame(playback, playback.frame, frame_count());
  if (sequence) ResetCamera(*this);
}

const char* ErrorSideName(ErrorSide s) {
  switch (s) {
    case ErrorSide::kDecoded: return "decoded";
    case ErrorSide::kSource: return "source";
    case ErrorSide::kBoth: break;
  }
  return "both";
}

double NiceNearest(double v) {
  if (!(v > 0) || !std::isfinite(v)) return 0;
  const double mag = std::pow(10.0, std::floor(std::log10(v)));
  double best = mag, gap = 1e300;
  for (double m : {1.0, 2.0, 5.0, 10.0})  // nearest on a log scale: 1.4 -> 1, 1.5 -> 2, 3.2 -> 5
    if (const double g = std::abs(std::log(m * mag / v)); g < gap) gap = g, best = m * mag;
  return best;
}

namespace {

// Every finite vertex error of a result in both directions (the heatmap's values).
void AppendErrors(const CodingResult* r, std::vector<float>* all) {
  if (!r) return;
  for (const EncodedFrame& f : r->frames) all->insert(all->end(), f.vertex_error.begin(), f.vertex_error.end());
  for (const std::vector<float>& e : r->source_error) all->insert(all->end(), e.begin(), e.end());
}

}  // namespace

// The vertex errors of a deformation run's I-frames, both directions: its quantisation noise.
void AppendIFrameErrors(const CodingResult* r, std::vector<float>* out) {
  if (!r) return;
  bool any_p = false;
  for (const EncodedFrame& f : r->frames) any_p |= f.info.type != format::FrameType::kIntra;
  if (!any_p) return;  // all-intra: nothing drifts, no floor from it
  for (size_t t = 0; t < r->frames.size(); ++t) {
    if (r->frames[t].info.type != format::FrameType::kIntra) continue;
    out->insert(out->end(), r->frames[t].vertex_error.begin(), r->frames[t].vertex_error.end());
    if (t < r->source_error.size()) out->insert(out->end(), r->source_error[t].begin(), r->source_error[t].end());
  }
}

double PairLockFraction(const CodingResult* a, const CodingResult* b, double diag) {
  if (!(diag > 0)) return 0;
  std::vector<float> all, iframes;
  AppendErrors(a, &all);
  AppendErrors(b, &all);
  AppendIFrameErrors(a, &iframes);
  AppendIFrameErrors(b, &iframes);
  // Above the I-frames' own error: their quantisation noise stays in the cool quarter of the
  // scale and drift reads as the colours warming (a lock at the noise's level painted it as
  // red-yellow camouflage).
  double top = std::max(double(RobustMax(all)), kLockOverIFrameNoise * RobustMax(iframes));
  if (!(top > 0))  // figures without per-vertex errors: the larger of the runs' own scales
    top = std::max(a ? a->sequence_error_scale : 0.0f, b ? b->sequence_error_scale : 0.0f);
  return NiceNearest(top / diag);
}

void OpenOnWorstPFrame(Model& m) {
  if (!m.comparing()) return;
  const int t = PairWorstPFrame(*m.result, *m.result_b);
  if (t < 0) return;
  SeekFrame(m.playback, t, m.frame_count());
  m.playback.playing = false;
}

void RefitLock(Model& m) {
  if (m.view.lock_typed) return;
  const CodingResult* b = m.compare.on ? m.result_b.get() : nullptr;
  if (const double f = PairLockFraction(m.result.get(), b, m.diag()); f > 0) m.view.lock_fraction = f;
}

int Model::AddResult(std::shared_ptr<const CodingResult> res, RunOrigin origin) {
  if (!res) return -1;
  // Until a pair is compared, the lock comes from the first run measured against a source.
  if (view.lock_fraction <= 0 && res->evaluated && res->summary.diag > 0)
    view.lock_fraction = PairLockFraction(res.get(), nullptr, res->summary.diag);
  const int id = AddRun(runs, res, origin);
  if (origin == RunOrigin::kSweep) {
    if (runs.a < 0) runs.a = id;
  } else if (compare.on && runs.a >= 0) {
    runs.b = id;
  } else {
    runs.b = runs.a;
    runs.a = id;
  }
  DropOldReconstructions(runs, 8);
  SyncShown();
  return id;
}

void Model::SetPair(int a, int b) {
  runs.a = a;
  runs.b = b;
  SyncShown();
}

void Model::SetCompare(bool on) {
  const bool starts = on && !compare.on;
  compare.on = on;
  SyncShown();
  // A comparison's scale comes from the pair's own data; it stays while the pair changes
  // (switching A or B keeps the colours comparable) until the comparison starts again.
  if (starts && comparing()) RefitLock(*this);
  // The answer in view: a comparison opens on the pair's worst P-frame (a shared I-frame is grey).
  if (starts && comparing()) OpenOnWorstPFrame(*this);
}

void Model::SyncShown() {
  const Run* a = runs.Find(runs.a);
  const Run* b = compare.on ? runs.Find(runs.b) : nullptr;
  std::shared_ptr<const CodingResult> ra = a ? a->result : nullptr, rb = b ? b->result : nullptr;
  if (ra == result && rb == result_b) return;
  const bool had = result != nullptr;
  result = std::move(ra);
  result_b = std::move(rb);
  ++result_generation;
  hovered_node = -1;
  if (selected_side == 1 && !result_b) selected_node = -1;
  if (!overlay(selected_side) || selected_node >= int(overlay(selected_side)->regions.size())) selected_node = -1;
  SeekFrame(playback, playback.frame, frame_count());
  if (!had && !sequence && result && !result->frames.empty()) ResetCamera(*this);
}

void Model::Info(std::string text) {
  messages.push_back({false, std::move(text)});
  if (messages.size() > 200) messages.erase(messages.begin());
}

void Model::Error(std::string text, ErrorCode code) {
  std::fprintf(stderr, "edmc-studio: %s\n", text.c_str());
  if (first_error.ok()) first_error = Status(code, text);
  messages.push_back({true, std::move(text)});
  if (messages.size() > 200) messages.erase(messages.begin());
}

namespace {

// What the camera frames: the sequence, else the first reconstructed frame.
const Mesh* FirstMesh(const Model& m) {
  if (m.sequence && !m.sequence->frames.empty()) return &m.sequence->frames[0];
  if (m.result && !m.result->frames.empty()) return &m.result->frames[0].mesh;
  return nullptr;
}

Aabb SceneBox(const Model& m) {
  if (m.sequence) return m.sequence->box;
  const Mesh* first = FirstMesh(m);
  return first ? BoundingBox(*first) : Aabb{};
}

}  // namespace

void ResetCamera(Model& model) {
  HomeCamera(model.camera, SceneBox(model), FirstMesh(model));
  model.front_yaw = model.camera.yaw() - render::Camera().yaw();  // home is a turn off the front
}

void FitCamera(Model& model) {
  const Aabb box = SceneBox(model);
  if (box.valid()) model.camera.Fit({box.min.x(), box.min.y(), box.min.z()}, {box.max.x(), box.max.y(), box.max.z()});
}

}  // namespace edmc::studio
