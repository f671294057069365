// Input events in the order they happened, with their times, fed to Dear ImGui one state
// change per key or button per frame. ImGui 1.86 reads input as state (is the key down now?),
// so at software-GL frame rates (5 frames/s) a tap that goes down and up between two frames
// would never be seen, and a double click whose clicks land in different frames would be timed
// by frames, not by the clicks. The platforms push events here (GLFW callbacks, or a test's
// script) and Feed() replays them: a press and its release reach ImGui in consecutive frames,
// and a double click is recognised from the event times (imgui 1.87's input queue, by hand).
#pragma once

#include <cstddef>
#include <deque>
#include <utility>

struct ImGuiIO;

namespace edmc::studio {

struct InputEvent {
  enum Type { kKey, kMouseButton, kMousePos, kWheel, kChar, kMouseLeave } type = kKey;
  double time = 0;      // seconds, any origin (GLFW's clock)
  int code = 0;         // key (keys.h numbering), button (0 left, 1 right, 2 middle) or character
  bool down = false;    // kKey, kMouseButton
  float x = 0, y = 0;   // kMousePos (pixels); kWheel (x horizontal, y vertical steps)
};

class InputQueue {
 public:
  // Two presses of the left button closer than this in time (and 6 px in space) are a double
  // click: ImGui's own defaults, measured between the events instead of between frames.
  static constexpr double kDoubleClickSeconds = 0.30;
  static constexpr float kDoubleClickPixels = 6.0f;

  void Push(const InputEvent& e) { events_.push_back(e); }
  bool empty() const { return events_.empty(); }
  size_t size() const { return events_.size(); }

  // Applies events to `io` up to the first one that would change a key or button already
  // changed in this frame, a mouse move after a button change, a button release after a move, or a modifier
  // release after a key press
  // (that one and the rest wait for the next frame: a fast drag is seen as a drag). Sets the modifier
  // flags from the keys held, and MouseDoubleClickTime so that ImGui reports a double click
  // exactly when the two presses were close in time. Call before ImGui::NewFrame. Returns how
  // many events were applied.
  int Feed(ImGuiIO& io);
  // The time of the last key press (not a modifier) Feed applied since the last call, -1 if
  // none: the start of a key's latency (EDMC_STUDIO_KEY_LATENCY).
  double TakeKeyDownTime() { return std::exchange(key_down_time_, -1.0); }

 private:
  double key_down_time_ = -1;
  std::deque<InputEvent> events_;
  double last_press_time_ = -1e9;  // left button
  float last_press_x_ = 0, last_press_y_ = 0;
};

}  // namespace edmc::studio
