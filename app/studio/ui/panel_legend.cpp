// The heatmap's colour legend: the colormap's bar (the same function the shader's texture is
// built from) with ticks in % of the bbox diagonal, and the top of the range relative to the bounding-box
// diagonal, marked when it is locked. In the error view's footer, or as a thin strip over the image on small windows.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "app/studio/ab_compare.h"
#include "app/studio/frame_queries.h"
#include "app/studio/image_content.h"
#include "app/studio/model_queries.h"
#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/plot.h"
#include "app/studio/ui/theme.h"
#include "render/colormap.h"
#include "render/palette.h"

namespace edmc::studio {

namespace {

ImU32 MapColor(render::Colormap map, float t) {
  const render::Rgb c = render::ColormapRgb(map, t);
  return ImGui::ColorConvertFloat4ToU32({c.r, c.g, c.b, 1.0f});
}

const char* ModeText(const Model& model) {
  if (HeatLocked(model)) return "locked";
  switch (model.view.heat_mode) {
    case HeatRangeMode::kSequence: return "range fixed over the sequence";
    case HeatRangeMode::kFrame: return "range of this frame";
    case HeatRangeMode::kCustom: return "custom range";
  }
  return "";
}

void Bar(ImDrawList* d, render::Colormap map, float x0, float x1, float y, float h) {
  const int segments = 32;
  for (int i = 0; i < segments; ++i) {
    const float a = float(i) / segments, b = float(i + 1) / segments;
    d->AddRectFilledMultiColor({x0 + a * (x1 - x0), y}, {x0 + b * (x1 - x0) + 0.5f, y + h}, MapColor(map, a), MapColor(map, b),
                               MapColor(map, b), MapColor(map, a));
  }
}

// Tick labels under the bar, thinned so they never overlap; the last one carries `unit`.
void Ticks(ImDrawList* d, const HeatRange& r, float x0, float x1, float y, const std::string& unit) {
  // As many ticks as labels fit: a narrow legend (1024 px windows) still gets two or three.
  const float label_w = ImGui::CalcTextSize(TickLabel(r.max, (r.max - r.min) / 4).c_str()).x + 12;
  const std::vector<double> ticks = NiceTicks(r.min, r.max, std::max(1, int((x1 - x0) / std::max(40.0f, 1.6f * label_w))));
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : r.max - r.min;
  float last_right = -1e9f;
  for (double v : ticks) {
    const float tx = x0 + float((v - r.min) / (r.max - r.min)) * (x1 - x0);
    const std::string s = TickLabel(v, step) + (v == ticks.back() ? unit : "");
    const float sw = ImGui::CalcTextSize(s.c_str()).x;
    const float lx = std::clamp(tx - 0.5f * sw, x0, x1 - sw);
    if (lx < last_right + 10) continue;
    d->AddLine({tx, y - 3}, {tx, y}, IM_COL32(255, 255, 255, 170));
    d->AddText({lx, y + 1}, theme::kTextDim, s.c_str());
    last_right = lx + sw;
  }
}

// Which way the shown heatmap measures, longest wording first (the legend must say it).
std::vector<std::string> DirectionText(const Model& m) {
  const bool both = ContentOf(m, ViewId::kError).kind == ImageKind::kErrorSource &&
                    ContentOf(m, ViewId::kErrorB).kind == ImageKind::kErrorDecoded;
  if (both)
    return {"left: source -> decoded (missing surface), right: decoded -> source", "left S->D, right D->S", "S->D | D->S"};
  if (SingleErrorSide(m) == ErrorSide::kSource)
    return {"source -> decoded: distance of M_t to M'_t (missing surface)", "source -> decoded", "S->D"};
  return {"decoded -> source: distance of M'_t to M_t", "decoded -> source", "D->S"};
}

}  // namespace

void DrawDiffLegend(PanelContext& c, const Rect& area, bool overlay) {
  const ImageContent content = ContentOf(c.model, ViewId::kErrorB);
  const float range = content.diff_on_source ? c.model.ab.range_source : c.model.ab.range_decoded;
  const float line = ImGui::GetTextLineHeight();
  ImDrawList* d = ImGui::GetWindowDrawList();
  const float x0 = area.x + 12, x1 = area.x + area.w - 12;
  const float y = overlay ? area.y + area.h - line - 14 : area.y + 6, bar_h = 8;
  if (overlay) d->AddRectFilled({area.x + 4, y - 3}, {area.x + area.w - 4, area.y + area.h - 4}, theme::kOverlayBg, 3.0f);
  Bar(d, render::Colormap::kCoolWarm, x0, x1, y, bar_h);
  // In % of the diagonal, as every other figure; appended, not "-" + ...: GCC 12 warns on that
  // (a -Wrestrict false positive).
  const double diag = c.model.diag() > 0 ? c.model.diag() : 1;
  const std::string value = FormatPercent(range / diag);
  std::string lo = "-", hi = "+";
  lo += value, hi += value;
  d->PushClipRect({x0, area.y}, {x1, area.y + area.h}, true);
  const bool ends = ImGui::CalcTextSize((lo + hi).c_str()).x + 12 < x1 - x0;
  if (ends) {
    d->AddText({x0, y + bar_h + 2}, theme::kTextDim, lo.c_str());
    d->AddText({x1 - ImGui::CalcTextSize(hi.c_str()).x, y + bar_h + 2}, theme::kTextDim, hi.c_str());
  } else {  // a narrow legend still gives its range, in one label
    const std::string pm = FitText({"+-" + value + " diag", "+-" + value, ""}, x1 - x0);
    d->AddText({x0, y + bar_h + 2}, theme::kTextDim, pm.c_str());
  }
  if (!overlay) {
    const std::string fixed = c.model.ab.range_fixed ? "range fixed for the pair; " : "";
    const std::string text = FitText({"A - B at the same place, % of diag, " + fixed + "blue where A is better, red where B is",
                                      "A - B, " + fixed + "blue: A better, red: B better",
                                      "A - B: blue A better, red B better", "blue: A better", "A better", ""},
                                     x1 - x0);
    d->AddText({x0, y + bar_h + 4 + line}, theme::kTextDim, text.c_str());
  }
  d->PopClipRect();
}

void DrawHeatLegend(PanelContext& c, const Rect& area, bool overlay) {
  const HeatRange r = CurrentHeatRange(c.model);
  const render::Colormap map = c.model.view.colormap;
  const float line = ImGui::GetTextLineHeight();
  ImDrawList* d = ImGui::GetWindowDrawList();
  if (overlay) {  // small window: a strip over the bottom of the image, the two ends labelled
    const float pad = 4, bar_h = 7;
    const ImVec2 p0{area.x + pad, area.y + area.h - pad - bar_h - line - 6}, p1{area.x + area.w - pad, area.y + area.h - pad};
    d->AddRectFilled(p0, p1, theme::kOverlayBg, 3.0f);
    const float x0 = p0.x + 4, x1 = p1.x - 4, y = p0.y + 3;
    Bar(d, map, x0, x1, y, bar_h);
    // The top's label shrinks to its figure before it would be cut.
    const std::string top = FormatPercent(r.max / c.model.diag());
    const std::string hi = FitText(HeatLocked(c.model) ? std::vector<std::string>{"locked " + top + " diag", "locked " + top, top}
                                                       : std::vector<std::string>{top + " diag", top},
                                   x1 - x0);
    // The direction too: the strip is the only legend there is.
    const float room = x1 - x0 - ImGui::CalcTextSize(hi.c_str()).x - 16;
    // Nothing rather than a "0" over the top's label.
    const std::string lo = FitText({FormatValue(r.min) + "   " + DirectionText(c.model)[1], FormatValue(r.min) + "   " +
                                    DirectionText(c.model).back(), FormatValue(r.min), ""}, room);
    d->AddText({x0, y + bar_h + 2}, theme::kTextDim, lo.c_str());
    d->AddText({x1 - ImGui::CalcTextSize(hi.c_str()).x, y + bar_h + 2}, theme::kTextDim, hi.c_str());
    return;
  }
  const float x0 = area.x + 12, x1 = area.x + area.w - 12, y = area.y + 6, bar_h = 8;
  Bar(d, map, x0, x1, y, bar_h);
  // Ticks in % of the diagonal: the unit of every panel, plot and run card.
  const double pct = c.model.diag() > 0 ? 100 / c.model.diag() : 1;
  Ticks(d, HeatRange{float(r.min * pct), float(r.max * pct)}, x0, x1, y + bar_h + 3, c.model.diag() > 0 ? " %" : "");
  const std::string top = FormatValue(r.max), rel = FormatPercent(r.max / c.model.diag());
  const bool locked = HeatLocked(c.model);
  const std::string what = std::string(ShowsBeforeResidual(c.model, 0, true) ? "before residual, " : "") +
                           (c.model.view.signed_error ? "signed, " : "");
  // The direction first: it says what the colours measure; the range's wording shrinks first.
  const std::vector<std::string> dirs = DirectionText(c.model);
  const std::vector<std::string> ranges =
      locked ? std::vector<std::string>{what + "top locked at " + rel + " of the bbox diagonal (" + top + ")",
                                        "top locked at " + rel + " of diag", "locked " + rel}
             : std::vector<std::string>{what + "top " + top + " = " + rel + " of the bbox diagonal, " + ModeText(c.model),
                                        "top " + top + " = " + rel + " of diag", "top " + rel};
  std::vector<std::string> options;
  for (const std::string& dir : dirs)
    for (const std::string& range : ranges) options.push_back(dir + ";  " + range);
  std::stable_sort(options.begin(), options.end(), [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  options.insert(options.end(), {ranges.back(), dirs.back(), ""});  // a narrow legend: the range, or nothing
  const std::string text = FitText(options, x1 - x0);
  d->PushClipRect({x0, area.y}, {x1, area.y + area.h}, true);
  d->AddText({x0, y + bar_h + 4 + line}, theme::kTextDim, text.c_str());
  d->PopClipRect();
}

float DrawNodeCostLegend(ImDrawList* d, float x, float y, float width, const std::vector<double>& costs) {
  const CostScale s = CostScaleOf(costs);
  if (!s.valid()) return x;
  const std::string lo = FormatValue(s.lo), hi = FormatValue(s.hi);
  const float line = ImGui::GetTextLineHeight(), bar = std::clamp(0.3f * width, 40.0f, 110.0f);
  const char* label = width > bar + 260 ? "removal cost, cheap to dear:" : "cost";
  float px = x;
  d->AddText({px, y}, theme::kTextDim, label);
  px += ImGui::CalcTextSize(label).x + 6;
  d->AddText({px, y}, theme::kTextDim, lo.c_str());
  px += ImGui::CalcTextSize(lo.c_str()).x + 4;
  Bar(d, kNodeCostColormap, px, px + bar, y + 0.2f * line, 0.6f * line);
  px += bar + 4;
  d->AddText({px, y}, theme::kTextDim, hi.c_str());
  return px + ImGui::CalcTextSize(hi.c_str()).x + 16;
}

float DrawOriginLegend(ImDrawList* d, float x, float y, float width, const FaceOriginCounts& n) {
  const float line = ImGui::GetTextLineHeight();
  struct Entry {
    ImU32 col;
    const char* name;
    size_t count;
  };
  const ImU32 clay = ImGui::GetColorU32(ImVec4{render::palette::kMaterial.r, render::palette::kMaterial.g,
                                               render::palette::kMaterial.b, 1.0f});
  // The edits first: on a narrow view the clay of the reference is the one to drop.
  const Entry entries[] = {{theme::kRefined, "refined", n.refined}, {theme::kPatch, "patch", n.patch},
                           {theme::kDeleted, "deleted", n.deleted}, {clay, "reference", n.reference}};
  // With counts when they all fit, else the names alone (the colours are what must be read).
  auto label = [](const Entry& e, bool counts) { return counts ? std::string(e.name) + " " + FormatCount(e.count) : std::string(e.name); };
  float need = 0;
  for (const Entry& e : entries) need += 14 + ImGui::CalcTextSize(label(e, true).c_str()).x + 14;
  const bool counts = need <= width;
  float px = x;
  for (const Entry& e : entries) {
    const std::string text = label(e, counts);
    const float w = 14 + ImGui::CalcTextSize(text.c_str()).x;
    if (px + w > x + width) break;
    d->AddRectFilled({px, y + 0.2f * line}, {px + 9, y + 0.8f * line}, e.col, 2.0f);
    d->AddText({px + 14, y}, theme::kTextDim, text.c_str());
    px += w + 14;
  }
  return px;
}

}  // namespace edmc::studio
