// Small line and bar plots drawn with ImGui's draw lists (Debian has no ImPlot): a frame with
// nice ticks, grid and axis titles that maps data to pixels; the panels draw their series on it.
#pragma once

#include <imgui.h>

#include <string>
#include <utility>
#include <vector>

namespace edmc::studio {

// About `target` round tick values (1, 2 or 5 x 10^k apart) inside [lo, hi]; lo < hi.
std::vector<double> NiceTicks(double lo, double hi, int target);
// Round ticks for a logarithmic axis over [lo, hi] (0 < lo < hi): the powers of ten inside, and
// 2 and 5 times them when the range spans less than about three decades (at least two ticks).
std::vector<double> LogTicks(double lo, double hi);
// A label with as many digits as the tick spacing needs ("0.0025", "1.5e-05", "120").
std::string TickLabel(double value, double step);
// The labels of an axis's ticks: a log axis labels each tick at its own precision, unless two
// would then read alike (less than a decade falls back to linear ticks: "3 4 4" for 3.5, 4,
// 4.5), when all take the finest spacing's.
std::vector<std::string> TickLabels(const std::vector<double>& ticks, bool log);

struct PlotArea {
  ImDrawList* draw = nullptr;
  ImVec2 min, max;                 // the data area in screen pixels
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  bool log_x = false, log_y = false;
  bool hovered = false;            // the mouse is over the data area
  // The legend when the title row has no room for it: EndPlot draws it in a corner of the data
  // area, `legend_corner` (0 top-right, 1 top-left, 2 bottom-left, 3 bottom-right), which a
  // panel may move to where its data is not (LegendSize tells how big it is).
  std::vector<std::pair<std::string, ImU32>> inner_legend;
  int legend_corner = 0;
  // PlotSpec::legend_outside and no room in the title row: the legend's column right of the data,
  // or (a narrow plot) a row under the title.
  std::vector<std::pair<std::string, ImU32>> side_legend, row_legend;
  ImVec2 row_legend_at;
  ImVec2 Map(double x, double y) const;
  double XAt(float px) const;
};

struct PlotSpec {
  const char* title = "";
  const char* x_label = "";
  const char* y_label = "";
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  bool integer_x = false;  // x ticks on whole numbers (frames)
  // Drawn in the title row, right-aligned, so it never covers data.
  std::vector<std::pair<std::string, ImU32>> legend;
  float title_gap = 0;  // room kept after the title for a widget (a button)
  bool log_x = false, log_y = false;  // logarithmic axes (their range must be > 0)
  // Without room in the title row, the legend goes to a column right of the data area (never
  // over the data) instead of a corner inside it.
  bool legend_outside = false;
};

// Reserves `size` at the cursor and draws the frame; draw series on the returned area, then call
// EndPlot (which pops the clip rectangle).
PlotArea BeginPlot(const char* id, const PlotSpec& spec, ImVec2 size);
void EndPlot(const PlotArea& area);

// A legend box in a corner of the data area (see PlotArea::legend_corner), and its size.
void PlotLegend(const PlotArea& area, const std::vector<std::pair<std::string, ImU32>>& entries, int corner = 0);
ImVec2 LegendSize(const std::vector<std::pair<std::string, ImU32>>& entries);
// Where that box lies for a corner (min, max in pixels).
std::pair<ImVec2, ImVec2> LegendBox(const PlotArea& area, ImVec2 size, int corner);
// Centred grey text for an empty plot ("encode to see ...").
void PlotEmptyText(const PlotArea& area, const char* text);

}  // namespace edmc::studio
