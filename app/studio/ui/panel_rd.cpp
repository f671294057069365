// Rate-distortion: the sequence RMSE against bpvf of every run (encodes, sweep points, opened
// streams), as curves of runs that differ only in their key-node count or only in their fixed
// residual step (method.md 7: bits bought back as quality), beside Draco all-intra
// (method.md 8: the reference any RD claim is measured against, in the same run). The A/B pair
// is ringed. Log axes by default: bpvf runs from ~1 (many P-frames) to ~20 (Draco at high qp),
// and a linear axis squeezes the key-node curve into a corner.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "app/studio/jobs.h"
#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/plot.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

// The RD plot's y: RMSE in % of the bbox diagonal, the unit of the run cards and the legend.
double RmsePercent(const Run& r) { return 100 * r.rmse_over_diag; }

// The wheel over the plot zooms around the cursor (the point under it stays), a double click
// goes back to all runs; the view is kept as the centre and zoom of each axis's full range.
void ApplyZoom(RdSweep& rd, const Rect& rect, PlotSpec* spec) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool over = rect.Contains(io.MousePos.x, io.MousePos.y) && ImGui::IsWindowHovered();
  if (over && ImGui::IsMouseDoubleClicked(0)) rd.zoom = 1, rd.zoom_x = rd.zoom_y = 0.5;
  if (over && io.MouseWheel != 0) {
    const float z = std::clamp(rd.zoom * std::pow(1.25f, io.MouseWheel), 1.0f, 40.0f);
    const float fx = std::clamp((io.MousePos.x - rect.x) / std::max(1.0f, rect.w), 0.0f, 1.0f);
    const float fy = std::clamp(1 - (io.MousePos.y - rect.y) / std::max(1.0f, rect.h), 0.0f, 1.0f);
    const float mx = rd.zoom_x + (fx - 0.5f) / rd.zoom, my = rd.zoom_y + (fy - 0.5f) / rd.zoom;
    rd.zoom_x = mx - (fx - 0.5f) / z, rd.zoom_y = my - (fy - 0.5f) / z, rd.zoom = z;
  }
  const float half = 0.5f / rd.zoom;
  rd.zoom_x = std::clamp(rd.zoom_x, half, 1 - half), rd.zoom_y = std::clamp(rd.zoom_y, half, 1 - half);
  if (rd.zoom <= 1) return;
  auto window = [&](double* lo, double* hi, bool log, float centre) {
    const double a = log ? std::log(*lo) : *lo, b = log ? std::log(*hi) : *hi;
    const double l = a + (centre - half) * (b - a), h = a + (centre + half) * (b - a);
    *lo = log ? std::exp(l) : l, *hi = log ? std::exp(h) : h;
  };
  window(&spec->x0, &spec->x1, spec->log_x, rd.zoom_x);
  window(&spec->y0, &spec->y1, spec->log_y, rd.zoom_y);
}

struct Bounds {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = 0;
  void Add(double x, double y) {
    x0 = std::min(x0, x), x1 = std::max(x1, x), y1 = std::max(y1, y);
    if (y > 0) y0 = std::min(y0, y);
  }
  bool any() const { return x1 >= x0; }
};

// The runs that can be drawn (rate and distortion known), grouped into curves.
std::map<std::string, std::vector<const Run*>> Curves(const RunList& list, Bounds* b) {
  std::map<std::string, std::vector<const Run*>> curves;
  for (const Run& r : list.runs) {
    if (!r.evaluated || !(r.bpvf > 0)) continue;
    curves[RunSeriesKey(r)].push_back(&r);
    b->Add(r.bpvf, RmsePercent(r));
  }
  // Along the curve's own parameter (node count, residual step, qp), not bpvf: with the I/P
  // decision on, several node counts land near one rate, and a line sorted by bpvf zigzagged
  // up and down there (the "vertical bar at 10 bpvf").
  auto free_axis = [](const Run* r) -> double {
    if (r->intra()) return r->settings.iframe.qp;
    if (ResidualStepRun(*r)) return -double(r->settings.residual_step_over_diag);
    return r->settings.nodes;
  };
  for (auto& [key, runs] : curves)
    std::stable_sort(runs.begin(), runs.end(), [&](const Run* p, const Run* q) {
      return free_axis(p) != free_axis(q) ? free_axis(p) < free_axis(q) : p->bpvf < q->bpvf;
    });
  return curves;
}

