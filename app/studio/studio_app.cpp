#include "app/studio/studio_app.h"

#include <imgui.h>

#include <filesystem>

#include "app/studio/controller.h"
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
  pending_encode_ = options.encode;
  pending_sweep_ = options.sweep;
  pending_draco_ = options.present;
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
  return !worker_.busy() && queue_.pending() == 0 && !pending_encode_ && !pending_sweep_ && !pending_draco_;
}

void StudioApp::RequestCapture(const std::string& path, int view) {
  capture_path_ = path;
  capture_view_ = view;
  capture_status_ = Status::Ok();
}

void StudioApp::StartSink(Expected<std::unique_ptr<FrameSink>> sink, bool turntable, int fps) {
  if (!sink.ok()) {
    record_status_ = sink.status();
    model_.Error("Recording failed: " + sink.status().message(), sink.status().code());
    return;
  }
  sink_ = std::move(*sink);
  record_status_ = Status::Ok();
  plan_ = VideoPlan::Make(model_.frame_count(), turntable, fps, model_.turntable_seconds, model_.camera.yaw());
  record_index_ = 0;
  model_.playback.playing = false;
  model_.Info("Recording " + std::to_string(plan_.total) + " frames to " + sink_->where());
}

void StudioApp::StartRecording(const std::string& dir) { StartSink(OpenPngSink(dir), false, 30); }

void StudioApp::StartVideo(const std::string& path, bool turntable, int fps) {
  std::string note;
  Expected<std::unique_ptr<FrameSink>> sink = OpenVideoSink(path, fps, &note);
  if (!note.empty()) model_.Info(note), std::fprintf(stderr, "edmc-studio: %s\n", note.c_str());
  StartSink(std::move(sink), turntable, fps);
}

// The sequence frame and camera of the next recorded frame (the plan, not the clock).
void StudioApp::PrepareRecordedFrame() {
  SeekFrame(model_.playback, plan_.FrameAt(record_index_), model_.frame_count());
  if (plan_.turntable)
    model_.camera.set_orbit(plan_.YawAt(record_index_), model_.camera.pitch(), model_.camera.distance());
}

void StudioApp::BeforeFrame(Platform& platform) {
  for (std::string& path : platform.TakeDrops()) requests_.open = std::move(path);
  Pump();
}

void StudioApp::Pump() {
  queue_.RunAll();
  ApplyStartupView();
  if (model_.recent != recent_saved_) {
    recent_saved_ = model_.recent;
    if (on_recent_changed) on_recent_changed(model_.recent);
  }
  // Key nodes are numbered per GoF: a selection does not carry over to the next GoF's nodes.
  const EncodedFrame* f = model_.coded_frame();
  const uint64_t gof = f ? (model_.result_generation << 32) | f->info.gof : UINT64_MAX;
  if (gof != shown_gof_) model_.selected_node = -1;
  shown_gof_ = gof;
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
  if (pending_draco_ && !pending_encode_ && !pending_sweep_ && !worker_.busy() && queue_.pending() == 0) {
    pending_draco_ = false;
    (void)StartDracoReference(model_, worker_);  // false (nothing to do) when it exists or nothing is open
  }
}

void StudioApp::DrawUi() {
  const ImGuiIO& io = ImGui::GetIO();
  LayoutOptions lo;
  lo.sidebar = model_.sidebar;
  lo.split = model_.comparing() && !model_.compare.flip;
  lo.present = model_.present;
  lo.caption_line = LargeFont()->FontSize;
  const float menu = model_.present ? 0 : ImGui::GetFrameHeight();
  layout_ = ComputeLayout(io.DisplaySize.x, io.DisplaySize.y, menu, ImGui::GetTextLineHeight(), lo);
  for (int v = 0; v < kViewCount; ++v) {
    const Rect& r = layout_.images[size_t(v)];
    (void)scene_->SetViewSize(ViewId(v), int(r.w), int(r.h));
  }
  scene_->SetInteractive(moving_ && !recording());
  PanelContext c{model_, worker_, *scene_, layout_, requests_};
  HandleShortcuts(c);
  if (!recording()) {
    AdvancePlayback(model_.playback, io.DeltaTime, model_.frame_count());
    if (model_.turntable && model_.turntable_seconds > 0)  // one turn per turntable_seconds
      model_.camera.set_orbit(model_.camera.yaw() + 6.2831853f * io.DeltaTime / model_.turntable_seconds,
                              model_.camera.pitch(), model_.camera.distance());
  }
  if (!model_.present) DrawMenuBar(c);
  if (model_.present) ImGui::PushFont(LargeFont());
  DrawViewsPanel(c);  // first: it sets the hovered node the sidebar describes
  if (model_.present) ImGui::PopFont();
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
  platform.NewFrame();
  DrawUi();
  ImGui::Render();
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
  if ((r.video || r.turntable_video) && !recording()) {
    std::string path = NewScreenshotPath(r.turntable_video ? "turntable" : "playback");
    path.replace(path.size() - 4, 4, ".mp4");
    StartVideo(path, r.turntable_video, 30);
  }
  if (r.export_runs) ExportRuns();
  if (r.export_nodes) ExportNodes();
  if (r.draco_reference && !worker_.busy()) StartDracoReference(model_, worker_);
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
