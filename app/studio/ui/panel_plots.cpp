// Per-frame plots: the error of each reconstructed frame (drift: it grows along a GoF, since
// prediction error is never sent, and drops at the next I-frame) and the bits each frame costs,
// P-frames split into motion (R, T), displacement (residual, refinement) and patch (patch,
// deleted faces), stacked, as `edmc info` splits them.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "app/common/bits_split.h"
#include "app/studio/frame_queries.h"
#include "app/studio/model_queries.h"
#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/plot.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

constexpr ImU32 kMeanColor = IM_COL32(150, 200, 120, 255);

bool IsIntra(const CodingResult& r, int t) { return r.frames[size_t(t)].info.type == format::FrameType::kIntra; }

// The mean of the heatmap's per-vertex distances in both directions (decoded -> source on M'_t,
// source -> decoded on M_t). It is not METRO's measure: METRO samples the surfaces by area,
// vertices crowd where a reconstruction is refined or torn, so this mean can pass the RMS there
// (dancer frames 8-9 did with the decoded direction alone). Both directions bring it nearer.
double MeanVertexError(const CodingResult& r, int t) {
  double s = 0;
  size_t n = 0;
  for (float e : r.frames[size_t(t)].vertex_error)
    if (std::isfinite(e)) s += e, ++n;
  if (size_t(t) < r.source_error.size())
    for (float e : r.source_error[size_t(t)])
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
void GofSeries(const PlotArea& a, const CodingResult& r, std::vector<double> y, ImU32 col, ImU32 intra_col = theme::kIntra) {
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
    a.draw->AddCircleFilled(a.Map(t, y[size_t(t)]), 3.0f, IsIntra(r, t) ? intra_col : col);
}

int HoveredFrame(const PlotArea& a, int count) {
  if (!a.hovered) return -1;
  return std::clamp(int(std::lround(a.XAt(ImGui::GetIO().MousePos.x))), 0, count - 1);
}

ImVec2 PlotSize(const Rect& r) { return {r.w - 2 * ImGui::GetStyle().WindowPadding.x, r.h - 2 * ImGui::GetStyle().WindowPadding.y}; }

}  // namespace

// The drift series of one result: the symmetric METRO RMS per frame, and the mean vertex
// distance (only without a comparison, to keep two runs readable).
struct DriftSeries {
  std::vector<double> rms, mean;
  double top = 0;
};
// `unit`: scene units to the plot's (100 / diagonal: % of the diagonal).
DriftSeries DriftOf(const CodingResult* r, bool with_mean, double unit) {
  DriftSeries d;
  for (int t = 0; r && t < r->frame_count(); ++t) {
    if (r->evaluated) d.rms.push_back(unit * r->frame_errors[size_t(t)].rms_sym), d.top = std::max(d.top, d.rms.back());
    if (with_mean && !r->frames[size_t(t)].vertex_error.empty())
      d.mean.push_back(unit * MeanVertexError(*r, t)), d.top = std::max(d.top, d.mean.back());
  }
  return d;
}

