#include "app/studio/studio_app.h"

#include <imgui.h>

#include <cfloat>
#include <filesystem>

#include "app/studio/caption.h"
#include "app/studio/controller.h"
#include "app/studio/focus.h"
#include "app/studio/frame_queries.h"
#include "codec/core/file_util.h"
#include "render/image_io.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace fs = std::filesystem;

Expected<std::unique_ptr<StudioApp>> StudioApp::Create(const StudioOptions& options) {
  std::unique_ptr<StudioApp> app(new StudioApp(options));
  auto scene = Scene::Create();
  if (!scene) return InternalError("cannot set up the renderer: " + scene.error());
  app->scene_ = std::move(*scene);
  if (!options.compare_a.empty())
    (void)StartCompare(app->model_, app->worker_, options.compare_a, options.compare_b, options.source, options.range);
  else if (!options.input.empty())
    (void)StartOpen(app->model_, app->worker_, options.input, options.range, options.source);
  return app;
}

StudioApp::StudioApp(const StudioOptions& options) : options_(options) {
  model_.settings = options.settings;
  model_.playback.frame = options.frame;  // clamped once the sequence is open
  model_.present = options.present;
  model_.turntable = options.turntable && options.video.empty();  // a video turns by its plan
  if (options.colormap >= 0) model_.view.colormap = render::Colormap(options.colormap);
  if (options.lock > 0) model_.view.lock_fraction = options.lock, model_.view.heat_lock = HeatLock::kOn;
  if (options.lock > 0) model_.view.lock_typed = true;
  if (options.error_side >= 0) model_.view.error_side = ErrorSide(options.error_side);
  model_.view.face_origin = options.face_origin;
  model_.view.ab_diff = options.diff;
  model_.rd.fixed_structure = options.sweep_fixed;
  pending_encode_ = options.encode;
  pending_sweep_ = options.sweep;
  pending_equal_rate_ = options.compare_draco;
  // --frame N is applied again at the end: a comparison opens on its worst P-frame.
  pending_focus_ = options.frame_worst || !options.focus.empty() || options.frame_given;
}

// --camera once there is something to look at (opening resets the camera).
void StudioApp::ApplyStartupView() {
  if (startup_view_applied_ || (!model_.sequence && !model_.result)) return;
  startup_view_applied_ = true;
  if (options_.camera >= 0) ApplyCameraPreset(model_, CameraPreset(options_.camera));
}

StudioApp::~StudioApp() {
  worker_.Cancel();
  worker_.Wait();
}

bool StudioApp::idle() const {
  return !worker_.busy() && queue_.pending() == 0 && !pending_encode_ && !pending_sweep_ && !pending_equal_rate_ &&
         !DracoReferenceWanted() && !pending_focus_;
}

// The presentation caption says how many times smaller than Draco at the same qp a run is: in
// the presentation layout (and in videos, which use it) that Draco run is made when missing,
// once per qp.
int StudioApp::WantedDracoQp() const {
  // Presenting, or about to record a video (which presents); never while recording.
  const bool presenting = model_.present || !options_.video.empty() || deferred_video_ != 0;
  if (!presenting || recording() || !model_.sequence) return -1;
  if (ShownDracoPair(model_).shown) return -1;  // the Draco demo's pair compares itself
  for (int side = 0; side < (model_.comparing() ? 2 : 1); ++side) {
    const Run* r = model_.runs.Find(side ? model_.runs.b : model_.runs.a);
    if (!r || r->intra()) continue;
    const int qp = r->settings.iframe.qp;
    if (DracoRunAt(model_, qp) < 0 && !draco_tried_.count(qp)) return qp;
  }
  return -1;
}

bool StudioApp::DracoReferenceWanted() const { return WantedDracoQp() >= 0; }

// --frame worst and --focus, once the startup jobs have made something to look at.
void StudioApp::ApplyStartupFocus() {
  pending_focus_ = false;
  if (!model_.result) return;
  if (options_.frame_given) SeekFrame(model_.playback, options_.frame, model_.frame_count());
  if (options_.frame_worst) GoToWorstFrame(model_, false);
  if (options_.focus == "worst") FocusWorstPoint(model_);
  else if (options_.focus == "region") SelectNextWorseRegion(model_);
}

void StudioApp::RequestCapture(const std::string& path, int view) {
  capture_path_ = path;
  capture_view_ = view;
  capture_status_ = Status::Ok();
}

