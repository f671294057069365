// Rate-distortion: the sequence RMSE against bpvf for a sweep over key-node counts, beside the
// Draco all-intra baseline at three qp values (method.md 8: the reference any RD claim is
// measured against, in the same run), and the current result. The sweep runs on the worker.
#include <imgui.h>

#include <algorithm>
#include <string>
#include <vector>

#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/plot.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

struct Bounds {
  double x0 = 1e300, x1 = -1e300, y1 = 0;
  void Add(double x, double y) { x0 = std::min(x0, x), x1 = std::max(x1, x), y1 = std::max(y1, y); }
};

void Series(const PlotArea& a, std::vector<RdPoint> pts, ImU32 col, bool ed) {
  std::sort(pts.begin(), pts.end(), [](const RdPoint& p, const RdPoint& q) { return p.bpvf < q.bpvf; });
  std::vector<ImVec2> line;
  for (const RdPoint& p : pts) line.push_back(a.Map(p.bpvf, p.rmse));
  if (line.size() > 1) a.draw->AddPolyline(line.data(), int(line.size()), col, 0, 2.0f);
  for (size_t i = 0; i < pts.size(); ++i) {
    if (ed) a.draw->AddCircleFilled(line[i], 3.5f, col);
    else a.draw->AddRectFilled({line[i].x - 3.5f, line[i].y - 3.5f}, {line[i].x + 3.5f, line[i].y + 3.5f}, col);
    const std::string label = ed ? std::to_string(pts[i].nodes) : "qp " + std::to_string(pts[i].qp);
    const float w = ImGui::CalcTextSize(label.c_str()).x;
    const float x = line[i].x + 5 + w < a.max.x ? line[i].x + 5 : line[i].x - 5 - w;  // stay inside
    a.draw->AddText({x, line[i].y - ImGui::GetTextLineHeight() - 1}, theme::kTextDim, label.c_str());
  }
}

}  // namespace

void DrawRdPanel(PanelContext& c) {
  if (BeginFixedWindow("##rd", c.layout.plots[2], ImGuiWindowFlags_NoScrollbar)) {
    const Model& m = c.model;
    std::vector<RdPoint> ed, intra;
    Bounds b;
    for (const RdPoint& p : m.rd.points) (p.kind == RdPoint::kIntra ? intra : ed).push_back(p), b.Add(p.bpvf, p.rmse);
    const CodingResult* r = m.result.get();
    const bool current = r && r->evaluated && r->from_encoder;
    if (current) b.Add(r->bpvf(), r->summary.rmse_seq);
    const bool any = b.x1 >= b.x0;
    // Both axes start at 0: the distance between the curves is what matters.
    PlotSpec spec{"Rate-distortion", "bpvf", "RMSE, scene units", 0,
                  any ? 1.12 * b.x1 + 0.5 : 20, 0, any && b.y1 > 0 ? 1.2 * b.y1 : 1, false,
                  {}};
    if (any) spec.legend = {{"nodes", theme::kPredicted}, {"all-intra", theme::kIntraRd}, {"current", theme::kHighlight}};
    spec.title_gap = ImGui::CalcTextSize("Sweep").x + 2 * ImGui::GetStyle().FramePadding.x + 10;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const Rect& rect = c.layout.plots[2];
    const ImVec2 size{rect.w - 2 * ImGui::GetStyle().WindowPadding.x, rect.h - 2 * ImGui::GetStyle().WindowPadding.y};
    const PlotArea a = BeginPlot("##rd_plot", spec, size);
    if (!any) {
      PlotEmptyText(a, "Sweep to compare rates");
    } else {
      Series(a, intra, theme::kIntraRd, false);
      Series(a, ed, theme::kPredicted, true);
      if (current) {
        const ImVec2 p = a.Map(r->bpvf(), r->summary.rmse_seq);
        a.draw->AddCircle(p, 7.0f, theme::kHighlight, 0, 2.0f);
      }
    }
    EndPlot(a);
    // Sweep button after the title, status in the x-title row.
    const bool busy = c.worker.busy();
    const std::string status = busy && c.worker.label() == "RD sweep" ? "sweep: " + m.rd.status : "";
    const char* label = "Sweep";
    ImGui::SetCursorScreenPos({origin.x + ImGui::CalcTextSize(spec.title).x + 10, origin.y});
    ImGui::BeginDisabled(busy || !m.sequence);
    if (ImGui::SmallButton(label)) c.requests.rd_sweep = true;
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("Encode at 25, 50, 100, 200, 400 key nodes and Draco all-intra at qp-2, qp, qp+2\n(current GoF and qp), in the background");
    if (!status.empty())
      ImGui::GetWindowDrawList()->AddText({origin.x + 2, a.max.y + 5 + ImGui::GetTextLineHeight()}, theme::kTextDim,
                                          status.c_str());
  }
  ImGui::End();
}

}  // namespace edmc::studio
