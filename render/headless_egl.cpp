// EGL surfaceless backend of HeadlessContext (see headless.h for why EGL is the default).
// Display: EGL_MESA_platform_surfaceless via eglGetPlatformDisplayEXT, else EGL_EXT_platform_device.
// Context: desktop OpenGL (eglBindAPI(EGL_OPENGL_API)), 3.3 core, no surface (EGL_KHR_surfaceless_context).
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <mutex>
#include <utility>

#include "render/gl.h"
#include "render/headless.h"

namespace edmc::render {
namespace {

std::string Hex(EGLint code) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(code));
  return buf;
}

Error EglError(const std::string& step) { return Error{"EGL: " + step + " failed (error " + Hex(eglGetError()) + ")"}; }

bool HasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p != nullptr; p = std::strstr(p + 1, name))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// eglTerminate ends the display for every context on it, so displays are counted: the last
// context to go terminates it.
std::mutex g_display_mutex;
int g_display_users = 0;

EGLDisplay SurfacelessDisplay(const char* client_ext) {
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_display == nullptr) return EGL_NO_DISPLAY;
  if (HasExtension(client_ext, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay d = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY) return d;
  }
  if (HasExtension(client_ext, "EGL_EXT_platform_device")) {
    auto query = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT device;
    EGLint n = 0;
    if (query != nullptr && query(1, &device, &n) && n > 0) return get_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
  }
  return EGL_NO_DISPLAY;
}

// Gets and initialises the display; balanced by ReleaseDisplay.
Result<EGLDisplay> AcquireDisplay() {
  std::lock_guard<std::mutex> lock(g_display_mutex);
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client_ext == nullptr) return Error{"EGL: no client extensions (EGL 1.5 or EGL_EXT_client_extensions needed)"};
  EGLDisplay display = SurfacelessDisplay(client_ext);
  if (display == EGL_NO_DISPLAY)
    return Error{"EGL: neither EGL_MESA_platform_surfaceless nor EGL_EXT_platform_device gave a display"};
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return EglError("eglInitialize");
  ++g_display_users;
  return display;
}

void ReleaseDisplay(EGLDisplay display) {
  std::lock_guard<std::mutex> lock(g_display_mutex);
  if (--g_display_users == 0) eglTerminate(display);
}

// What is current on the calling thread, to give it back after a temporary switch.
struct CurrentBinding {
  EGLDisplay display = eglGetCurrentDisplay();
  EGLSurface draw = eglGetCurrentSurface(EGL_DRAW);
  EGLSurface read = eglGetCurrentSurface(EGL_READ);
  EGLContext context = eglGetCurrentContext();

  // Restores the captured context, or releases the thread if there was none.
  void Restore(EGLDisplay fallback_display) const {
    if (context != EGL_NO_CONTEXT)
      eglMakeCurrent(display, draw, read, context);
    else
      eglMakeCurrent(fallback_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
};

class EglContext final : public HeadlessContext {
 public:
  EglContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
  ~EglContext() override {
    // The screen's GL objects belong to this context: free them while it is current, then give
    // the thread back whatever other context it had.
    CurrentBinding previous;
    if (previous.context == context_) previous = CurrentBinding{EGL_NO_DISPLAY, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT};
    (void)MakeCurrent();
    screen_ = Framebuffer();
    previous.Restore(display_);
    eglDestroyContext(display_, context_);
    ReleaseDisplay(display_);
  }

  Status MakeCurrent() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) return EglError("eglMakeCurrent");
    return Status::Ok();
  }

  std::string Description() const override {
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string(version ? version : "?") + " | " + (renderer ? renderer : "?");
  }

  Framebuffer& screen() override { return screen_; }
  Status AllocateScreen(int width, int height) {
    Result<Framebuffer> fb = Framebuffer::Create(width, height);
    if (!fb) return Error{"headless screen: " + fb.error()};
    screen_ = std::move(*fb);
    return Status::Ok();
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
  Framebuffer screen_;
};

// A config is only needed where EGL_KHR_no_config_context is missing; any GL-capable one will do
// since nothing is drawn to an EGL surface.
Result<EGLConfig> ChooseConfig(EGLDisplay display) {
  if (HasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context")) return EGLConfig(EGL_NO_CONFIG_KHR);
  const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n = 0;
  if (!eglChooseConfig(display, attribs, &config, 1, &n) || n < 1) return EglError("eglChooseConfig (desktop OpenGL)");
  return config;
}

Result<std::unique_ptr<HeadlessContext>> CreateEgl(int width, int height) {
  const CurrentBinding previous;  // a failed Create leaves the caller's context current
  Result<EGLDisplay> display = AcquireDisplay();
  if (!display) return Error{display.error()};
  auto fail = [&](Error e) {
    ReleaseDisplay(*display);
    return e;
  };
  if (!HasExtension(eglQueryString(*display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
    return fail(Error{"EGL: the display lacks EGL_KHR_surfaceless_context"});
  if (!eglBindAPI(EGL_OPENGL_API)) return fail(EglError("eglBindAPI(EGL_OPENGL_API)"));
  Result<EGLConfig> config = ChooseConfig(*display);
  if (!config) return fail(Error{config.error()});
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(*display, *config, EGL_NO_CONTEXT, attribs);
  if (context == EGL_NO_CONTEXT) return fail(EglError("eglCreateContext (OpenGL 3.3 core)"));
  auto result = std::make_unique<EglContext>(*display, context);  // owns the display reference now
  Status st = result->MakeCurrent();
  if (st) st = result->AllocateScreen(width, height);
  if (!st) {
    result.reset();
    previous.Restore(*display);
    return Error{st.error()};
  }
  return std::unique_ptr<HeadlessContext>(std::move(result));
}

}  // namespace

Result<std::unique_ptr<HeadlessContext>> HeadlessContext::Create(int width, int height, Backend backend) {
  switch (backend) {
    case Backend::kEglSurfaceless: return CreateEgl(width, height);
  }
  return Error{"HeadlessContext: unknown backend"};
}

bool HeadlessContext::DisplayAvailable() {
  Result<EGLDisplay> display = AcquireDisplay();
  if (!display) return false;
  ReleaseDisplay(*display);
  return true;
}

}  // namespace edmc::render