void StudioApp::StartSink(Expected<std::unique_ptr<FrameSink>> sink, bool turntable, int fps, bool video) {
  if (!sink.ok()) {
    record_status_ = sink.status();
    model_.Error("Recording failed: " + sink.status().message(), sink.status().code());
    return;
  }
  sink_ = std::move(*sink);
  record_status_ = Status::Ok();
  plan_ = VideoPlan::Make(model_.frame_count(), turntable, fps, model_.turntable_seconds, model_.camera.yaw(),
                          video ? options_.min_seconds : 0);
  record_index_ = 0;
  model_.playback.playing = false;
  // A clip shows the views and their caption only: no menu, sidebar, tooltips or hover.
  if (video) {
    saved_present_ = model_.present;
    saved_tooltips_ = model_.view.tooltips;
    saved_worst_ = model_.view.show_worst;
    model_.present = true;
    model_.view.tooltips = false;
    model_.view.show_worst = false;  // an inspection mark, not part of a demo
  }
  chrome_free_ = video;
  model_.Info("Recording " + std::to_string(plan_.total) + " frames to " + fs::path(sink_->where()).filename().string());
}

void StudioApp::StartRecording(const std::string& dir) { StartSink(OpenPngSink(dir), false, 30, false); }

void StudioApp::StartVideo(const std::string& path, bool turntable, int fps) {
  std::string note;
  Expected<std::unique_ptr<FrameSink>> sink = OpenVideoSink(path, fps, &note);
  if (!note.empty()) model_.Info(note), std::fprintf(stderr, "edmc-studio: %s\n", note.c_str());
  StartSink(std::move(sink), turntable, fps, true);
}

// The sequence frame and camera of the next recorded frame (the plan, not the clock).
void StudioApp::PrepareRecordedFrame() {
  SeekFrame(model_.playback, plan_.FrameAt(record_index_), model_.frame_count());
  if (plan_.turntable)
    model_.camera.set_orbit(plan_.YawAt(record_index_), model_.camera.pitch(), model_.camera.distance());
}

// A against B at the same places (the A - B view, the winner table): once per frame shown.
void StudioApp::UpdateAb() {
  const bool ab = model_.comparing();
  const std::vector<Mesh>* sources = model_.sequence ? &model_.sequence->frames : nullptr;
  UpdateAbFrame(ab ? model_.result.get() : nullptr, ab ? model_.result_b.get() : nullptr, model_.frame(),
                model_.result_generation, sources, &model_.ab);
}

void StudioApp::BeforeFrame(Platform& platform) {
  for (std::string& path : platform.TakeDrops()) requests_.open = std::move(path);
  Pump();
}

uint64_t StudioApp::ShownGof() const {
  const EncodedFrame* f = model_.coded_frame();
  return f ? (model_.result_generation << 32) | f->info.gof : UINT64_MAX;
}

void StudioApp::Pump() {
  worker_.Poll();  // the ETA sees every stage, and learns from every job that ends
  if (queue_.RunAll() > 0) job_activity_ = true;
  ApplyStartupView();
  UpdateAb();
  if (model_.recent != recent_saved_) {
    recent_saved_ = model_.recent;
    if (on_recent_changed) on_recent_changed(model_.recent);
  }
  // Key nodes are numbered per GoF: a selection does not carry over to the next GoF's nodes.
  if (ShownGof() != shown_gof_) model_.selected_node = -1;
  shown_gof_ = ShownGof();
  if (!requests_.open.empty() && !worker_.busy()) {
    StartOpen(model_, worker_, requests_.open, FrameRange{});
    requests_.open.clear();
  }
  // --encode waits for the startup open, --sweep for both; if opening failed, neither runs.
  if (pending_encode_ && !worker_.busy() && queue_.pending() == 0) {
    pending_encode_ = false;
    if (model_.sequence) StartEncode(model_, worker_);
  }
  if (pending_sweep_ && !pending_encode_ && !worker_.busy() && queue_.pending() == 0) {
    pending_sweep_ = false;
    if (model_.sequence) StartRdSweep(model_, worker_);
  }
  const bool free = !pending_encode_ && !pending_sweep_ && !worker_.busy() && queue_.pending() == 0;
  if (pending_equal_rate_ && free) {
    pending_equal_rate_ = false;
    // False when there is no deformation run to match.
    (void)StartDracoPair(model_, worker_, options_.draco_rate ? DracoMatch::kRate : DracoMatch::kQuality);
  }
  if (const int qp = WantedDracoQp(); qp >= 0 && free && !pending_equal_rate_ && !worker_.busy()) {
    draco_tried_.insert(qp);
    (void)StartDracoReference(model_, worker_, qp);
  }
  if (pending_focus_ && free && !pending_equal_rate_ && !worker_.busy() && queue_.pending() == 0) {
    ApplyStartupFocus();
    shown_gof_ = ShownGof();  // the selection it made belongs to the frame it went to
  }
  // A video asked for in the window waits for the Draco reference its caption needs.
  if (deferred_video_ && !worker_.busy() && queue_.pending() == 0 && !recording()) {
    const bool turntable = deferred_video_ == 2;
    deferred_video_ = 0;
    std::string path = NewScreenshotPath(turntable ? "turntable" : "playback");
    path.replace(path.size() - 4, 4, ".mp4");
    StartVideo(path, turntable, 30);
  }
}