void DrawDriftPlot(PanelContext& c) {
  if (BeginFixedWindow("##drift", c.layout.plots[0], ImGuiWindowFlags_NoScrollbar)) {
    const Model& m = c.model;
    const CodingResult* r = m.result.get();
    const CodingResult* rb = m.comparing() ? m.result_b.get() : nullptr;
    const int n = m.frame_count();
    // One unit in every panel: % of the bbox diagonal.
    const double unit = m.diag() > 0 ? 100 / m.diag() : 1;
    const DriftSeries da = DriftOf(r, !rb, unit), db = DriftOf(rb, false, unit);
    const double top = std::max(da.top, db.top);
    // The axis follows the data (a locked heatmap top far above it would squeeze both curves
    // into the bottom); the locked top is marked as a line when it is in range.
    const double y1 = top > 0 ? 1.12 * top : 1;
    PlotSpec spec{"Error per frame (drift)", "frame", m.diag() > 0 ? "% of diag" : "scene units", -0.5, std::max(0.5, n - 0.5), 0, y1, true, {}};
    if (rb) {
      spec.legend = {{"RMS A", theme::kPredicted}, {"RMS B", theme::kRunB}};
    } else {
      if (!da.rms.empty()) spec.legend.push_back({"RMS", theme::kPredicted});
      if (!da.mean.empty()) spec.legend.push_back({"vertex mean", kMeanColor});
    }
    const PlotArea a = BeginPlot("##drift_plot", spec, PlotSize(c.layout.plots[0]));
    if (n == 0 || top <= 0) {
      PlotEmptyText(a, r ? "no source to compare with" : "encode to see the drift");
    } else {
      FrameMarks(a, *r, m.frame());
      if (HeatLocked(m) && unit * LockedTop(m) < a.y1) {  // where the heatmap's colours saturate
        const float y = a.Map(0, unit * LockedTop(m)).y;
        for (float x = a.min.x; x < a.max.x; x += 8) a.draw->AddLine({x, y}, {std::min(x + 4, a.max.x), y}, theme::kTextDim);
      }
      if (da.mean.size() == size_t(r->frame_count())) GofSeries(a, *r, da.mean, kMeanColor);
      if (da.rms.size() == size_t(r->frame_count())) GofSeries(a, *r, da.rms, theme::kPredicted);
      // B's I-frames in B's colour: a Draco run is all I-frames, and A's are orange.
      if (rb && db.rms.size() == size_t(rb->frame_count())) GofSeries(a, *rb, db.rms, theme::kRunB, theme::kRunB);
      if (int t = HoveredFrame(a, n); t >= 0) {
        auto at = [t](const std::vector<double>& v) { return size_t(t) < v.size() ? FormatValue(v[size_t(t)]) : std::string("-"); };
        if (rb)
          ImGui::SetTooltip("frame %d\nRMS A: %s\nRMS B: %s", t, at(da.rms).c_str(), at(db.rms).c_str());
        else
          ImGui::SetTooltip("frame %d (%s)\nRMS, METRO both ways: %s\nvertex mean, both ways: %s\n(vertices, not area: it can pass the RMS where they crowd)", t,
                            t < r->frame_count() && IsIntra(*r, t) ? "I" : "P", at(da.rms).c_str(), at(da.mean).c_str());
        if (ImGui::IsMouseClicked(0)) SeekFrame(c.model.playback, t, n);
      }
    }
    EndPlot(a);
  }
  ImGui::End();
}

namespace {

// "motion 1.2 kbit (0.5 bpv)": one part of a frame's bits for the tooltip.
std::string BitsPart(const char* name, uint64_t bits, double vertices) {
  return std::string(name) + " " + FormatBits(bits) + " (" + FormatValue(double(bits) / vertices) + " bpv)";
}

void BitsTooltip(const CodingResult& r, int t) {
  const FrameInfo& f = r.frames[size_t(t)].info;
  const BitsSplit split = SplitBits(f);
  const double v = f.source_vertices ? double(f.source_vertices) : 1.0;
  std::string parts;  // appended, not "\n" + ...: GCC 12 warns on that (a -Wrestrict false positive)
  auto line = [&](const char* name, uint64_t bits) { parts.append("\n").append(BitsPart(name, bits, v)); };
  if (split.residual > 0 || split.patch > 0) line("motion", split.motion), line("displacement", split.residual);
  if (split.patch > 0) line("patch", split.patch);
  ImGui::SetTooltip("frame %d (%s)\n%s, %s bpv%s", t, IsIntra(r, t) ? "I" : "P", FormatBits(f.bits).c_str(),
                    FormatValue(double(f.bits) / v).c_str(), parts.c_str());
}

// One frame's bar from the axis up: motion in the frame type's colour, displacement and patch
// stacked on it (its top is the frame's bits).
void BitsBarAt(const PlotArea& a, const CodingResult& r, int t, float x0, float x1) {
  const BitsBar bar = BitsBarOf(r.frames[size_t(t)].info);
  const float motion = a.Map(t, bar.motion_top).y, disp = a.Map(t, bar.displacement_top).y, top = a.Map(t, bar.patch_top).y;
  a.draw->AddRectFilled({x0, motion}, {x1, a.max.y}, IsIntra(r, t) ? theme::kIntra : theme::kPredicted);
  if (motion > disp) a.draw->AddRectFilled({x0, disp}, {x1, motion}, theme::kResidual);
  if (disp > top) a.draw->AddRectFilled({x0, top}, {x1, disp}, theme::kPatch);
}

}  // namespace