// A point of the plot: one marker for runs that land on the same pixels (an encode repeated,
// or a sweep point equal to an encode), which a polyline through both would draw as a spike.
struct Point {
  ImVec2 at;
  std::vector<const Run*> runs;
  std::string label;
  ImU32 col;
  int shape;  // 0 circle, 1 triangle, 2 square
  bool hollow;
};

ImU32 CurveColor(const Run& r) {
  return r.intra() ? theme::kIntraRd : ResidualStepRun(r) ? theme::kResidualRd : theme::kPredicted;
}

// Draws one curve's line and markers; its points go to `points`.
void Curve(const PlotArea& a, const std::vector<const Run*>& runs, std::vector<Point>* points) {
  const Run& first = *runs.front();
  const ImU32 col = CurveColor(first);
  const int shape = first.intra() ? 2 : ResidualStepRun(first) ? 1 : 0;
  const bool hollow = FixedGofs(first.settings);  // fixed GoFs: hollow markers, a curve of their own
  std::vector<Point> mine;
  for (const Run* r : runs) {
    const ImVec2 p = a.Map(r->bpvf, RmsePercent(*r));
    if (!mine.empty() && std::abs(mine.back().at.x - p.x) < 1.5f && std::abs(mine.back().at.y - p.y) < 1.5f) {
      mine.back().runs.push_back(r);
      continue;
    }
    mine.push_back({p, {r}, RunPointLabel(*r), col, shape, hollow});
  }
  std::vector<ImVec2> line;
  for (const Point& p : mine) line.push_back(p.at);
  if (line.size() > 1) a.draw->AddPolyline(line.data(), int(line.size()), col, 0, 2.0f);
  for (const Point& q : mine) {
    const ImVec2 p = q.at;
    if (shape == 2) a.draw->AddRectFilled({p.x - 3.5f, p.y - 3.5f}, {p.x + 3.5f, p.y + 3.5f}, col);
    else if (shape == 1) a.draw->AddTriangleFilled({p.x, p.y - 4.5f}, {p.x + 4.5f, p.y + 3.5f}, {p.x - 4.5f, p.y + 3.5f}, col);
    else if (hollow) a.draw->AddCircleFilled(p, 4.0f, theme::kPlotBg), a.draw->AddCircle(p, 4.0f, col, 0, 1.8f);
    else a.draw->AddCircleFilled(p, 3.5f, col);
    points->push_back(q);
  }
}

bool Overlaps(const ImVec4& b, const std::vector<ImVec4>& taken) {
  return std::any_of(taken.begin(), taken.end(), [&](const ImVec4& t) { return b.x < t.z && t.x < b.z && b.y < t.w && t.y < b.w; });
}

// Whether the segment from a point to its label passes through a box taken by another point or
// label (the first `points` boxes are the points', the point's own among them).
bool LeaderCrosses(ImVec2 from, ImVec2 to, const std::vector<ImVec4>& taken, size_t points) {
  for (size_t i = 0; i < taken.size(); ++i) {
    const ImVec4& t = taken[i];
    if (i < points && from.x >= t.x && from.x <= t.z && from.y >= t.y && from.y <= t.w) continue;  // its own
    for (float s = 0.15f; s < 0.95f; s += 0.1f) {
      const float x = from.x + s * (to.x - from.x), y = from.y + s * (to.y - from.y);
      if (x > t.x && x < t.z && y > t.y && y < t.w) return true;
    }
  }
  return false;
}

