// The studio's frame loop body, independent of the platform: each Frame applies what the worker
// posted, starts pending jobs, lays out and draws every panel, renders the three views, presents,
// and then carries out what the panels asked for (open, encode, screenshots, recording).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <utility>
#include <string>

#include "app/studio/model.h"
#include "app/studio/options.h"
#include "app/studio/platform/platform.h"
#include "app/studio/run_queue.h"
#include "app/studio/scene.h"
#include "app/studio/ui/layout.h"
#include "app/studio/ui/panels.h"
#include "app/studio/video.h"
#include "app/studio/worker.h"

namespace edmc::studio {

class StudioApp {
 public:
  // Needs the platform's GL and ImGui contexts current. Starts opening options.input unless it
  // is empty (tests put a sequence into the model); with options.encode, encodes the sequence
  // once it is open.
  static Expected<std::unique_ptr<StudioApp>> Create(const StudioOptions& options);
  ~StudioApp();

  void Frame(Platform& platform);
  // Applies what the worker posted and starts pending jobs, without drawing (headless mode
  // waits for its startup jobs this way instead of rendering frames nobody sees).
  void Pump();

  // No job running or queued and nothing pending: what the startup asked for is done.
  bool idle() const;
  bool quit_requested() const { return quit_; }
  // Whether job results were applied since the last call (the window then draws a few more
  // frames, as after input: tables and layouts settle over two or three frames).
  bool TakeJobActivity() { return std::exchange(job_activity_, false); }

  // The next Frame writes a PNG of the window (view < 0) or of one view to `path`; the outcome
  // is in capture_status() after that frame.
  void RequestCapture(const std::string& path, int view = -1);
  const Status& capture_status() const { return capture_status_; }
  bool capture_pending() const { return !capture_path_.empty(); }
  // Writes dir/frame_0000.png ... one per frame of the timeline, one per Frame call, from frame 0.
  void StartRecording(const std::string& dir);
  // Writes an MP4 (PNG frames without ffmpeg, video.h) of one playback from frame 0, or with
  // `turntable` of one whole turn of the camera; one video frame per Frame call.
  void StartVideo(const std::string& path, bool turntable, int fps);
  bool recording() const { return sink_ != nullptr; }
  // The status of the last recording once it ended (ok while none ended badly).
  const Status& record_status() const { return record_status_; }
  // Called when the recent list changed (the window platform saves it).
  std::function<void(const std::vector<std::string>&)> on_recent_changed;

  // Lets a posted result wake the platform's event wait (call before jobs start).
  void SetWake(std::function<void()> wake) { queue_.SetWake(std::move(wake)); }
  Model& model() { return model_; }
  Worker& worker() { return worker_; }
  Scene& scene() { return *scene_; }
  const Layout& layout() const { return layout_; }
  // The first error of a job since startup (ok if none), for the headless exit code.
  const Status& first_error() const { return model_.first_error; }

 private:
  explicit StudioApp(const StudioOptions& options);
  void BeforeFrame(Platform& platform);
  void UpdateAb();
  static bool KeyWentDown();
  void DrawUi();
  void AfterFrame(const render::Image& shot);
  void WriteCapture(const render::Image& shot);
  void Record(const render::Image& shot);
  void PrepareRecordedFrame();
  void StartSink(Expected<std::unique_ptr<FrameSink>> sink, bool turntable, int fps, bool video);
  int WantedDracoQp() const;
  bool DracoReferenceWanted() const;
  void ApplyStartupFocus();
  uint64_t ShownGof() const;  // (result, GoF) of the frame shown
  void ApplyStartupView();
  std::string NewScreenshotPath(const std::string& what) const;
  void ExportRuns();
  void ExportNodes();

  StudioOptions options_;
  RunQueue queue_;
  Model model_;
  Worker worker_{&queue_};  // after the model and queue: joined before they go
  std::unique_ptr<Scene> scene_;
  Layout layout_;
  UiRequests requests_;
  bool pending_encode_ = false;
  bool pending_sweep_ = false;
  bool pending_equal_rate_ = false;  // --compare-draco, after the startup jobs
  bool pending_focus_ = false;       // --frame worst, --focus: once there is a result
  std::set<int> draco_tried_;        // qps of the presentation's Draco references started
  bool chrome_free_ = false;         // a video records: presentation layout, no tooltips or hover
  int deferred_video_ = 0;           // 1 playback, 2 turntable: asked for, waiting for the Draco run
  bool saved_present_ = false, saved_tooltips_ = true, saved_worst_ = true;  // restored when it ends
  uint64_t shown_gof_ = UINT64_MAX;  // (result, GoF) of the last frame: node ids are per GoF
  bool moving_ = false;         // the picture changed by itself last frame (drag, playback)
  glm::mat4 last_view_{0.0f};   // the camera at the end of the last frame
  bool quit_ = false;
  bool job_activity_ = false;
  std::string capture_path_;
  int capture_view_ = -1;
  Status capture_status_;
  std::unique_ptr<FrameSink> sink_;
  VideoPlan plan_;
  int record_index_ = 0;
  Status record_status_;
  bool startup_view_applied_ = false;
  std::vector<std::string> recent_saved_;  // what on_recent_changed last saw
};

}  // namespace edmc::studio
