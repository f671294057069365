// Where frames come from and go to: a GLFW window (platform_glfw.cpp) or an offscreen EGL context
// (platform_headless.cpp). Each owns its GL context, the ImGui context and ImGui's backends, so
// the app's frame loop is the same code in both. Main thread only.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/image_io.h"
#include "render/result.h"

namespace edmc::studio {

class Platform {
 public:
  virtual ~Platform() = default;
  virtual const char* name() const = 0;
  // The user closed the window.
  virtual bool ShouldClose() = 0;
  // Polls input and starts an ImGui frame (backend NewFrame, then ImGui::NewFrame).
  virtual void NewFrame() = 0;
  // Renders ImGui's draw data to the screen and shows it. With `capture`, the picture is also
  // read back (before the swap, so it is exactly what is shown).
  virtual void Present(render::Image* capture) = 0;
  // Paths dropped onto the window since the last call.
  virtual std::vector<std::string> TakeDrops() { return {}; }
  // Sleeps until an input event or `seconds` (< 0: until an event), so a window with nothing to
  // animate does not redraw with software GL; headless returns at once.
  virtual void WaitEvents(double seconds) { (void)seconds; }
  // Wakes a WaitEvents from any thread (the worker posting a result).
  virtual void Wake() {}
  // Input events not yet given to ImGui (a tap waits a frame for its release): draw on.
  virtual bool HasPendingInput() const { return false; }
  // The last NewFrame gave ImGui input: draw a couple more frames for it to settle (hover,
  // popups opening) before sleeping.
  virtual bool HadInput() const { return false; }
};

struct PlatformOptions {
  int width = 1600, height = 900;
  bool ttf_font = true;     // the UI TrueType font (false: ImGui's built-in font, for goldens)
  float font_size = 15.0f;
};

// A window with a GL 3.3 core context. Fails (with GLFW's reason) without a display.
render::Result<std::unique_ptr<Platform>> CreateGlfwPlatform(const PlatformOptions& options);
// An offscreen EGL surfaceless context of width x height (headless.h). Fails without EGL.
render::Result<std::unique_ptr<Platform>> CreateHeadlessPlatform(const PlatformOptions& options);

}  // namespace edmc::studio
