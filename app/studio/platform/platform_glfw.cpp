// The window platform: GLFW 3.3, an OpenGL 3.3 core context, imgui_impl_opengl3 and part of
// imgui_impl_glfw (both inside Debian's libimgui.a), and drag-and-drop of files and folders.
// Input does not go through imgui_impl_glfw, which writes GLFW's state into ImGui at each frame
// and so loses a tap or a double click shorter than a frame (a fifth of a second with software
// GL): our callbacks queue every event with its time (input_queue.h), and NewFrame replays them.
#include "render/gl.h"  // before GLFW, which would otherwise pull in the legacy <GL/gl.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "app/studio/platform/imgui_keymap.h"
#include "app/studio/platform/input_queue.h"
#include "app/studio/platform/platform.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

static_assert(keys::kSpace == GLFW_KEY_SPACE && keys::kLeft == GLFW_KEY_LEFT && keys::kRight == GLFW_KEY_RIGHT &&
                  keys::kHome == GLFW_KEY_HOME && keys::kEnd == GLFW_KEY_END && keys::kEscape == GLFW_KEY_ESCAPE &&
                  keys::kF1 == GLFW_KEY_F1 && keys::kEqual == GLFW_KEY_EQUAL && keys::kMinus == GLFW_KEY_MINUS &&
                  keys::kKeypadAdd == GLFW_KEY_KP_ADD && 'H' == GLFW_KEY_H,
              "ui/keys.h must follow GLFW's key numbering");

