#include "app/studio/model.h"

#include "app/studio/camera_home.h"

#include <algorithm>
#include <cstdio>

namespace edmc::studio {

int Model::frame_count() const {
  if (result) return result->frame_count();
  return sequence ? int(sequence->frames.size()) : 0;
}

const Mesh* Model::source_frame() const {
  if (!sequence || frame() < 0 || frame() >= int(sequence->frames.size())) return nullptr;
  return &sequence->frames[size_t(frame())];
}

const EncodedFrame* Model::coded_frame() const {
  if (!result || frame() < 0 || frame() >= result->frame_count()) return nullptr;
  return &result->frames[size_t(frame())];
}

const GofOverlay* Model::overlay() const {
  if (!result || frame() < 0 || frame() >= int(result->overlay.size())) return nullptr;
  return result->overlay[size_t(frame())].get();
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
  rd = RdSweep{};  // its points measured the old sequence
  SeekFrame(playback, playback.frame, frame_count());
  if (sequence) ResetCamera(*this);
}

void Model::SetResult(std::shared_ptr<const CodingResult> res) {
  result = std::move(res);
  ++result_generation;
  hovered_node = -1;
  if (!overlay() || selected_node >= int(overlay()->regions.size())) selected_node = -1;
  SeekFrame(playback, playback.frame, frame_count());
  if (!sequence && result && !result->frames.empty()) ResetCamera(*this);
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

void ResetCamera(Model& model) { HomeCamera(model.camera, SceneBox(model), FirstMesh(model)); }

void FitCamera(Model& model) {
  const Aabb box = SceneBox(model);
  if (box.valid()) model.camera.Fit({box.min.x(), box.min.y(), box.min.z()}, {box.max.x(), box.max.y(), box.max.z()});
}

}  // namespace edmc::studio
