// A GL 3.3+ core context without a display, for tests, screenshots and the studio's headless mode.
// There is no default framebuffer; the context comes with a "screen" Framebuffer of the asked size
// that stands in for one (bind it, draw the UI, ReadImage() for a screenshot).
//
// Why EGL surfaceless is the default (and, for now, the only) backend: the studio's headless mode
// also runs Dear ImGui's OpenGL3 backend, whose loader resolves GL through libGL; under OSMesa
// those pointers do not reach OSMesa (glGetString returns NULL), under EGL they do. render/ itself
// calls GL through glvnd's libOpenGL, which dispatches to GLX and EGL contexts but not OSMesa's.
// An OSMesa backend would need its own function loading; it can be added behind this interface.
#pragma once

#include <memory>
#include <string>

#include "render/framebuffer.h"
#include "render/result.h"

namespace edmc::render {

class HeadlessContext {
 public:
  enum class Backend { kEglSurfaceless };

  // Creates a context, makes it current on the calling thread and allocates the width x height
  // screen. The EGL display is Mesa's surfaceless platform, or else the first EGL device
  // (EGL_EXT_platform_device, e.g. a GPU driver without Mesa). Fails with the EGL step and error
  // code, or the framebuffer's error for a bad size.
  static Result<std::unique_ptr<HeadlessContext>> Create(int width, int height,
                                                         Backend backend = Backend::kEglSurfaceless);

  // Whether an EGL display can be initialised at all on this machine; tests skip when it cannot.
  static bool DisplayAvailable();

  virtual ~HeadlessContext() = default;
  // Makes the context current on the calling thread (a context is current on one thread at a time).
  virtual Status MakeCurrent() = 0;
  // "<GL_VERSION> | <GL_RENDERER>", e.g. "4.5 (Core Profile) Mesa 22.3.6 | llvmpipe (...)".
  virtual std::string Description() const = 0;
  // The stand-in for a window's default framebuffer (single-sampled, colour + depth).
  virtual Framebuffer& screen() = 0;
};

}  // namespace edmc::render