void DrawBitsPlot(PanelContext& c) {
  if (BeginFixedWindow("##bits", c.layout.plots[1], ImGuiWindowFlags_NoScrollbar)) {
    const CodingResult* r = c.model.result.get();
    const int n = r ? r->frame_count() : 0;
    double top = 0;
    const CodingResult* rb = c.model.comparing() ? c.model.result_b.get() : nullptr;
    for (int t = 0; t < n; ++t) top = std::max(top, r->frames[size_t(t)].info.bits / 1000.0);
    for (int t = 0; rb && t < rb->frame_count(); ++t) top = std::max(top, rb->frames[size_t(t)].info.bits / 1000.0);
    bool displacement = false, patch = false;
    for (int t = 0; t < n; ++t) {
      const BitsSplit s = SplitBits(r->frames[size_t(t)].info);
      displacement |= s.residual > 0, patch |= s.patch > 0;
    }
    const bool split = displacement || patch;
    PlotSpec spec{"Bits per frame", "frame", "kbit", -0.5, std::max(0.5, n - 0.5), 0, top > 0 ? 1.12 * top : 1, true,
                  {{"I-frame", theme::kIntra}, {split ? "motion" : "P-frame", theme::kPredicted}}};
    if (displacement) spec.legend.push_back({"displacement", theme::kResidual});
    if (patch) spec.legend.push_back({"patch", theme::kPatch});
    if (rb) spec.legend.push_back({"B", theme::kRunB});
    spec.legend_outside = true;  // in a corner it sat on the tallest bars
    const PlotArea a = BeginPlot("##bits_plot", spec, PlotSize(c.layout.plots[1]));
    if (n == 0) {
      PlotEmptyText(a, "encode to see the rate");
    } else {
      const float cell = a.Map(1, 0).x - a.Map(0, 0).x, half = std::max(1.0f, 0.36f * cell);
      // Comparing: A's bar on the left half of each frame, B's (magenta) on the right.
      const float w = rb ? half : 2 * half, shift = rb ? -0.5f * half : 0;
      for (int t = 0; t < n; ++t) {
        const ImVec2 p = a.Map(t, r->frames[size_t(t)].info.bits / 1000.0);
        BitsBarAt(a, *r, t, p.x + shift - 0.5f * w, p.x + shift + 0.5f * w);
        if (rb && t < rb->frame_count()) {
          const ImVec2 q = a.Map(t, rb->frames[size_t(t)].info.bits / 1000.0);
          a.draw->AddRectFilled({q.x, q.y}, {q.x + w, a.max.y}, theme::kRunB);
        }
        if (t == c.model.frame()) a.draw->AddRect({p.x - half - 2, p.y - 2}, {p.x + half + 2, a.max.y}, IM_COL32_WHITE, 0, 0, 1.5f);
      }
      if (int t = HoveredFrame(a, n); t >= 0) {
        BitsTooltip(*r, t);
        if (ImGui::IsMouseClicked(0)) SeekFrame(c.model.playback, t, n);
      }
    }
    EndPlot(a);
  }
  ImGui::End();
}

}  // namespace edmc::studio
