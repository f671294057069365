// The studio's state without any GL: the loaded sequence, the current coding result, what is
// selected, how the views look, the timeline, the camera and the messages. Panels edit it in
// place (Dear ImGui style); the worker never touches it: its results arrive through the
// RunQueue and are applied here on the UI thread.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/studio/ab_compare.h"
#include "app/studio/coding_result.h"
#include "app/studio/playback.h"
#include "app/studio/runs.h"
#include "codec/geometry/mesh.h"
#include "codec/settings.h"
#include "codec/core/status.h"
#include "render/camera.h"
#include "render/colormap.h"

namespace edmc::studio {

struct LoadedSequence {
  std::string input;   // as opened (folder, pattern or file)
  std::string name;    // short name for titles
  std::vector<Mesh> frames;
  std::vector<std::string> paths;  // the file of each frame (empty when made in memory)
  std::vector<int> file_numbers;   // the number in each file's name (-1: none), for the timeline
  Aabb box;            // over all frames
  double diag = 0;     // its diagonal (the heatmap's relative unit)
  uint64_t vertices = 0;
};

enum class HeatRangeMode : int { kSequence = 0, kFrame = 1, kCustom = 2 };
// Locked: the heatmap's top is a fixed fraction of the bbox diagonal, the same for every run, so
// runs compare by colour. Auto locks while two runs are compared.
enum class HeatLock : int { kAuto = 0, kOn = 1, kOff = 2 };

// Which way the error heatmap measures (both directions of the brief): the distance of each
// decoded vertex to the source surface, drawn on M'_t (decoded_to_source: surface that should
// not be there), of each source vertex to the decoded surface, drawn on M_t (source_to_decoded:
// surface that is missing), or both side by side in the error column.
enum class ErrorSide : int { kDecoded = 0, kSource = 1, kBoth = 2 };
const char* ErrorSideName(ErrorSide s);  // "decoded", "source", "both" (the --error values)

struct ViewSettings {
  bool show_nodes = true;
  bool show_regions = false;  // tint the decoded view by dominant node
  bool wireframe = false;
  bool flat = false;
  bool show_hidden_nodes = true;
  float node_scale = 1.0f;
  HeatRangeMode heat_mode = HeatRangeMode::kSequence;
  float custom_min = 0.0f, custom_max = 0.01f;  // scene units
  HeatLock heat_lock = HeatLock::kAuto;
  double lock_fraction = 0;  // the locked top / bbox diagonal; 0: taken from the first run
  bool lock_typed = false;   // typed in (or --lock): never re-chosen from the data
  render::Colormap colormap = render::Colormap::kTurbo;
  bool signed_error = false;  // heatmap of the signed distance (outside +, inside -)
  bool file_numbers = false;  // timeline and titles number frames by their files
  bool show_timings = true;  // golden tests hide times, which differ from run to run
  // Residuals (method.md 7): the decoded view and the heatmap can each show the prediction
  // GT(M'_{t-1}) before its residuals instead of M'_t after them (X switches both).
  bool decoded_before_residual = false;
  bool error_before_residual = false;
  bool nodes_by_cost = true;  // key nodes coloured by their ADMM removal cost, where known (K)
  ErrorSide error_side = ErrorSide::kBoth;  // while comparing, "both" shows decoded_to_source
  bool ab_diff = false;       // comparing: the second heatmap shows A's error minus B's (M)
  // The decoded view coloured by what made each face (refined, patch) with the frame's deleted
  // faces over it, translucent (U); the heatmaps keep their colours.
  bool face_origin = false;
  bool show_worst = true;     // mark the frame's worst point (either direction) in every view
  bool tooltips = true;       // off in the presentation layout and in recordings
};

// One planned point of a rate-distortion sweep; finished points become runs.
struct RdPoint {
  enum Kind { kDeformation, kIntra, kResidual } kind = kDeformation;
  int nodes = 0;  // kDeformation, kResidual
  int qp = 0;
  float residual_step = 0;  // kResidual: fraction of the bbox diagonal
};

struct RdSweep {
  bool fixed_structure = false;  // node-count points without the I/P decision: GoFs stay fixed
  int planned = 0;  // points in the running (or last) sweep
  int done = 0;
  std::string status;
  bool log_axes = true;  // the RD plot's axes (bpvf spans 1 to 20: linear squeezes the ED curve)
  // The RD plot's view: zoom (1 = every run) around a centre, as fractions of each axis's range.
  float zoom = 1, zoom_x = 0.5f, zoom_y = 0.5f;
};

// Two runs side by side: the decoded and error views split into A | B, or (flip) one of them
// at full size, switched with one key.
struct CompareState {
  bool on = false;
  bool flip = false;    // one run at a time instead of side by side
  bool show_b = false;  // flip: B is shown
};

// How the Draco demo pairs Draco all-intra with a deformation run: at the qp whose RMSE is
// nearest the run's (equal quality, the default: "Draco needs N x the bits for this quality"),
// or whose rate is (equal rate: a straw man when Draco's qp falls below kFairDracoQp).
enum class DracoMatch : int { kQuality = 0, kRate = 1 };
inline constexpr int kFairDracoQp = 7;  // below it Draco all-intra is a box or a voxel man
struct DracoPairing {
  int edmc = -1, draco = -1;  // run ids; -1: no pairing made
  DracoMatch match = DracoMatch::kQuality;
  std::vector<std::pair<int, double>> probes;  // (qp, RMSE or bpvf) the search measured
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
  int hovered_side = 0, selected_side = 0;  // 0: run A, 1: run B (node ids are per run and GoF)
  RdSweep rd;
  RunList runs;
  CompareState compare;
  std::shared_ptr<const CodingResult> result_b;  // run B while comparing, else null
  DracoPairing draco_pair;  // the last Draco demo pairing (captions say how it was matched)
  AbFrame ab;  // A against B in the current frame (UpdateAbFrame, on the UI thread)
  std::vector<Message> messages;
  std::vector<std::string> caption_shown;  // the presentation caption's lines as last drawn (--report)
  Status first_error;  // the first failure since startup (the headless exit code)

