#include "app/studio/studio_app.h"

#include <imgui.h>

#include <filesystem>

#include "app/studio/controller.h"
#include "render/image_io.h"

namespace edmc::studio {

namespace fs = std::filesystem;

Expected<std::unique_ptr<StudioApp>> StudioApp::Create(const StudioOptions& options) {
  std::unique_ptr<StudioApp> app(new StudioApp(options));
  auto scene = Scene::Create();
  if (!scene) return InternalError("cannot set up the renderer: " + scene.error());
  app->scene_ = std::move(*scene);
  if (!options.input.empty()) (void)StartOpen(app->model_, app->worker_, options.input, options.range, options.source);
  return app;
}

StudioApp::StudioApp(const StudioOptions& options) : options_(options) {
  model_.settings = options.settings;
  model_.playback.frame = options.frame;  // clamped once the sequence is open
  pending_encode_ = options.encode;
  pending_sweep_ = options.sweep;
}

StudioApp::~StudioApp() {
  worker_.Cancel();
  worker_.Wait();
}

bool StudioApp::idle() const {
  return !worker_.busy() && queue_.pending() == 0 && !pending_encode_ && !pending_sweep_;
}

void StudioApp::RequestCapture(const std::string& path, int view) {
  capture_path_ = path;
  capture_view_ = view;
  capture_status_ = Status::Ok();
}

void StudioApp::StartRecording(const std::string& dir) {
  record_dir_ = dir;
  record_index_ = 0;
  model_.playback.playing = false;
  SeekFrame(model_.playback, 0, model_.frame_count());
}

void StudioApp::BeforeFrame(Platform& platform) {
  for (std::string& path : platform.TakeDrops()) requests_.open = std::move(path);
  Pump();
}

void StudioApp::Pump() {
  queue_.RunAll();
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
}

void StudioApp::DrawUi() {
  const ImGuiIO& io = ImGui::GetIO();
  layout_ = ComputeLayout(io.DisplaySize.x, io.DisplaySize.y, ImGui::GetFrameHeight(), ImGui::GetTextLineHeight(),
                          model_.sidebar);
  for (int v = 0; v < kViewCount; ++v) {
    const Rect& r = layout_.images[size_t(v)];
    (void)scene_->SetViewSize(ViewId(v), int(r.w), int(r.h));
  }
  scene_->SetInteractive(moving_);
  PanelContext c{model_, worker_, *scene_, layout_, requests_};
  HandleShortcuts(c);
  if (!recording()) AdvancePlayback(model_.playback, io.DeltaTime, model_.frame_count());
  DrawMenuBar(c);
  DrawViewsPanel(c);  // first: it sets the hovered node the sidebar describes
  DrawTimelinePanel(c);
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
  platform.NewFrame();
  DrawUi();
  ImGui::Render();
  scene_->Render(model_);
  const glm::mat4 view = model_.camera.View();
  moving_ = model_.playback.playing || view != last_view_;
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
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", record_index_);
  std::error_code ec;
  fs::create_directories(record_dir_, ec);
  render::Status st = render::WritePng((fs::path(record_dir_) / name).string(), shot);
  const int n = model_.frame_count();
  if (!st) {
    model_.Error("Recording failed: " + st.error(), ErrorCode::kIoError);
  } else if (model_.frame() + 1 < n) {
    ++record_index_;
    SeekFrame(model_.playback, model_.frame() + 1, n);
    return;
  } else {
    model_.Info("Recorded " + std::to_string(record_index_ + 1) + " frames into " + record_dir_);
  }
  record_dir_.clear();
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
}

}  // namespace edmc::studio
