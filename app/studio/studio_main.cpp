#include "app/studio/studio_main.h"

#include <chrono>
#include <cstdio>
#include <new>
#include <thread>

#include "app/common/exit_codes.h"

namespace edmc::studio {

namespace {

int Fail(const Status& s) { return cli::Fail(s, "edmc-studio"); }

// What the command line asked for once opening (and --encode) finished.
struct StartupActions {
  bool started = false;
  int warmup = 2;        // frames before a screenshot: the first frames lay out tooltips, popups
  bool capture_requested = false;
  int frames_after = 0;  // frames drawn since startup finished (--quit-after)
};

bool Finished(StudioApp& app, const StudioOptions& o, StartupActions& s, bool headless, int* exit_code) {
  if (!s.started) {
    if (!app.idle()) return false;
    s.started = true;
    if (headless && !app.first_error().ok()) {
      *exit_code = cli::ExitCodeFor(app.first_error());
      return true;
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
  if (headless && shot_done) return true;  // headless runs exist for their outputs
  if (o.quit_after >= 0 && s.frames_after >= o.quit_after && shot_done) return true;
  return false;
}

}  // namespace

int RunStudio(StudioApp& app, Platform& platform, const StudioOptions& options, bool headless) {
  StartupActions startup;
  int exit_code = cli::kExitOk;
  while (!platform.ShouldClose() && !app.quit_requested()) {
    if (headless && !app.idle()) {
      app.Pump();  // nobody watches: let the worker have the CPU
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    app.Frame(platform);
    if (Finished(app, options, startup, headless, &exit_code)) break;
    // Software GL: a window with nothing to animate waits for input (which wakes it at once)
    // instead of redrawing at full speed, leaving the CPU to the worker.
    const bool animating = app.model().playback.playing || app.recording();
    if (!headless && !animating) platform.WaitEvents(app.idle() ? 0.1 : 0.05);
  }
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
