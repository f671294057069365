// The headless platform with scripted input, for tests: mouse position and buttons, the wheel,
// and key presses go through the same InputQueue as the window's events. Each frame advances
// time by exactly frame_seconds (1/30 s unless a test asks for slow frames), so runs are
// reproducible.
#pragma once

#include <memory>
#include <vector>

#include "app/studio/platform/input_queue.h"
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

  // Events at the current time (after those already queued).
  void SetMousePos(float x, float y) { Push({InputEvent::kMousePos, time_, 0, false, x, y}); }
  void SetMouseButton(int button, bool down) { Push({InputEvent::kMouseButton, time_, button, down}); }
  void AddWheel(float steps) { Push({InputEvent::kWheel, time_, 0, false, 0, steps}); }
  // Down, then up: ImGui sees it down for one frame, up the next.
  void PressKey(int key) {
    Push({InputEvent::kKey, time_, key, true});
    Push({InputEvent::kKey, time_, key, false});
  }
  // Any event, with its own time (seconds on this platform's clock, time()).
  void Push(const InputEvent& e) { queue_.Push(e); }
  double time() const { return time_; }
  void set_frame_seconds(float s) { frame_seconds_ = s; }
  bool HasPendingInput() const override { return !queue_.empty(); }
  bool HadInput() const override { return had_input_; }
  static constexpr float kFrameSeconds = 1.0f / 30.0f;

 private:
  HeadlessPlatform() = default;

  std::unique_ptr<render::HeadlessContext> context_;
  int width_ = 0, height_ = 0;
  bool imgui_gl_ = false;
  InputQueue queue_;
  double time_ = 0;
  float frame_seconds_ = kFrameSeconds;
  bool had_input_ = false;
};

}  // namespace edmc::studio
