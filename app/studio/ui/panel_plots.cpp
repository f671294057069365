// Per-frame plots: the error of each reconstructed frame (drift: it grows along a GoF, since
// prediction error is never sent, and drops at the next I-frame) and the bits each frame costs.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/plot.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

constexpr ImU32 kMeanColor = IM_COL32(150, 200, 120, 255);

bool IsIntra(const CodingResult& r, int t) { return r.frames[size_t(t)].info.type == format::FrameType::kIntra; }

double MeanVertexError(const EncodedFrame& f) {
  double s = 0;
  size_t n = 0;
  for (float e : f.vertex_error)
    if (std::isfinite(e)) s += e, ++n;
  return n ? s / double(n) : 0;
}

// GoF starts as faint vertical lines, the current frame as a bright one.
void FrameMarks(const PlotArea& a, const CodingResult& r, int current) {
  for (int t = 1; t < r.frame_count(); ++t)
    if (IsIntra(r, t)) {
      const float x = a.Map(t - 0.5, 0).x;
      a.draw->AddLine({x, a.min.y}, {x, a.max.y}, IM_COL32(242, 160, 62, 70));
    }
  const float x = a.Map(current, 0).x;
  a.draw->AddLine({x, a.min.y}, {x, a.max.y}, IM_COL32(255, 255, 255, 110), 1.5f);
}

// Polyline broken at every I-frame, so each GoF's drift reads as its own rising segment.
void GofSeries(const PlotArea& a, const CodingResult& r, const std::vector<double>& y, ImU32 col) {
  std::vector<ImVec2> pts;
  auto flush = [&] {
    if (pts.size() > 1) a.draw->AddPolyline(pts.data(), int(pts.size()), col, 0, 2.0f);
    pts.clear();
  };
  for (int t = 0; t < int(y.size()); ++t) {
    if (IsIntra(r, t)) flush();
    pts.push_back(a.Map(t, y[size_t(t)]));
  }
  flush();
  for (int t = 0; t < int(y.size()); ++t)
    a.draw->AddCircleFilled(a.Map(t, y[size_t(t)]), 3.0f, IsIntra(r, t) ? theme::kIntra : col);
}

int HoveredFrame(const PlotArea& a, int count) {
  if (!a.hovered) return -1;
  return std::clamp(int(std::lround(a.XAt(ImGui::GetIO().MousePos.x))), 0, count - 1);
}

ImVec2 PlotSize(const Rect& r) { return {r.w - 2 * ImGui::GetStyle().WindowPadding.x, r.h - 2 * ImGui::GetStyle().WindowPadding.y}; }

}  // namespace

void DrawDriftPlot(PanelContext& c) {
  if (BeginFixedWindow("##drift", c.layout.plots[0], ImGuiWindowFlags_NoScrollbar)) {
    const CodingResult* r = c.model.result.get();
    const int n = r ? r->frame_count() : 0;
    std::vector<double> rms, mean;
    double top = 0;
    for (int t = 0; t < n; ++t) {
      if (r->evaluated) rms.push_back(r->frame_errors[size_t(t)].rms_sym), top = std::max(top, rms.back());
      if (!r->frames[size_t(t)].vertex_error.empty())
        mean.push_back(MeanVertexError(r->frames[size_t(t)])), top = std::max(top, mean.back());
    }
    PlotSpec spec{"Error per frame (drift)", "frame", "scene units", -0.5, std::max(0.5, n - 0.5), 0,
                  top > 0 ? 1.12 * top : 1, true, {}};
    if (rms.size() == size_t(n) && n) spec.legend.push_back({"RMS", theme::kPredicted});
    if (mean.size() == size_t(n) && n) spec.legend.push_back({"mean", kMeanColor});
    const PlotArea a = BeginPlot("##drift_plot", spec, PlotSize(c.layout.plots[0]));
    if (n == 0 || top <= 0) {
      PlotEmptyText(a, r ? "no source to compare with" : "encode to see the drift");
    } else {
      FrameMarks(a, *r, c.model.frame());
      if (mean.size() == size_t(n)) GofSeries(a, *r, mean, kMeanColor);
      if (rms.size() == size_t(n)) GofSeries(a, *r, rms, theme::kPredicted);
      if (int t = HoveredFrame(a, n); t >= 0) {
        ImGui::SetTooltip("frame %d (%s)\nRMS, METRO both ways: %s\nmean vertex distance: %s", t, IsIntra(*r, t) ? "I" : "P",
                          rms.empty() ? "-" : FormatValue(rms[size_t(t)]).c_str(),
                          mean.empty() ? "-" : FormatValue(mean[size_t(t)]).c_str());
        if (ImGui::IsMouseClicked(0)) SeekFrame(c.model.playback, t, n);
      }
    }
    EndPlot(a);
  }
  ImGui::End();
}

void DrawBitsPlot(PanelContext& c) {
  if (BeginFixedWindow("##bits", c.layout.plots[1], ImGuiWindowFlags_NoScrollbar)) {
    const CodingResult* r = c.model.result.get();
    const int n = r ? r->frame_count() : 0;
    double top = 0;
    for (int t = 0; t < n; ++t) top = std::max(top, r->frames[size_t(t)].info.bits / 1000.0);
    PlotSpec spec{"Bits per frame", "frame", "kbit", -0.5, std::max(0.5, n - 0.5), 0, top > 0 ? 1.12 * top : 1, true,
                  {{"I-frame", theme::kIntra}, {"P-frame", theme::kPredicted}}};
    const PlotArea a = BeginPlot("##bits_plot", spec, PlotSize(c.layout.plots[1]));
    if (n == 0) {
      PlotEmptyText(a, "encode to see the rate");
    } else {
      const float half = std::max(1.0f, 0.36f * (a.Map(1, 0).x - a.Map(0, 0).x));
      for (int t = 0; t < n; ++t) {
        const ImVec2 p = a.Map(t, r->frames[size_t(t)].info.bits / 1000.0);
        const ImU32 col = IsIntra(*r, t) ? theme::kIntra : theme::kPredicted;
        a.draw->AddRectFilled({p.x - half, p.y}, {p.x + half, a.max.y}, col);
        if (t == c.model.frame()) a.draw->AddRect({p.x - half - 2, p.y - 2}, {p.x + half + 2, a.max.y}, IM_COL32_WHITE, 0, 0, 1.5f);
      }
      if (int t = HoveredFrame(a, n); t >= 0) {
        const FrameInfo& f = r->frames[size_t(t)].info;
        ImGui::SetTooltip("frame %d (%s)\n%s, %s bpv", t, IsIntra(*r, t) ? "I" : "P", FormatBits(f.bits).c_str(),
                          FormatValue(f.source_vertices ? double(f.bits) / f.source_vertices : 0).c_str());
        if (ImGui::IsMouseClicked(0)) SeekFrame(c.model.playback, t, n);
      }
    }
    EndPlot(a);
  }
  ImGui::End();
}

}  // namespace edmc::studio