namespace {

std::string g_glfw_error;  // GLFW reports errors through a callback; keep the last for messages

class GlfwPlatform final : public Platform {
 public:
  explicit GlfwPlatform(GLFWwindow* window) : window_(window) {
    glfwSetWindowUserPointer(window_, this);
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
      auto* self = Self(w);
      for (int i = 0; i < count; ++i) self->drops_.emplace_back(paths[i]);
    });
  }
  ~GlfwPlatform() override {
    for (GLFWcursor* c : cursors_)
      if (c) glfwDestroyCursor(c);
    if (opengl_) ImGui_ImplOpenGL3_Shutdown();
    if (glfw_) ImGui_ImplGlfw_Shutdown();
    if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  render::Status InitImGui(const PlatformOptions& o) {
    ImGui::CreateContext();
    SetupStudioStyle(o.ttf_font, o.font_size);
    // The backend for the clipboard and the key map only: no callbacks (ours queue the events).
    glfw_ = ImGui_ImplGlfw_InitForOpenGL(window_, /*install_callbacks=*/false);
    if (!glfw_) return render::Error{"ImGui GLFW backend failed to initialise"};
    InstallInputCallbacks();
    cursors_[ImGuiMouseCursor_Arrow] = glfwCreateStandardCursor(GLFW_ARROW_CURSOR);
    cursors_[ImGuiMouseCursor_TextInput] = glfwCreateStandardCursor(GLFW_IBEAM_CURSOR);
    cursors_[ImGuiMouseCursor_Hand] = glfwCreateStandardCursor(GLFW_HAND_CURSOR);
    cursors_[ImGuiMouseCursor_ResizeEW] = glfwCreateStandardCursor(GLFW_HRESIZE_CURSOR);
    cursors_[ImGuiMouseCursor_ResizeNS] = glfwCreateStandardCursor(GLFW_VRESIZE_CURSOR);
    last_time_ = glfwGetTime();
    opengl_ = ImGui_ImplOpenGL3_Init("#version 330 core");
    if (!opengl_) return render::Error{"ImGui OpenGL3 backend failed to initialise"};
    return render::Status::Ok();
  }

  const char* name() const override { return "GLFW window"; }
  bool ShouldClose() override { return glfwWindowShouldClose(window_); }
  void NewFrame() override {
    glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    int w = 0, h = 0, fw = 0, fh = 0;
    glfwGetWindowSize(window_, &w, &h);
    glfwGetFramebufferSize(window_, &fw, &fh);
    io.DisplaySize = {float(w), float(h)};
    if (w > 0 && h > 0) io.DisplayFramebufferScale = {float(fw) / float(w), float(fh) / float(h)};
    const double now = glfwGetTime();
    io.DeltaTime = now > last_time_ ? float(now - last_time_) : 1.0f / 60.0f;
    last_time_ = now;
    had_input_ = queue_.Feed(io) > 0;
    if (const double t = queue_.TakeKeyDownTime(); t >= 0) key_time_ = t;
    UpdateCursor();
    ImGui::NewFrame();
  }
  void Present(render::Image* capture) override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, w, h);
    glClearColor(0.105f, 0.110f, 0.122f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (capture) *capture = ReadBack(w, h);
    glfwSwapBuffers(window_);
    // EDMC_STUDIO_KEY_LATENCY=1: from a key's event to the swap of the frame that shows it
    // (docs/studio.md, key latency).
    if (key_time_ >= 0 && log_latency_) {
      glFinish();
      std::fprintf(stderr, "edmc-studio: key to screen %.0f ms\n", 1000 * (glfwGetTime() - key_time_));
    }
    key_time_ = -1;
  }
  std::vector<std::string> TakeDrops() override { return std::exchange(drops_, {}); }
  void WaitEvents(double seconds) override {
    if (seconds < 0) glfwWaitEvents();
    else glfwWaitEventsTimeout(seconds);
  }
  void Wake() override { glfwPostEmptyEvent(); }  // thread-safe in GLFW 3.3
  bool HasPendingInput() const override { return !queue_.empty(); }
  bool HadInput() const override { return had_input_; }

 private:
  static GlfwPlatform* Self(GLFWwindow* w) { return static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(w)); }

  void InstallInputCallbacks() {
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
      if (action == GLFW_REPEAT) return;  // ImGui repeats held keys itself
      Self(w)->queue_.Push({InputEvent::kKey, glfwGetTime(), key, action == GLFW_PRESS});
    });
    glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned c) {
      Self(w)->queue_.Push({InputEvent::kChar, glfwGetTime(), int(c)});
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
      Self(w)->queue_.Push({InputEvent::kMouseButton, glfwGetTime(), button, action == GLFW_PRESS});
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
      Self(w)->queue_.Push({InputEvent::kMousePos, glfwGetTime(), 0, false, float(x), float(y)});
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double dx, double dy) {
      Self(w)->queue_.Push({InputEvent::kWheel, glfwGetTime(), 0, false, float(dx), float(dy)});
    });
    glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int entered) {
      if (!entered) Self(w)->queue_.Push({InputEvent::kMouseLeave, glfwGetTime()});
    });
  }

  // The cursor ImGui asks for (text fields get an I-beam), set only when it changes.
  void UpdateCursor() {
    const ImGuiMouseCursor want = ImGui::GetMouseCursor();
    if (want == cursor_shown_) return;
    cursor_shown_ = want;
    GLFWcursor* c = want >= 0 && want < ImGuiMouseCursor_COUNT ? cursors_[want] : nullptr;
    glfwSetCursor(window_, c ? c : cursors_[ImGuiMouseCursor_Arrow]);
  }

  static render::Image ReadBack(int w, int h) {
    render::Image img{w, h, std::vector<uint8_t>(size_t(w) * size_t(h) * 4)};
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    // GL's rows run bottom-up; PNG rows top-down.
    const size_t row = size_t(w) * 4;
    std::vector<uint8_t> tmp(row);
    for (int y = 0; y < h / 2; ++y) {
      uint8_t* a = img.rgba.data() + size_t(y) * row;
      uint8_t* b = img.rgba.data() + size_t(h - 1 - y) * row;
      std::copy(a, a + row, tmp.data());
      std::copy(b, b + row, a);
      std::copy(tmp.data(), tmp.data() + row, b);
    }
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    return img;
  }

  GLFWwindow* window_;
  bool glfw_ = false, opengl_ = false;
  std::vector<std::string> drops_;
  InputQueue queue_;
  bool had_input_ = false;
  double key_time_ = -1;  // the key press this frame handles (glfwGetTime), -1: none
  const bool log_latency_ = std::getenv("EDMC_STUDIO_KEY_LATENCY") != nullptr;
  double last_time_ = 0;
  GLFWcursor* cursors_[ImGuiMouseCursor_COUNT] = {};
  ImGuiMouseCursor cursor_shown_ = ImGuiMouseCursor_Arrow;
};

}  // namespace

render::Result<std::unique_ptr<Platform>> CreateGlfwPlatform(const PlatformOptions& o) {
  glfwSetErrorCallback([](int code, const char* what) { g_glfw_error = std::to_string(code) + ": " + what; });
  if (!glfwInit()) return render::Error{"glfwInit failed (" + (g_glfw_error.empty() ? "no display?" : g_glfw_error) + ")"};
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, "edmc studio", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    return render::Error{"cannot create a window with OpenGL 3.3 core (" + g_glfw_error + ")"};
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  auto p = std::make_unique<GlfwPlatform>(window);
  render::Status st = p->InitImGui(o);
  if (!st) return render::Error{st.error()};
  return std::unique_ptr<Platform>(std::move(p));
}

}  // namespace edmc::studio
