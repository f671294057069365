#include "app/studio/platform/input_queue.h"

#include <imgui.h>

#include <cfloat>
#include <cmath>
#include <set>

#include "app/studio/ui/keys.h"

namespace edmc::studio {

int InputQueue::Feed(ImGuiIO& io) {
  std::set<int> changed_keys, changed_buttons;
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
      if (io.KeysDown[e.code] != e.down && !changed_keys.insert(e.code).second) break;
      io.KeysDown[e.code] = e.down;
    } else if (e.type == InputEvent::kMouseButton) {
      if (e.code < 0 || e.code >= int(IM_ARRAYSIZE(io.MouseDown))) {
        events_.pop_front();
        continue;
      }
      if (io.MouseDown[e.code] != e.down && !changed_buttons.insert(e.code).second) break;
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
