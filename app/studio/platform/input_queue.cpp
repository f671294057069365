#include "app/studio/platform/input_queue.h"

#include <imgui.h>

#include <cfloat>
#include <cmath>
#include <set>

#include "app/studio/ui/keys.h"

namespace edmc::studio {

namespace {

bool IsModifier(int key) {
  return key == keys::kLeftControl || key == keys::kRightControl || key == keys::kLeftShift || key == keys::kRightShift ||
         key == keys::kLeftAlt || key == keys::kRightAlt;
}

}  // namespace

int InputQueue::Feed(ImGuiIO& io) {
  std::set<int> changed_keys, changed_buttons;
  bool moved = false, pressed_key = false;
  int applied = 0;
  // ImGui decides a double click from its own clock; with the events' times known, make its
  // window all-or-nothing for this frame's press: huge if the press was a double click, zero if
  // not (so a slow frame never merges two separate clicks either).
  io.MouseDoubleClickTime = 0.0f;
  while (!events_.empty()) {
    const InputEvent& e = events_.front();
    if (e.type == InputEvent::kKey) {
      if (e.code < 0 || e.code >= int(IM_ARRAYSIZE(io.KeysDown))) {
        events_.pop_front();
        continue;
      }
      // A modifier let go in the frame a key went down waits a frame: ctrl+q typed in 1 ms
      // (ctrl up before q up) is seen as q with ctrl held, not as a bare q.
      const bool modifier_up = !e.down && IsModifier(e.code);
      if (io.KeysDown[e.code] != e.down && ((modifier_up && pressed_key) || !changed_keys.insert(e.code).second)) break;
      io.KeysDown[e.code] = e.down;
      pressed_key = pressed_key || (e.down && !IsModifier(e.code));
      if (e.down && !IsModifier(e.code)) key_down_time_ = e.time;
    } else if (e.type == InputEvent::kMouseButton) {
      if (e.code < 0 || e.code >= int(IM_ARRAYSIZE(io.MouseDown))) {
        events_.pop_front();
        continue;
      }
      // A release after moves waits a frame: a drag faster than a frame is seen moving with the
      // button down (and the camera turns), not as a click at its end.
      if (io.MouseDown[e.code] != e.down && ((moved && !e.down) || !changed_buttons.insert(e.code).second)) break;
      if (e.down && !io.MouseDown[e.code] && e.code == 0) {
        const bool near = std::hypot(io.MousePos.x - last_press_x_, io.MousePos.y - last_press_y_) <= kDoubleClickPixels;
        if (e.time - last_press_time_ <= kDoubleClickSeconds && near) {
          io.MouseDoubleClickTime = FLT_MAX;
          last_press_time_ = -1e9;  // a third click starts over
        } else {
          last_press_time_ = e.time;
        }
        last_press_x_ = io.MousePos.x, last_press_y_ = io.MousePos.y;
      }
      io.MouseDown[e.code] = e.down;
    } else if (e.type == InputEvent::kMousePos) {
      // A move after a button change waits: the press must be seen where it happened.
      if (!changed_buttons.empty()) break;
      io.MousePos = {e.x, e.y};
      moved = true;
    } else if (e.type == InputEvent::kMouseLeave) {
      if (!changed_buttons.empty()) break;
      io.MousePos = {-FLT_MAX, -FLT_MAX};
    } else if (e.type == InputEvent::kWheel) {
      io.MouseWheelH += e.x;
      io.MouseWheel += e.y;
    } else if (e.type == InputEvent::kChar) {
      io.AddInputCharacter(unsigned(e.code));
    }
    events_.pop_front();
    ++applied;
  }
  io.KeyCtrl = io.KeysDown[keys::kLeftControl] || io.KeysDown[keys::kRightControl];
  io.KeyShift = io.KeysDown[keys::kLeftShift] || io.KeysDown[keys::kRightShift];
  io.KeyAlt = io.KeysDown[keys::kLeftAlt] || io.KeysDown[keys::kRightAlt];
  return applied;
}

}  // namespace edmc::studio
