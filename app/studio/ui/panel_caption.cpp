// The presentation layout's caption, in large type, the same in the window and in a video: for
// the shown run (and B while comparing) its settings, its rate, how many times smaller than
// Draco all-intra at the same qp it is (the studio makes that Draco run when it is missing),
// and its error relative to the bbox diagonal. A Draco run compared with a deformation run (the
// equal-rate demo) says how its error compares at its rate. When a line is too long its wording
// shrinks; the figures never go (bpvf, the ratio, RMSE), and at worst the type does.
#include <imgui.h>

#include <cstdio>
#include <string>
#include <vector>

#include "app/studio/controller.h"
#include "app/studio/jobs.h"
#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

std::string Ratio(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, x >= 10 ? "%.0fx" : "%.1fx", x);
  return buf;
}

// The line of run `r` (with the other run of a comparison, or null), longest wording first.
std::vector<std::string> CaptionOf(const Model& m, const Run& r, const Run* other, const std::string& tag) {
  const std::string name = DescribeSettings(r.settings);
  const std::string short_name = r.intra() ? name : name.substr(0, name.find(", qp"));
  const std::string bpvf = FormatValue(r.bpvf) + " bpvf";
  const std::string rmse = r.evaluated ? "RMSE " + FormatPercent(r.rmse_over_diag) + " of diag" : "";
  const std::string rmse_short = r.evaluated ? "RMSE " + FormatPercent(r.rmse_over_diag) : "";
  std::string ratio_long, ratio_short;
  if (const Run* draco = m.runs.Find(DracoRunAt(m, r.settings.iframe.qp)); draco && !r.intra() && r.bpvf > 0) {
    ratio_short = Ratio(draco->bpvf / r.bpvf) + " smaller than Draco";
    ratio_long = ratio_short + " qp " + std::to_string(r.settings.iframe.qp) + " (" + FormatValue(draco->bpvf) + " bpvf)";
  }
  // Draco beside a deformation run at (nearly) its rate: how much more error for the same bits.
  if (r.intra() && other && !other->intra() && other->evaluated && r.evaluated && other->rmse > 0) {
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.0f %%", 100 * r.bpvf / other->bpvf);
    ratio_short = Ratio(r.rmse / other->rmse) + " the error at " + rate + " of the rate";
    ratio_long = ratio_short;
  }
  auto line = [&](const std::string& who, const std::string& ratio, const std::string& error) {
    std::string out = tag + who + ":   " + bpvf;
    if (!ratio.empty()) out += ",   " + ratio;
    if (!error.empty()) out += ",   " + error;
    return out;
  };
  return {line(name, ratio_long, rmse), line(name, ratio_short, rmse), line(short_name, ratio_short, rmse),
          line(short_name, ratio_short, rmse_short), line(r.intra() ? "Draco" : "edmc", ratio_short, rmse_short)};
}

}  // namespace

void DrawCaption(PanelContext& c) {
  const Rect& r = c.layout.caption;
  if (r.empty()) return;
  if (BeginFixedWindow("##caption", r, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoInputs)) {
    const Model& m = c.model;
    ImGui::PushFont(LargeFont());
    const Run* a = m.runs.Find(m.runs.a);
    const Run* b = m.comparing() ? m.runs.Find(m.runs.b) : nullptr;
    std::vector<std::vector<std::string>> lines;
    if (a) lines.push_back(CaptionOf(m, *a, b, b ? "A  " : ""));
    if (b) lines.push_back(CaptionOf(m, *b, a, "B  "));
    ImU32 col = theme::kText;
    if (lines.empty()) {
      lines.push_back({m.sequence ? m.sequence->name + ": encode (E) to see the codec" : "edmc"});
      col = theme::kTextDim;
    }
    // The longest wording that fits; if even the shortest does not, smaller type for all lines.
    const float room = r.w - 40;
    float scale = 1;
    for (const auto& options : lines) scale = std::min(scale, room / std::max(1.0f, ImGui::CalcTextSize(options.back().c_str()).x));
    scale = std::max(0.55f, scale);
    ImGui::SetWindowFontScale(scale);
    ImDrawList* d = ImGui::GetWindowDrawList();
    const float line = ImGui::GetTextLineHeight();
    float y = r.y + 0.5f * (r.h - float(lines.size()) * (line + 4));
    for (const auto& options : lines) {
      const std::string text = FitText(options, room);
      d->AddText(ImGui::GetFont(), ImGui::GetFontSize(), {r.x + 20, y}, col, text.c_str());
      y += line + 4;
    }
    ImGui::SetWindowFontScale(1);
    ImGui::PopFont();
  }
  ImGui::End();
}

}  // namespace edmc::studio
