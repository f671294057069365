#include "app/studio/ui/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/studio/ui/theme.h"

namespace edmc::studio {

std::vector<double> NiceTicks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || target < 1) return ticks;
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  // Multiples of the step, not a running sum, so no rounding error piles up.
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1) ticks.push_back(k * step + 0.0);
  return ticks;
}

std::vector<double> LogTicks(double lo, double hi) {
  std::vector<double> ticks;
  if (!(lo > 0) || !(hi > lo) || !std::isfinite(hi)) return ticks;
  const int k0 = int(std::floor(std::log10(lo))), k1 = int(std::ceil(std::log10(hi)));
  const bool fine = k1 - k0 <= 3;
  for (int k = k0; k <= k1; ++k)
    for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double v = m * std::pow(10.0, k);
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push_back(v);
    }
  // Less than a decade: log is nearly linear there, and round linear ticks read better.
  if (ticks.size() < 2) ticks = NiceTicks(lo, hi, 3);
  return ticks;
}

std::string TickLabel(double value, double step) {
  char buf[32];
  if (value == 0) return "0";
  const double a = std::abs(value);
  if (a >= 1e5 || a < 1e-3) {
    std::snprintf(buf, sizeof buf, "%.2g", value);
  } else {
    const int decimals = step >= 1 ? 0 : std::min(6, int(std::ceil(-std::log10(step) - 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  }
  return buf;
}

std::vector<std::string> TickLabels(const std::vector<double>& ticks, bool log) {
  double gap = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  for (size_t i = 1; i < ticks.size(); ++i) gap = std::min(gap, ticks[i] - ticks[i - 1]);
  std::vector<std::string> out;
  for (double v : ticks) out.push_back(TickLabel(v, log ? v : gap));
  const bool repeats = std::adjacent_find(out.begin(), out.end()) != out.end();
  if (log && repeats)
    for (size_t i = 0; i < ticks.size(); ++i) out[i] = TickLabel(ticks[i], gap);
  return out;
}

namespace {
// Where v falls in [a, b], 0..1, on a linear or a logarithmic scale (non-positive values of a
// log axis go to its bottom edge).
double Fraction(double v, double a, double b, bool log) {
  if (log) {
    if (!(a > 0) || !(b > a)) return 0.5;
    return (std::log10(std::max(v, a * 1e-3)) - std::log10(a)) / (std::log10(b) - std::log10(a));
  }
  return b > a ? (v - a) / (b - a) : 0.5;
}
}  // namespace

ImVec2 PlotArea::Map(double x, double y) const {
  const double tx = Fraction(x, x0, x1, log_x);
  const double ty = Fraction(y, y0, y1, log_y);
  return {float(min.x + tx * (max.x - min.x)), float(max.y - ty * (max.y - min.y))};
}

double PlotArea::XAt(float px) const {
  const double f = max.x > min.x ? double(px - min.x) / double(max.x - min.x) : 0;
  if (log_x && x0 > 0 && x1 > x0) return std::pow(10.0, std::log10(x0) + f * (std::log10(x1) - std::log10(x0)));
  return x0 + (x1 - x0) * f;
}

namespace {

std::vector<double> XTicks(const PlotSpec& spec, float width) {
  if (spec.log_x) return LogTicks(spec.x0, spec.x1);
  const int target = std::max(2, int(width / 70));
  std::vector<double> t = NiceTicks(spec.x0, spec.x1, target);
  if (spec.integer_x) {
    t.erase(std::remove_if(t.begin(), t.end(), [](double v) { return v != std::floor(v); }), t.end());
    if (t.empty()) t = {std::ceil(spec.x0)};
  }
  return t;
}

float Width(const char* s) { return ImGui::CalcTextSize(s).x; }

// Horizontal grid lines with their labels left of the data area.
void YAxis(const PlotArea& a, const std::vector<double>& ticks) {
  const float line = ImGui::GetTextLineHeight();
  const std::vector<std::string> labels = TickLabels(ticks, a.log_y);
  for (size_t i = 0; i < ticks.size(); ++i) {
    const ImVec2 p = a.Map(a.x0, ticks[i]);
    a.draw->AddLine({a.min.x, p.y}, {a.max.x, p.y}, theme::kGrid);
    const std::string& s = labels[i];
    a.draw->AddText({a.min.x - 6 - Width(s.c_str()), p.y - 0.5f * line}, theme::kTextDim, s.c_str());
  }
  a.draw->AddLine({a.min.x, a.min.y}, {a.min.x, a.max.y}, theme::kAxis);
}

// Tick marks and labels under the data area, and the x title centred below them.
void XAxis(const PlotArea& a, const PlotSpec& spec) {
  const std::vector<double> ticks = XTicks(spec, a.max.x - a.min.x);
  const std::vector<std::string> labels = TickLabels(ticks, spec.log_x);
  float last_right = -1e9f;
  for (size_t i = 0; i < ticks.size(); ++i) {
    const ImVec2 p = a.Map(ticks[i], a.y0);
    const std::string& s = labels[i];
    const float lx = p.x - 0.5f * Width(s.c_str());
    if (lx < last_right + 6) continue;  // log ticks crowd at the top of a decade
    a.draw->AddLine({p.x, a.max.y}, {p.x, a.max.y + 4}, theme::kAxis);
    a.draw->AddText({lx, a.max.y + 5}, theme::kTextDim, s.c_str());
    last_right = lx + Width(s.c_str());
  }
  a.draw->AddLine({a.min.x, a.max.y}, {a.max.x, a.max.y}, theme::kAxis);
  const float xl = Width(spec.x_label);
  a.draw->AddText({0.5f * (a.min.x + a.max.x - xl), a.max.y + 5 + ImGui::GetTextLineHeight()}, theme::kTextDim,
                  spec.x_label);
}

// Title row: the title, the y title after it, the legend right-aligned. ImGui cannot draw rotated
// text, so when the row is too full the y title moves to the bottom-left corner, and the legend
// into the data area (EndPlot).
float TitleLegendWidth(const PlotSpec& spec) {
  float legend_w = 0;
  for (const auto& e : spec.legend) legend_w += Width(e.first.c_str()) + 28;
  return legend_w;
}

bool LegendInTitle(const PlotSpec& spec, float width) {
  return Width(spec.title) + spec.title_gap + TitleLegendWidth(spec) + 16 <= width;
}

void TitleRow(PlotArea& a, const PlotSpec& spec, ImVec2 origin, float width) {
  const float line = ImGui::GetTextLineHeight();
  a.draw->AddText({origin.x + 2, origin.y + 2}, theme::kText, spec.title);
  float legend_w = TitleLegendWidth(spec);
  const float tw = Width(spec.title) + spec.title_gap, yw = Width(spec.y_label);
  const bool legend_in_title = LegendInTitle(spec, width);
  if (!legend_in_title) {
    legend_w = 0;
    if (spec.legend_outside) a.side_legend = spec.legend;
    else a.inner_legend = spec.legend;
  }
  const float bottom_free = 0.5f * (a.min.x + a.max.x - Width(spec.x_label)) - origin.x;
  if (tw + yw + legend_w + 24 <= width)
    a.draw->AddText({origin.x + tw + 12, origin.y + 2}, theme::kTextDim, spec.y_label);
  else if (bottom_free > yw + Width("y: ") + 12)
    a.draw->AddText({origin.x + 2, a.max.y + 5 + line}, theme::kTextDim, ("y: " + std::string(spec.y_label)).c_str());
  float lx = origin.x + width - 4;
  for (auto it = spec.legend.rbegin(); legend_in_title && it != spec.legend.rend(); ++it) {
    lx -= Width(it->first.c_str());
    a.draw->AddText({lx, origin.y + 2}, theme::kTextDim, it->first.c_str());
    a.draw->AddRectFilled({lx - 14, origin.y + 2 + 0.3f * line}, {lx - 4, origin.y + 2 + 0.7f * line}, it->second, 1.5f);
    lx -= 28;
  }
}

}  // namespace

PlotArea BeginPlot(const char* id, const PlotSpec& spec, ImVec2 size) {
  PlotArea a;
  a.draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  size.x = std::max(size.x, 40.0f);
  size.y = std::max(size.y, 40.0f);
  ImGui::InvisibleButton(id, size);
  const float line = ImGui::GetTextLineHeight();
  std::vector<double> yt = spec.log_y ? LogTicks(spec.y0, spec.y1)
                                      : NiceTicks(spec.y0, spec.y1, std::max(2, int(size.y / (2.2f * line))));
  if (spec.log_y) {  // thin crowded log ticks so labels keep a line apart
    const float px_per_decade = (size.y - 3 * line) / float(std::max(1e-9, std::log10(spec.y1 / spec.y0)));
    std::vector<double> kept;
    for (double v : yt)
      if (kept.empty() || px_per_decade * std::log10(v / kept.back()) > 1.3f * line) kept.push_back(v);
    yt = kept;
  }
  float label_w = 0;  // the widest y label sets the left margin
  for (const std::string& l : TickLabels(yt, spec.log_y)) label_w = std::max(label_w, Width(l.c_str()));

  a.min = {origin.x + label_w + 12, origin.y + line + 8};
  a.max = {origin.x + size.x - 8, origin.y + size.y - 2 * line - 6};
  int legend_place = 0;  // 0: title row or inside, 1: a column on the right, 2: a row under the title
  if (spec.legend_outside && !spec.legend.empty() && !LegendInTitle(spec, size.x)) {
    const float column = LegendSize(spec.legend).x + 6;
    legend_place = a.max.x - a.min.x - column >= 0.6f * (a.max.x - a.min.x) ? 1 : 2;
    if (legend_place == 1) a.max.x -= column;
    else a.row_legend_at = {a.min.x, a.min.y}, a.min.y += line + 4;
  }
  a.max.y = std::max(a.max.y, a.min.y + 10);
  a.x0 = spec.x0, a.x1 = spec.x1, a.y0 = spec.y0, a.y1 = spec.y1;
  a.log_x = spec.log_x, a.log_y = spec.log_y;
  const float mx = ImGui::GetIO().MousePos.x;
  a.hovered = ImGui::IsItemHovered() && mx >= a.min.x && mx <= a.max.x;

  a.draw->AddRectFilled(a.min, a.max, theme::kPlotBg, 2.0f);
  YAxis(a, yt);
  XAxis(a, spec);
  TitleRow(a, spec, origin, size.x);
  if (legend_place == 2) a.row_legend = std::move(a.side_legend), a.side_legend.clear();
  a.draw->PushClipRect(a.min, a.max, true);
  return a;
}

void EndPlot(const PlotArea& area) {
  // Inside the data area only when it is big enough to spare the corner.
  const bool room = area.max.x - area.min.x > 240 && area.max.y - area.min.y > 90;
  if (!area.inner_legend.empty() && room) PlotLegend(area, area.inner_legend, area.legend_corner);
  area.draw->PopClipRect();
  if (!area.row_legend.empty()) {  // under the title: swatches and names, as many as fit
    const float line = ImGui::GetTextLineHeight();
    float x = area.row_legend_at.x;
    for (const auto& e : area.row_legend) {
      const float w = 14 + ImGui::CalcTextSize(e.first.c_str()).x;
      if (x + w > area.max.x) break;
      area.draw->AddRectFilled({x, area.row_legend_at.y + 0.3f * line}, {x + 10, area.row_legend_at.y + 0.7f * line}, e.second, 1.5f);
      area.draw->AddText({x + 14, area.row_legend_at.y}, theme::kTextDim, e.first.c_str());
      x += w + 12;
    }
  }
  if (!area.side_legend.empty()) {  // right of the data, top-aligned
    const float line = ImGui::GetTextLineHeight();
    float y = area.min.y;
    for (const auto& e : area.side_legend) {
      area.draw->AddRectFilled({area.max.x + 8, y + 0.3f * line}, {area.max.x + 20, y + 0.7f * line}, e.second, 1.5f);
      area.draw->AddText({area.max.x + 25, y}, theme::kTextDim, e.first.c_str());
      y += line + 2;
    }
  }
}

ImVec2 LegendSize(const std::vector<std::pair<std::string, ImU32>>& entries) {
  float w = 0;
  for (const auto& e : entries) w = std::max(w, ImGui::CalcTextSize(e.first.c_str()).x);
  return {w + 34, float(entries.size()) * (ImGui::GetTextLineHeight() + 2) + 6};
}

std::pair<ImVec2, ImVec2> LegendBox(const PlotArea& a, ImVec2 size, int corner) {
  const bool left = corner == 1 || corner == 2, bottom = corner == 2 || corner == 3;
  const float x0 = left ? a.min.x + 6 : a.max.x - 6 - size.x;
  const float y0 = bottom ? a.max.y - 6 - size.y : a.min.y + 6;
  return {{x0, y0}, {x0 + size.x, y0 + size.y}};
}

void PlotLegend(const PlotArea& a, const std::vector<std::pair<std::string, ImU32>>& entries, int corner) {
  const float line = ImGui::GetTextLineHeight();
  const auto [box_min, box_max] = LegendBox(a, LegendSize(entries), corner);
  a.draw->AddRectFilled(box_min, box_max, theme::kOverlayBg, 3.0f);
  float y = box_min.y + 5;
  for (const auto& e : entries) {
    a.draw->AddRectFilled({box_min.x + 7, y + 0.3f * line}, {box_min.x + 21, y + 0.7f * line}, e.second, 1.5f);
    a.draw->AddText({box_min.x + 27, y}, theme::kText, e.first.c_str());
    y += line + 2;
  }
}

void PlotEmptyText(const PlotArea& a, const char* text) {
  // Only what fits: a narrow plot keeps the first words, or nothing.
  std::string t = text;
  while (!t.empty() && ImGui::CalcTextSize(t.c_str()).x > a.max.x - a.min.x - 8)
    t.resize(t.rfind(' ') == std::string::npos ? 0 : t.rfind(' '));
  if (t.empty()) return;
  text = t.c_str();
  const ImVec2 s = ImGui::CalcTextSize(text);
  a.draw->AddText({0.5f * (a.min.x + a.max.x - s.x), 0.5f * (a.min.y + a.max.y - s.y)}, theme::kTextDim, text);
}

}  // namespace edmc::studio
