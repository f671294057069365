#include "app/studio/ui/layout.h"

#include <algorithm>
#include <cmath>

namespace edmc::studio {

namespace {

// Comparing side by side: the decoded and error images each give their right half to B (the
// error image also when it shows both directions of one run).
void SplitColumns(Layout& l, const LayoutOptions& o) {
  for (int i : {1, 2}) {
    if (!(i == 1 ? o.split : o.split_error)) continue;
    Rect& a = l.images[size_t(i)];
    const float half = std::floor((a.w - 2) / 2);
    l.images[size_t(i + 2)] = {a.x + half + 2, a.y, std::max(1.0f, a.w - half - 2), a.h};
    a.w = std::max(1.0f, half);
  }
}

// Views across the whole window under an optional menu bar, and a caption band under them.
Layout PresentationLayout(Layout l, float width, float top, float avail_h, float line, const LayoutOptions& o) {
  const float caption_line = o.caption_line > 0 ? o.caption_line : 2 * line;
  const float caption_h = std::floor(std::min(0.3f * avail_h, (o.split ? 2.6f : 1.6f) * caption_line + 20));
  const float views_h = std::max(2.0f * line, avail_h - caption_h);
  const float third = std::floor(width / 3.0f);
  const float title_h = std::floor(caption_line + 10.0f);
  for (int i = 0; i < 3; ++i) {
    const float x = float(i) * third, w = i == 2 ? width - 2 * third : third;
    l.views[size_t(i)] = {x, top, w, views_h};
    l.images[size_t(i)] = {x + 1, top + title_h, std::max(1.0f, std::floor(w - 2)), std::max(1.0f, views_h - title_h - 1)};
  }
  l.caption = {0, top + views_h, width, caption_h};
  SplitColumns(l, o);
  return l;
}

}  // namespace

Layout ComputeLayout(float width, float height, float menu_height, float line, const LayoutOptions& o) {
  Layout l;
  l.split = o.split;
  l.split_error = o.split_error;
  const float top = menu_height;
  const float avail_h = std::max(1.0f, height - top);
  if (o.present) return PresentationLayout(l, width, top, avail_h, line, o);
  const bool roomy = width >= kMinWidthForSidebar;
  const bool show_sidebar = o.sidebar < 0 ? roomy : o.sidebar == 1;
  const float sidebar_w = std::floor(std::clamp(0.21f * width, std::min(290.0f, 0.8f * width), 350.0f));
  if (show_sidebar) l.sidebar = {0, top, sidebar_w, avail_h};
  l.sidebar_over_views = show_sidebar && !roomy;

  // A floating sidebar leaves the views where they are.
  const float main_x = show_sidebar && roomy ? sidebar_w : 0, main_w = std::max(3.0f, width - main_x);
  const float timeline_h = std::floor(3.9f * line + 14.0f);
  const bool plots = height >= kMinHeightForPlots;
  const float plots_h = plots ? std::floor(std::clamp(0.27f * avail_h, 5.0f * line, 250.0f)) : 0;
  const float views_h = std::max(2.0f * line, avail_h - timeline_h - plots_h);
  l.timeline = {main_x, top + views_h, main_w, timeline_h};

  const float third = std::floor(main_w / 3.0f);
  const float title_h = std::floor(line + 10.0f);
  const float footer_h = views_h >= 16 * line ? std::floor(2 * line + 22) : 0;
  const float image_h = std::max(1.0f, views_h - title_h - footer_h - 1);
  for (int i = 0; i < 3; ++i) {
    const float x = main_x + float(i) * third;
    const float w = i == 2 ? main_w - 2 * third : third;  // the last column takes the remainder
    l.views[size_t(i)] = {x, top, w, views_h};
    l.images[size_t(i)] = {x + 1, top + title_h, std::max(1.0f, std::floor(w - 2)), image_h};
    if (footer_h > 0) l.footers[size_t(i)] = {x, top + title_h + image_h, w, footer_h};
    if (plots) l.plots[size_t(i)] = {x, top + views_h + timeline_h, w, plots_h};
  }
  SplitColumns(l, o);
  if (o.versus) {
    // The answer of a comparison in the view area, not below the sidebar's fold: the source
    // image (the same capture for both runs) gives up its lower part.
    Rect& img = l.images[0];
    const float table_h = std::floor(std::clamp(0.45f * img.h, std::min(6.0f * line, 0.6f * img.h), 16.0f * line));
    l.versus = {img.x - 1, img.y + img.h - table_h, img.w + 2, table_h};
    img.h = std::max(1.0f, img.h - table_h);
  }
  return l;
}

}  // namespace edmc::studio
