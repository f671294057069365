// Where every panel goes, from the display size alone (Dear ImGui 1.86 has no docking): a menu
// bar, a sidebar of settings on the left, the three views side by side, the timeline under them
// and a row of plots at the bottom. Small windows drop the sidebar (Tab brings it back over the
// views) and, when short, the plots. Pure arithmetic: the same in a window, headless and tests.
#pragma once

#include <array>

namespace edmc::studio {

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
  bool Contains(float px, float py) const { return px >= x && py >= y && px < x + w && py < y + h; }
  bool empty() const { return w <= 0 || h <= 0; }
};

struct Layout {
  Rect sidebar;                // empty when hidden
  std::array<Rect, 3> views;   // each view's panel (title row + image)
  std::array<Rect, 3> images;  // the image inside each view panel, in whole pixels
  std::array<Rect, 3> footers; // under each image: legend and facts; empty on small windows
  Rect timeline;
  std::array<Rect, 3> plots;   // drift, bits per frame, rate-distortion; empty when hidden
  bool sidebar_over_views = false;  // a sidebar shown on a small window floats over the views
};

// Below these the sidebar and the plots are hidden by default.
inline constexpr float kMinWidthForSidebar = 860, kMinHeightForPlots = 420;

// `menu_height`: the menu bar's height; `line`: the font's line height (rows scale with it).
// `sidebar`: -1 automatic (by width), 0 hidden, 1 shown.
Layout ComputeLayout(float width, float height, float menu_height, float line, int sidebar = -1);

}  // namespace edmc::studio
