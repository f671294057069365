#include "app/studio/platform/platform_headless.h"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include "app/studio/platform/imgui_keymap.h"
#include "app/studio/ui/theme.h"
#include "render/gl.h"

namespace edmc::studio {

render::Result<std::unique_ptr<HeadlessPlatform>> HeadlessPlatform::Create(const PlatformOptions& o) {
  auto context = render::HeadlessContext::Create(o.width, o.height);
  if (!context) return render::Error{"headless GL: " + context.error()};
  std::unique_ptr<HeadlessPlatform> p(new HeadlessPlatform());
  p->context_ = std::move(*context);
  p->width_ = o.width;
  p->height_ = o.height;
  ImGui::CreateContext();
  SetupStudioStyle(o.ttf_font, o.font_size);
  MapImGuiKeys(ImGui::GetIO());
  // ImGui's loader resolves GL through libGL, which reaches an EGL context (platform-facts.md).
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) return render::Error{"ImGui OpenGL3 backend failed to initialise"};
  p->imgui_gl_ = true;
  return p;
}

HeadlessPlatform::~HeadlessPlatform() {
  if (context_) (void)context_->MakeCurrent();
  if (imgui_gl_) ImGui_ImplOpenGL3_Shutdown();
  if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
}

void HeadlessPlatform::NewFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = {float(width_), float(height_)};
  io.DisplayFramebufferScale = {1, 1};
  io.DeltaTime = frame_seconds_;
  time_ += frame_seconds_;
  had_input_ = queue_.Feed(io) > 0;
  ImGui::NewFrame();
}

void HeadlessPlatform::Present(render::Image* capture) {
  render::Framebuffer& screen = context_->screen();
  screen.Bind();
  screen.Clear({0.105f, 0.110f, 0.122f, 1.0f});
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (capture) *capture = screen.ReadImage();
}

render::Result<std::unique_ptr<Platform>> CreateHeadlessPlatform(const PlatformOptions& options) {
  auto p = HeadlessPlatform::Create(options);
  if (!p) return render::Error{p.error()};
  return std::unique_ptr<Platform>(std::move(*p));
}

}  // namespace edmc::studio