// Labels where they cover no other label or point, the shown runs' first: beside the point if
// there is room, else up to three lines away with a leader line; the rest on hover.
void Labels(const PlotArea& a, std::vector<Point> points, const RunList& list) {
  const float lh = ImGui::GetTextLineHeight();
  std::vector<ImVec4> taken;
  for (const Point& p : points) taken.push_back({p.at.x - 5, p.at.y - 5, p.at.x + 5, p.at.y + 5});
  auto shown = [&](const Point& p) {
    return std::any_of(p.runs.begin(), p.runs.end(), [&](const Run* r) { return r->id == list.a || r->id == list.b; });
  };
  std::stable_sort(points.begin(), points.end(), [&](const Point& x, const Point& y) { return shown(x) && !shown(y); });
  for (const Point& p : points) {
    const float w = ImGui::CalcTextSize(p.label.c_str()).x;
    bool placed = false;
    // One step out at most: after a 17-run sweep, leader lines three lines long crossed into
    // one blob. The rest are named on hover (or after zooming in, the wheel over the plot).
    for (float reach : {0.0f, 1.2f}) {
      const float r = reach * lh;
      // Upper right first (as before), then the other corners, then straight up and down.
      const ImVec2 offsets[] = {{5 + r, -lh - 1 - r}, {5 + r, 3 + r}, {-5 - w - r, -lh - 1 - r}, {-5 - w - r, 3 + r},
                                {-0.5f * w, -lh - 6 - r}, {-0.5f * w, 6 + r}};
      for (const ImVec2& o : offsets) {
        const ImVec4 box{p.at.x + o.x, p.at.y + o.y, p.at.x + o.x + w, p.at.y + o.y + lh};
        if (box.x < a.min.x || box.z > a.max.x || box.y < a.min.y || box.w > a.max.y || Overlaps(box, taken)) continue;
        const ImVec2 end{std::clamp(p.at.x, box.x, box.z), std::clamp(p.at.y, box.y, box.w)};
        if (reach > 0 && LeaderCrosses(p.at, end, taken, points.size())) continue;
        taken.push_back(box);
        if (reach > 0) a.draw->AddLine(p.at, end, theme::kTextDim, 1.0f);  // to the label's nearest corner
        a.draw->AddText({box.x, box.y}, theme::kTextDim, p.label.c_str());
        placed = true;
        break;
      }
      if (placed) break;
    }
  }
}

void Ring(const PlotArea& a, const Run* r, const char* tag, ImU32 col) {
  if (!r || !r->evaluated || !(r->bpvf > 0)) return;
  const ImVec2 p = a.Map(r->bpvf, RmsePercent(*r));
  a.draw->AddCircle(p, 7.5f, col, 0, 2.0f);
  // Left of the ring (the point's own label sits to its upper right), else right, else none.
  const ImVec2 s = ImGui::CalcTextSize(tag);
  if (!tag[0]) return;
  if (p.x - 11 - s.x >= a.min.x) a.draw->AddText({p.x - 11 - s.x, p.y - 0.5f * s.y}, col, tag);
  else if (p.x + 11 + s.x <= a.max.x) a.draw->AddText({p.x + 11, p.y - 0.5f * s.y}, col, tag);
}

}  // namespace