// Whether a key went down this frame (not text typed into a field: that changes no view).
bool StudioApp::KeyWentDown() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return false;
  for (int k = 0; k < IM_ARRAYSIZE(io.KeysDown); ++k)
    if (io.KeysDownDuration[k] == 0.0f) return true;
  return false;
}

void StudioApp::DrawUi() {
  const ImGuiIO& io = ImGui::GetIO();
  LayoutOptions lo;
  lo.sidebar = model_.sidebar;
  lo.split = SplitDecoded(model_);
  lo.split_error = SplitError(model_);
  lo.present = model_.present;
  lo.versus = model_.comparing() && !model_.present;
  lo.caption_line = LargeFont()->FontSize;
  const float menu = model_.present ? 0 : ImGui::GetFrameHeight();
  layout_ = ComputeLayout(io.DisplaySize.x, io.DisplaySize.y, menu, ImGui::GetTextLineHeight(), lo);
  for (int v = 0; v < kViewCount; ++v) {
    const Rect& r = layout_.images[size_t(v)];
    (void)scene_->SetViewSize(ViewId(v), int(r.w), int(r.h));
  }
  PanelContext c{model_, worker_, *scene_, layout_, requests_};
  HandleShortcuts(c);
  // A key's effect first in the fast, aliased set (3x quicker with llvmpipe: V and D took
  // 2.4 s under load), then anti-aliased in the frames that settle after input.
  scene_->SetInteractive((moving_ || KeyWentDown()) && !recording());
  if (!recording()) {
    AdvancePlayback(model_.playback, io.DeltaTime, model_.frame_count());
    UpdateAb();  // playback moved on: the views and the winner table show this frame's comparison
    if (model_.turntable && model_.turntable_seconds > 0)  // one turn per turntable_seconds
      model_.camera.set_orbit(model_.camera.yaw() + 6.2831853f * io.DeltaTime / model_.turntable_seconds,
                              model_.camera.pitch(), model_.camera.distance());
  }
  if (!model_.present) DrawMenuBar(c);
  if (model_.present) ImGui::PushFont(LargeFont());
  DrawViewsPanel(c);  // first: it sets the hovered node the sidebar describes
  if (model_.present) ImGui::PopFont();
  model_.caption_shown.clear();
  if (model_.present) DrawCaption(c);
  if (!layout_.timeline.empty()) DrawTimelinePanel(c);
  if (!layout_.plots[0].empty()) {
    DrawDriftPlot(c);
    DrawBitsPlot(c);
    DrawRdPanel(c);
  }
  if (!layout_.sidebar.empty()) DrawSidebar(c);  // after the views: it may float over them
  DrawFileBrowser(c);
  DrawHelpOverlay(c);
}

void StudioApp::Frame(Platform& platform) {
  BeforeFrame(platform);
  if (recording()) PrepareRecordedFrame();
  UpdateAb();  // for the frame about to be drawn: never a placeholder over the difference
  platform.NewFrame();
  // A clip never shows what the mouse hovers (it may rest on a node, a plot or a button).
  if (chrome_free_) ImGui::GetIO().MousePos = {-FLT_MAX, -FLT_MAX};
  DrawUi();
  ImGui::Render();
  UpdateAb();  // the frame may have moved on in DrawUi (a key, a click on the timeline)
  scene_->Render(model_);
  const glm::mat4 view = model_.camera.View();
  // Recording wants every frame anti-aliased, however the camera moves.
  moving_ = !recording() && (model_.playback.playing || view != last_view_);
  last_view_ = view;
  const bool capture = requests_.screenshot || recording() || (capture_pending() && capture_view_ < 0);
  render::Image shot;
  platform.Present(capture ? &shot : nullptr);
  AfterFrame(shot);
}

