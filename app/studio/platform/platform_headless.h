// The headless platform with scripted input, for tests: mouse position and buttons, the wheel,
// and key presses reach ImGui at the next NewFrame. Each frame advances time by exactly 1/30 s,
// so runs are reproducible.
#pragma once

#include <memory>
#include <vector>

#include "app/studio/platform/platform.h"
#include "render/headless.h"

namespace edmc::studio {

class HeadlessPlatform final : public Platform {
 public:
  static render::Result<std::unique_ptr<HeadlessPlatform>> Create(const PlatformOptions& options);
  ~HeadlessPlatform() override;

  const char* name() const override { return "headless (EGL)"; }
  bool ShouldClose() override { return false; }
  void NewFrame() override;
  void Present(render::Image* capture) override;

  void SetMousePos(float x, float y) { mouse_x_ = x, mouse_y_ = y; }
  void SetMouseButton(int button, bool down) { buttons_[button & 3] = down; }
  void AddWheel(float steps) { wheel_ += steps; }
  // Down for one frame, up the next.
  void PressKey(int key) { pressed_.push_back(key); }
  static constexpr float kFrameSeconds = 1.0f / 30.0f;

 private:
  HeadlessPlatform() = default;

  std::unique_ptr<render::HeadlessContext> context_;
  int width_ = 0, height_ = 0;
  bool imgui_gl_ = false;
  float mouse_x_ = -1e6f, mouse_y_ = -1e6f, wheel_ = 0;
  bool buttons_[4] = {};
  std::vector<int> pressed_, released_;
};

}  // namespace edmc::studio
