// The studio's state without any GL: the loaded sequence, the current coding result, what is
// selected, how the views look, the timeline, the camera and the messages. Panels edit it in
// place (Dear ImGui style); the worker never touches it: its results arrive through the
// RunQueue and are applied here on the UI thread.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/studio/coding_result.h"
#include "app/studio/playback.h"
#include "codec/geometry/mesh.h"
#include "codec/settings.h"
#include "codec/core/status.h"
#include "render/camera.h"

namespace edmc::studio {

struct LoadedSequence {
  std::string input;   // as opened (folder, pattern or file)
  std::string name;    // short name for titles
  std::vector<Mesh> frames;
  Aabb box;            // over all frames
  double diag = 0;     // its diagonal (the heatmap's relative unit)
  uint64_t vertices = 0;
};

enum class HeatRangeMode : int { kSequence = 0, kFrame = 1, kCustom = 2 };

struct ViewSettings {
  bool show_nodes = true;
  bool show_regions = false;  // tint the decoded view by dominant node
  bool wireframe = false;
  bool flat = false;
  bool show_hidden_nodes = true;
  float node_scale = 1.0f;
  HeatRangeMode heat_mode = HeatRangeMode::kSequence;
  float custom_min = 0.0f, custom_max = 0.01f;  // scene units
  bool show_timings = true;  // golden tests hide times, which differ from run to run
};

struct RdPoint {
  enum Kind { kDeformation, kIntra } kind = kDeformation;
  int nodes = 0;  // kDeformation
  int qp = 0;
  double bpvf = 0;
  double rmse = 0;            // the paper's sequence RMSE (method.md 8), scene units
  double rmse_over_diag = 0;
};

struct RdSweep {
  std::vector<RdPoint> points;
  int planned = 0;  // points in the running (or last) sweep
  std::string status;
};

// The file browser's state: the folder shown, its listing (cached: refreshed on a change of
// folder) and the highlighted entry.
struct BrowserEntry {
  std::string name;
  bool directory = false;
  uintmax_t bytes = 0;
};
struct BrowserState {
  std::string dir;
  std::string listed_dir;  // the folder `entries` belong to
  std::vector<BrowserEntry> entries;
  int mesh_files = 0;      // .obj / .ply files in the folder: the frames it would open as
  std::string selected;
  std::string typed;       // the path field
  std::string error;
};

struct Message {
  bool error = false;
  std::string text;
};

struct Model {
  std::shared_ptr<const LoadedSequence> sequence;
  std::shared_ptr<const CodingResult> result;
  uint64_t sequence_generation = 0;  // bumped on every change, so the scene knows what to upload
  uint64_t result_generation = 0;

  EncoderSettings settings;
  ViewSettings view;
  Playback playback;
  render::Camera camera;
  int hovered_node = -1;
  int selected_node = -1;
  RdSweep rd;
  std::vector<Message> messages;
  Status first_error;  // the first failure since startup (the headless exit code)

  bool show_help = false;
  bool show_browser = false;
  int sidebar = -1;  // -1: shown when the window is wide enough; 0 hidden, 1 shown (Tab)
  BrowserState browser;

  // Frames on the timeline: the result's if there is one, else the sequence's.
  int frame_count() const;
  int frame() const { return playback.frame; }
  // Null when there is none for the current frame.
  const Mesh* source_frame() const;
  const EncodedFrame* coded_frame() const;
  const GofOverlay* overlay() const;
  // Bounding-box diagonal of what is shown (sequence, else the reconstruction).
  double diag() const;

  // Replaces the sequence; drops the result (it belonged to the old one) and fits the camera.
  void SetSequence(std::shared_ptr<const LoadedSequence> seq);
  // Replaces the result at once (the old one stays valid for whoever still holds it).
  void SetResult(std::shared_ptr<const CodingResult> res);
  void Info(std::string text);
  void Error(std::string text, ErrorCode code = ErrorCode::kInternal);
};

// R: the camera back home, facing the person (camera_home.h), the whole sequence in view.
void ResetCamera(Model& model);
// F: fits the sequence (or the reconstruction) keeping the direction.
void FitCamera(Model& model);

}  // namespace edmc::studio
