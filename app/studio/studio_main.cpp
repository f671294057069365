#include "app/studio/studio_main.h"

#include <chrono>
#include <cstdio>
#include <new>
#include <thread>

#include <imgui.h>

#include <algorithm>

#include "app/common/exit_codes.h"
#include "app/studio/frame_queries.h"
#include "app/studio/recent.h"
#include "app/studio/report.h"
#include "codec/core/file_util.h"

namespace edmc::studio {

namespace {

int Fail(const Status& s) { return cli::Fail(s, "edmc-studio"); }

// What the command line asked for once opening (and --encode) finished.
struct StartupActions {
  bool started = false;
  int warmup = 2;        // frames before a screenshot: the first frames lay out tooltips, popups
  bool capture_requested = false;
  int frames_after = 0;  // frames drawn since startup finished (--quit-after)
  bool report_written = false;
};

bool Finished(StudioApp& app, const StudioOptions& o, StartupActions& s, bool headless, int* exit_code) {
  if (!s.started) {
    if (!app.idle()) return false;
    s.started = true;
    if (headless && !app.first_error().ok()) {
      *exit_code = cli::ExitCodeFor(app.first_error());
      return true;
    }
    if (!o.nodes_csv.empty()) {
      const Status st = WriteFileAtomic(o.nodes_csv, NodesCsv(app.model()), /*overwrite=*/true);
      if (!st.ok()) {
        std::fprintf(stderr, "edmc-studio: %s\n", st.message().c_str());
        *exit_code = cli::kExitCannotWrite;
        return true;
      }
    }
    if (!o.record_dir.empty()) app.StartRecording(o.record_dir);
    if (!o.video.empty()) app.StartVideo(o.video, o.turntable, o.fps);
    return false;
  }
  ++s.frames_after;
  if (app.recording()) return false;
  if ((!o.record_dir.empty() || !o.video.empty()) && !app.record_status().ok()) {
    *exit_code = cli::ExitCodeFor(app.record_status());
    return true;
  }
  if (!o.screenshot.empty() && !s.capture_requested && s.frames_after >= s.warmup) {
    app.RequestCapture(o.screenshot, o.view_only);
    s.capture_requested = true;
    return false;
  }
  if (app.capture_pending()) return false;
  if (s.capture_requested && !app.capture_status().ok()) {
    *exit_code = cli::kExitCannotWrite;
    return true;
  }
  const bool shot_done = o.screenshot.empty() || s.capture_requested;
  if (shot_done && !o.report.empty() && !s.report_written) {
    // What the picture just written shows, from the Model it was drawn from.
    s.report_written = true;
    const Status st = WriteFileAtomic(o.report, StudioReportJson(app.model()), /*overwrite=*/true);
    if (!st.ok()) {
      std::fprintf(stderr, "edmc-studio: %s\n", st.message().c_str());
      *exit_code = cli::kExitCannotWrite;
      return true;
    }
  }
  if (headless && shot_done) return true;  // headless runs exist for their outputs
  if (o.quit_after >= 0 && s.frames_after >= o.quit_after && shot_done) return true;
  return false;
}

// How long a window may sleep before the next frame (< 0: until an event; 0: draw at once).
// Software GL makes every frame cost ~20-60 ms of CPU, which the worker needs: draw only when
// something changes. Input wakes the wait at once, and so does a posted result (Wake).
double SleepBeforeNextFrame(StudioApp& app, Platform& platform, int* settle_frames,
                            std::chrono::steady_clock::time_point frame_start) {
  const Model& m = app.model();
  if (platform.HasPendingInput() || app.recording() || m.turntable) return 0;
  if (platform.HadInput()) *settle_frames = 3;  // hover, popups and the MSAA redraw follow input
  if (app.TakeJobActivity()) *settle_frames = std::max(*settle_frames, 3);  // a result: tables settle too
  if (*settle_frames > 0) return --*settle_frames, 0.0;
  if (m.playback.playing) {  // the next frame is due one playback period after this one began
    const double period = 1.0 / std::max(1e-3, double(m.playback.fps) * m.playback.speed);
    const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - frame_start).count();
    return std::max(0.0, period - spent);
  }
  if (!app.idle()) return 0.1;  // a job: its progress and ETA at 10 Hz
  if (ImGui::GetIO().WantTextInput) return 0.5;  // the text cursor blinks
  return -1;
}

}  // namespace

int RunStudio(StudioApp& app, Platform& platform, const StudioOptions& options, bool headless) {
  StartupActions startup;
  int exit_code = cli::kExitOk;
  int settle_frames = 3;
  if (!headless) app.SetWake([&platform] { platform.Wake(); });
  while (!platform.ShouldClose() && !app.quit_requested()) {
    if (headless && !app.idle()) {
      app.Pump();  // nobody watches: let the worker have the CPU
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    const auto frame_start = std::chrono::steady_clock::now();
    app.Frame(platform);
    if (Finished(app, options, startup, headless, &exit_code)) break;
    // A scripted window (--screenshot, --quit-after: tests) counts frames: never sleep in it.
    if (headless || options.quit_after >= 0 || !options.screenshot.empty()) continue;
    if (const double wait = SleepBeforeNextFrame(app, platform, &settle_frames, frame_start); wait != 0)
      platform.WaitEvents(wait);
  }
  if (!headless) app.SetWake({});
  return exit_code;
}

int StudioMain(int argc, char** argv) {
  Expected<StudioOptions> parsed = ParseStudioOptions(argc - 1, argv + 1);
  if (!parsed.ok()) return Fail(parsed.status());
  StudioOptions options = *parsed;
  if (options.help) {
    std::fputs(StudioHelpText().c_str(), stdout);
    return cli::kExitOk;
  }
  try {
    PlatformOptions po{options.width, options.height};
    std::unique_ptr<Platform> platform;
    bool headless = options.headless;
    if (!headless) {
      auto window = CreateGlfwPlatform(po);
      if (window) platform = std::move(*window);
      else std::fprintf(stderr, "edmc-studio: no window (%s); running headless\n", window.error().c_str());
      headless = !platform;
      if (headless && options.screenshot.empty() && options.record_dir.empty()) {
        options.screenshot = "edmc-studio.png";
        std::fprintf(stderr, "edmc-studio: writing the UI to %s (see --headless in --help)\n", options.screenshot.c_str());
      }
    }
    if (headless) {
      auto offscreen = CreateHeadlessPlatform(po);
      if (!offscreen) return Fail(InternalError("no headless GL either: " + offscreen.error()));
      platform = std::move(*offscreen);
    }
    Expected<std::unique_ptr<StudioApp>> app = StudioApp::Create(options);
    if (!app.ok()) return Fail(app.status());
    if (!headless) {  // a window remembers what the user opened; headless runs leave it alone
      const std::string dir = RecentConfigDir();
      (*app)->model().recent = LoadRecent(dir);
      (*app)->on_recent_changed = [dir](const std::vector<std::string>& r) { (void)SaveRecent(dir, r); };
    }
    const int code = RunStudio(**app, *platform, options, headless);
    if (code != cli::kExitOk && !(*app)->first_error().ok()) std::fprintf(stderr, "edmc-studio: giving up\n");
    app->reset();  // GL objects go while the platform's context is still alive
    return code;
  } catch (const std::bad_alloc&) {
    std::fputs("edmc-studio: error: out of memory\n", stderr);
    return cli::kExitInternal;
  }
}

}  // namespace edmc::studio
