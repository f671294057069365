// Rate-distortion: the sequence RMSE against bpvf of every run (encodes, sweep points, opened
// streams), as curves of runs that differ only in their key-node count or only in their fixed
// residual step (method.md 7: bits bought back as quality), beside Draco all-intra
// (method.md 8: the reference any RD claim is measured against, in the same run). The A/B pair
// is ringed. Log axes by default: bpvf runs from ~1 (many P-frames) to ~20 (Draco at high qp),
// and a linear axis squeezes the key-node curve into a corner.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/plot.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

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
    b->Add(r.bpvf, r.rmse);
  }
  for (auto& [key, runs] : curves)
    std::sort(runs.begin(), runs.end(), [](const Run* p, const Run* q) { return p->bpvf < q->bpvf; });
  return curves;
}

// Draws one curve; returns the run under the mouse, if any.
const Run* Curve(const PlotArea& a, const std::vector<const Run*>& runs, std::vector<ImVec4>* taken) {
  const bool draco = runs.front()->intra(), residual = ResidualStepRun(*runs.front());
  const ImU32 col = draco ? theme::kIntraRd : residual ? theme::kResidualRd : theme::kPredicted;
  std::vector<ImVec2> line;
  for (const Run* r : runs) line.push_back(a.Map(r->bpvf, r->rmse));
  if (line.size() > 1) a.draw->AddPolyline(line.data(), int(line.size()), col, 0, 2.0f);
  const Run* hovered = nullptr;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const float lh = ImGui::GetTextLineHeight();
  for (size_t i = 0; i < runs.size(); ++i) {
    const ImVec2 p = line[i];
    if (draco) a.draw->AddRectFilled({p.x - 3.5f, p.y - 3.5f}, {p.x + 3.5f, p.y + 3.5f}, col);
    else if (residual) a.draw->AddTriangleFilled({p.x, p.y - 4.5f}, {p.x + 4.5f, p.y + 3.5f}, {p.x - 4.5f, p.y + 3.5f}, col);
    else a.draw->AddCircleFilled(p, 3.5f, col);
    taken->push_back({p.x - 4, p.y - 4, p.x + 4, p.y + 4});  // no label (nor the legend) over a point
    if (a.hovered && std::abs(mouse.x - p.x) < 6 && std::abs(mouse.y - p.y) < 6) hovered = runs[i];
    // A label only where it covers no other label (sweeps put points close together).
    const std::string label = RunPointLabel(*runs[i]);
    const float w = ImGui::CalcTextSize(label.c_str()).x;
    const float x = p.x + 5 + w < a.max.x ? p.x + 5 : p.x - 5 - w;  // stay inside
    const float y = p.y - lh - 1 < a.min.y ? p.y + 3 : p.y - lh - 1;  // below the point at the top
    const ImVec4 box{x, y, x + w, y + lh};
    const bool free = std::none_of(taken->begin(), taken->end(), [&](const ImVec4& t) {
      return box.x < t.z && t.x < box.z && box.y < t.w && t.y < box.w;
    });
    if (!free) continue;
    taken->push_back(box);
    a.draw->AddText({box.x, box.y}, theme::kTextDim, label.c_str());
  }
  return hovered;
}

// The inner legend goes to the corner that covers the fewest point labels.
void PlaceLegend(PlotArea& a, const std::vector<ImVec4>& labels) {
  if (a.inner_legend.empty()) return;
  const ImVec2 size = LegendSize(a.inner_legend);
  int best = 0, fewest = 1 << 30;
  for (int corner : {0, 2, 1, 3}) {
    const auto [lo, hi] = LegendBox(a, size, corner);
    int n = 0;
    for (const ImVec4& t : labels) n += t.x < hi.x + 8 && lo.x - 8 < t.z && t.y < hi.y + 8 && lo.y - 8 < t.w;
    if (n < fewest) fewest = n, best = corner;
  }
  a.legend_corner = best;
}

void Ring(const PlotArea& a, const Run* r, const char* tag, ImU32 col) {
  if (!r || !r->evaluated || !(r->bpvf > 0)) return;
  const ImVec2 p = a.Map(r->bpvf, r->rmse);
  a.draw->AddCircle(p, 7.5f, col, 0, 2.0f);
  // Left of the ring: the point's own label sits to its upper right, and the bottom edge is near.
  const ImVec2 s = ImGui::CalcTextSize(tag);
  if (tag[0]) a.draw->AddText({p.x - 11 - s.x, p.y - 0.5f * s.y}, col, tag);
}

}  // namespace

void DrawRdPanel(PanelContext& c) {
  if (BeginFixedWindow("##rd", c.layout.plots[2], ImGuiWindowFlags_NoScrollbar)) {
    Model& m = c.model;
    Bounds b;
    const auto curves = Curves(m.runs, &b);
    const bool any = b.any();
    const bool log = m.rd.log_axes && any && b.y0 > 0 && b.y0 < 1e300;
    PlotSpec spec{"Rate-distortion", "bpvf", "RMSE, scene units", 0, 20, 0, 1, false, {}};
    if (log) {
      spec.x0 = b.x0 / 1.25, spec.x1 = b.x1 * 1.25, spec.y0 = b.y0 / 1.4, spec.y1 = b.y1 * 1.4;
      spec.log_x = spec.log_y = true;
    } else if (any) {  // both axes from 0: the distance between the curves is what matters
      spec.x1 = 1.12 * b.x1 + 0.5, spec.y1 = b.y1 > 0 ? 1.2 * b.y1 : 1;
    }
    if (any) {
      spec.legend = {{"key nodes", theme::kPredicted}, {"Draco", theme::kIntraRd}};
      if (std::any_of(m.runs.runs.begin(), m.runs.runs.end(), [](const Run& r) { return r.evaluated && ResidualStepRun(r); }))
        spec.legend.insert(spec.legend.begin() + 1, {"residual step", theme::kResidualRd});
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
      std::vector<ImVec4> taken;
      for (const auto& [key, runs] : curves)
        if (const Run* h = Curve(a, runs, &taken)) hovered = h;
      PlaceLegend(a, taken);
      Ring(a, m.runs.Find(m.runs.a), m.comparing() ? "A" : "", theme::kHighlight);
      if (m.comparing()) Ring(a, m.runs.Find(m.runs.b), "B", theme::kRunB);
    }
    EndPlot(a);
    if (hovered) {
      ImGui::SetTooltip("#%d %s (%s)\n%s bpvf, RMSE %s (%s diag)\nclick: show it%s", hovered->id, hovered->name.c_str(),
                        RunOriginName(hovered->origin), FormatValue(hovered->bpvf).c_str(),
                        FormatValue(hovered->rmse).c_str(), FormatPercent(hovered->rmse_over_diag).c_str(),
                        m.comparing() ? " as B" : "");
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
                          "(current GoF and qp), in the background; every point becomes a run");
      ImGui::SameLine(0, 6);
      if (ImGui::SmallButton(m.rd.log_axes ? "lin" : "log")) m.rd.log_axes = !m.rd.log_axes;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s axes", m.rd.log_axes ? "Linear" : "Logarithmic");
    }
  }
  ImGui::End();
}

}  // namespace edmc::studio
