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

// The images, by ViewId: source, decoded, error, and (comparing side by side) decoded B and
// error B, which then take the right half of the decoded and error columns.
inline constexpr int kImageCount = 5;

struct Layout {
  Rect sidebar;                // empty when hidden
  std::array<Rect, 3> views;   // each view column's panel (title row + image(s))
  std::array<Rect, kImageCount> images;  // the images in whole pixels; [3], [4] empty unless split
  std::array<Rect, 3> footers; // under each column: legend and facts; empty on small windows
  Rect timeline;               // empty in the presentation layout
  std::array<Rect, 3> plots;   // drift, bits per frame, rate-distortion; empty when hidden
  Rect caption;                // the presentation layout's caption; empty otherwise
  Rect versus;                 // comparing: the winner table, under the source image; else empty
  bool sidebar_over_views = false;  // a sidebar shown on a small window floats over the views
  bool split = false;          // the decoded column shows A | B
  bool split_error = false;    // the error column shows two images (A | B, or both directions)
};

struct LayoutOptions {
  int sidebar = -1;       // -1 automatic (by width), 0 hidden, 1 shown
  bool split = false;     // comparing two runs side by side: the decoded column splits
  bool split_error = false;  // the error column splits (A | B, A | A - B, or both directions)
  bool present = false;   // presentation: views and a caption, no sidebar, timeline or plots
  float caption_line = 0; // presentation: the caption font's line height
  bool versus = false;    // comparing: the winner table takes the lower part of the source column
};

// Below these the sidebar and the plots are hidden by default.
inline constexpr float kMinWidthForSidebar = 860, kMinHeightForPlots = 420;

// `menu_height`: the menu bar's height (0 in the presentation layout); `line`: the font's line
// height (rows scale with it).
Layout ComputeLayout(float width, float height, float menu_height, float line, const LayoutOptions& options);
inline Layout ComputeLayout(float width, float height, float menu_height, float line, int sidebar = -1) {
  return ComputeLayout(width, height, menu_height, line, LayoutOptions{sidebar});
}

}  // namespace edmc::studio