void DrawRdPanel(PanelContext& c) {
  if (BeginFixedWindow("##rd", c.layout.plots[2], ImGuiWindowFlags_NoScrollbar)) {
    Model& m = c.model;
    Bounds b;
    const auto curves = Curves(m.runs, &b);
    const bool any = b.any();
    const bool log = m.rd.log_axes && any && b.y0 > 0 && b.y0 < 1e300;
    PlotSpec spec{"Rate-distortion", "bpvf", "RMSE, % of diag", 0, 20, 0, 1, false, {}};
    spec.legend_outside = true;  // a corner legend covered the low-rate points
    if (log) {
      spec.x0 = b.x0 / 1.25, spec.x1 = b.x1 * 1.25, spec.y0 = b.y0 / 1.4, spec.y1 = b.y1 * 1.4;
      spec.log_x = spec.log_y = true;
    } else if (any) {  // both axes from 0: the distance between the curves is what matters
      spec.x1 = 1.12 * b.x1 + 0.5, spec.y1 = b.y1 > 0 ? 1.2 * b.y1 : 1;
    }
    if (any) ApplyZoom(m.rd, c.layout.plots[2], &spec);
    if (any) {
      spec.legend = {{"key nodes", theme::kPredicted}, {"Draco", theme::kIntraRd}};
      if (std::any_of(m.runs.runs.begin(), m.runs.runs.end(), [](const Run& r) { return r.evaluated && ResidualStepRun(r); }))
        spec.legend.insert(spec.legend.begin() + 1, {"residual step", theme::kResidualRd});
      if (std::any_of(m.runs.runs.begin(), m.runs.runs.end(), [](const Run& r) { return r.evaluated && FixedGofs(r.settings); }))
        spec.legend.insert(spec.legend.begin() + 1, {"fixed GoFs (o)", theme::kPredicted});
      spec.legend.push_back({m.comparing() ? "A / B" : "shown", theme::kHighlight});
    }
    const ImGuiStyle& st = ImGui::GetStyle();
    const float button_w = [&] {
      float w = 0;
      for (const char* t : {"Sweep", log ? "lin" : "log"}) w += ImGui::CalcTextSize(t).x + 2 * st.FramePadding.x + 6;
      return w;
    }();
    const bool sweeping = c.worker.busy() && c.worker.label() == "RD sweep";
    const std::string status = sweeping ? "sweep " + std::to_string(m.rd.done) + "/" + std::to_string(m.rd.planned) : "";
    spec.title_gap = sweeping ? ImGui::CalcTextSize(status.c_str()).x + 14 : button_w + 8;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const Rect& rect = c.layout.plots[2];
    const ImVec2 size{rect.w - 2 * st.WindowPadding.x, rect.h - 2 * st.WindowPadding.y};
    PlotArea a = BeginPlot("##rd_plot", spec, size);
    const Run* hovered = nullptr;
    if (!any) {
      PlotEmptyText(a, "Encode or Sweep to compare rates");
    } else {
      std::vector<Point> points;
      for (const auto& [key, runs] : curves) Curve(a, runs, &points);
      Labels(a, points, m.runs);
      const ImVec2 mouse = ImGui::GetIO().MousePos;
      for (const Point& p : points)
        if (a.hovered && std::abs(mouse.x - p.at.x) < 6 && std::abs(mouse.y - p.at.y) < 6) hovered = p.runs.back();
      Ring(a, m.runs.Find(m.runs.a), m.comparing() ? "A" : "", theme::kHighlight);
      if (m.comparing()) Ring(a, m.runs.Find(m.runs.b), "B", theme::kRunB);
    }
    EndPlot(a);
    if (hovered && m.view.tooltips) {
      ImGui::SetTooltip("#%d %s (%s)\n%s bpvf, RMSE %s (%s diag)\nclick: show it%s", hovered->id, hovered->name.c_str(),
                        RunOriginName(hovered->origin), FormatValue(hovered->bpvf).c_str(),
                        FormatValue(hovered->rmse).c_str(), FormatPercent(hovered->rmse_over_diag).c_str(),
                        m.comparing() ? " as B" : "");
    }
    if (!hovered && any && a.hovered && m.view.tooltips) {
      char zoom[48] = "";
      if (m.rd.zoom > 1) std::snprintf(zoom, sizeof zoom, " (now %.1fx)", double(m.rd.zoom));
      ImGui::SetTooltip("Wheel: zoom around the cursor%s; double click: every run", zoom);
    }
    if (hovered) {
      if (ImGui::IsMouseClicked(0) && hovered->result) {
        if (m.comparing()) m.SetPair(m.runs.a, hovered->id);
        else m.SetPair(hovered->id, m.runs.a);
      }
    }
    // Buttons after the title (the sweep's progress in their place while it runs).
    ImGui::SetCursorScreenPos({origin.x + ImGui::CalcTextSize(spec.title).x + 10, origin.y});
    if (sweeping) {
      ImGui::TextDisabled("%s", status.c_str());
    } else {
      ImGui::BeginDisabled(c.worker.busy() || !m.sequence);
      if (ImGui::SmallButton("Sweep")) c.requests.rd_sweep = true;
      ImGui::EndDisabled();
      if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("Encode at 25, 50, 100, 200, 400 key nodes, at the current node count with residual\n"
                          "steps 4e-3 ... 2.5e-4 of the diagonal, and Draco all-intra at qp-2, qp, qp+2\n"
                          "(current GoF and qp), in the background; every point becomes a run%s",
                          m.rd.fixed_structure ? "\nwith fixed GoFs (no I/P decision; Encode menu to change)" : "");
      ImGui::SameLine(0, 6);
      if (ImGui::SmallButton(m.rd.log_axes ? "lin" : "log")) m.rd.log_axes = !m.rd.log_axes;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s axes", m.rd.log_axes ? "Linear" : "Logarithmic");
    }
  }
  ImGui::End();
}

}  // namespace edmc::studio