  bool show_help = false;
  bool show_browser = false;
  bool present = false;          // the presentation layout (views and a caption)
  bool turntable = false;        // the camera turns around the person
  float turntable_seconds = 12;  // one whole turn
  float front_yaw = 0;           // the camera yaw that faces the person (set by ResetCamera)
  std::vector<std::string> recent;  // recently opened sequences and streams, newest first
  int sidebar = -1;  // -1: shown when the window is wide enough; 0 hidden, 1 shown (Tab)
  BrowserState browser;

  // Frames on the timeline: the result's if there is one (the longer of A and B), else the
  // sequence's.
  int frame_count() const;
  int frame() const { return playback.frame; }
  // Null when there is none for the current frame. Side 0 is run A (the shown result), 1 is B.
  const Mesh* source_frame() const;
  const CodingResult* result_of(int side) const { return side == 1 ? result_b.get() : result.get(); }
  const EncodedFrame* coded_frame(int side = 0) const;
  const GofOverlay* overlay(int side = 0) const;
  // Comparing, and both runs have a reconstruction to show.
  bool comparing() const { return compare.on && result && result_b; }
  // Bounding-box diagonal of what is shown (sequence, else the reconstruction).
  double diag() const;

  // Replaces the sequence; drops the result (it belonged to the old one) and fits the camera.
  void SetSequence(std::shared_ptr<const LoadedSequence> seq);
  // A finished result becomes a run. Encodes and streams are shown at once: as A (the previous A
  // becomes B, ready to compare), or while comparing as B against the A kept as the reference.
  // Sweep points are only listed. Returns the run's id.
  int AddResult(std::shared_ptr<const CodingResult> res, RunOrigin origin = RunOrigin::kEncode);
  // The same, shown at once (tests and the stream loader).
  void SetResult(std::shared_ptr<const CodingResult> res) { AddResult(std::move(res)); }
  // Makes runs a and b the pair (either may be -1) and shows them.
  void SetPair(int a, int b);
  void SetCompare(bool on);
  // Points `result` and `result_b` at the pair's reconstructions after any change to the runs.
  void SyncShown();
  void Info(std::string text);
  void Error(std::string text, ErrorCode code = ErrorCode::kInternal);
};

// 1, 2 or 5 times a power of ten, the nearest to v on a log scale (0 for v <= 0): a lock value
// one can read that stays within 1.6x of the data's own.
double NiceNearest(double v);
// The heatmap lock for a pair (b may be null): the 98th percentile of both runs' vertex errors
// in both directions, but at least kLockOverIFrameNoise x that of the deformation runs'
// I-frames, over the diagonal, to the nearest 1-2-5 step; 0 without data.
inline constexpr double kLockOverIFrameNoise = 4;
double PairLockFraction(const CodingResult* a, const CodingResult* b, double diag);
// Re-chooses the lock from the shown pair (unless it was typed in).
void RefitLock(Model& model);

// Comparing: goes to the pair's worst P-frame (PairWorstPFrame), where the runs differ; pauses.
void OpenOnWorstPFrame(Model& model);

// R: the camera back home, facing the person (camera_home.h), the whole sequence in view.
void ResetCamera(Model& model);
// F: fits the sequence (or the reconstruction) keeping the direction.
void FitCamera(Model& model);

}  // namespace edmc::studio