std::string StudioApp::NewScreenshotPath(const std::string& what) const {
  const std::string base = "edmc-studio_" + (model_.sequence ? model_.sequence->name : std::string("stream")) + "_f" +
                           std::to_string(model_.frame()) + (what.empty() ? "" : "_" + what);
  std::string path = base + ".png";
  for (int n = 2; fs::exists(path); ++n) path = base + "_" + std::to_string(n) + ".png";
  return fs::absolute(path).string();
}

void StudioApp::WriteCapture(const render::Image& shot) {
  const render::Image image = capture_view_ >= 0 ? scene_->ReadView(ViewId(capture_view_)) : shot;
  render::Status st = render::WritePng(capture_path_, image);
  capture_status_ = st ? Status::Ok() : IoError(st.error());
  if (st) model_.Info("Saved " + capture_path_);
  else model_.Error("Screenshot failed: " + st.error(), ErrorCode::kIoError);
  capture_path_.clear();
}

void StudioApp::Record(const render::Image& shot) {
  Status st = sink_->Write(shot);
  if (st.ok() && ++record_index_ < plan_.total) return;
  if (st.ok()) st = sink_->Finish();
  record_status_ = st;
  if (st.ok()) model_.Info("Recorded " + std::to_string(sink_->frames()) + " frames to " + sink_->where());
  else model_.Error("Recording failed: " + st.message(), st.code());
  sink_.reset();
  if (chrome_free_) model_.present = saved_present_, model_.view.tooltips = saved_tooltips_, model_.view.show_worst = saved_worst_;
  chrome_free_ = false;
}

void StudioApp::AfterFrame(const render::Image& shot) {
  UiRequests r = std::exchange(requests_, UiRequests{});
  requests_.open = std::move(r.open);  // opened at the next frame, when the worker is free
  if (r.cancel) worker_.Cancel();
  if (r.encode && !worker_.busy()) StartEncode(model_, worker_);
  if (r.rd_sweep && !worker_.busy()) StartRdSweep(model_, worker_);
  if (r.quit) quit_ = true;
  if (capture_pending()) WriteCapture(shot);
  if (r.screenshot) {
    RequestCapture(NewScreenshotPath(""));
    WriteCapture(shot);
  }
  if (r.view_screenshot >= 0) {
    RequestCapture(NewScreenshotPath(ViewName(ViewId(r.view_screenshot))), r.view_screenshot);
    WriteCapture(shot);
  }
  if (recording()) Record(shot);
  if (r.record && !recording()) {
    std::string dir = NewScreenshotPath("playback");
    dir.resize(dir.size() - 4);  // no ".png"
    StartRecording(dir);
  }
  if ((r.video || r.turntable_video) && !recording() && !deferred_video_)
    deferred_video_ = r.turntable_video ? 2 : 1;  // started by Pump once the caption's Draco run exists
  if (r.export_runs) ExportRuns();
  if (r.export_nodes) ExportNodes();
  if (r.draco_reference && !worker_.busy()) StartDracoReference(model_, worker_);
  if (r.equal_rate_draco && !worker_.busy()) StartDracoPair(model_, worker_, DracoMatch::kRate);
  if (r.equal_quality_draco && !worker_.busy()) StartDracoPair(model_, worker_, DracoMatch::kQuality);
  if (r.fixed_rerun && !worker_.busy()) StartFixedRerun(model_, worker_);
}

void StudioApp::ExportNodes() {
  std::string path = NewScreenshotPath("nodes");
  path.replace(path.size() - 4, 4, ".csv");
  Status st = WriteFileAtomic(path, NodesCsv(model_), /*overwrite=*/false);
  if (st.ok()) model_.Info("Saved the key nodes to " + path);
  else model_.Error("Exporting the key nodes failed: " + st.message(), st.code());
}

void StudioApp::ExportRuns() {
  std::string path = NewScreenshotPath("runs");
  path.replace(path.size() - 4, 4, ".csv");
  const std::string csv = RunsCsv(model_.runs);
  Status st = WriteFileAtomic(path, csv, /*overwrite=*/false);
  if (st.ok()) model_.Info("Saved " + std::to_string(model_.runs.runs.size()) + " runs to " + path);
  else model_.Error("Exporting the runs failed: " + st.message(), st.code());
}

}  // namespace edmc::studio
