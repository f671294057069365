// The presentation layout's caption, in large type: for the shown run (and B while comparing)
// its rate, how many times smaller than Draco all-intra at the same qp it is (when that Draco
// run is in the run list), and its error relative to the bbox diagonal.
#include <imgui.h>

#include <cstdio>
#include <string>

#include "app/studio/controller.h"
#include "app/studio/jobs.h"
#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

std::string CaptionOf(const Model& m, const Run& r) {
  char buf[96];
  // The settings, not a stream's file name: the audience wants to know what was coded how.
  std::string text = DescribeSettings(r.settings) + "   " + FormatValue(r.bpvf) + " bpvf";
  if (const Run* draco = m.runs.Find(DracoRunAt(m, r.settings.iframe.qp)); draco && !r.intra() && r.bpvf > 0) {
    std::snprintf(buf, sizeof buf, "   %.1fx smaller than Draco (%s bpvf)", draco->bpvf / r.bpvf, FormatValue(draco->bpvf).c_str());
    text += buf;
  }
  if (r.evaluated) text += "   RMSE " + FormatPercent(r.rmse_over_diag) + " of diag";
  return text;
}

}  // namespace

void DrawCaption(PanelContext& c) {
  const Rect& r = c.layout.caption;
  if (r.empty()) return;
  if (BeginFixedWindow("##caption", r, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoInputs)) {
    const Model& m = c.model;
    ImGui::PushFont(LargeFont());
    std::vector<std::pair<std::string, ImU32>> lines;
    if (const Run* a = m.runs.Find(m.runs.a)) lines.push_back({(m.comparing() ? "A  " : "") + CaptionOf(m, *a), theme::kText});
    if (const Run* b = m.comparing() ? m.runs.Find(m.runs.b) : nullptr) lines.push_back({"B  " + CaptionOf(m, *b), theme::kText});
    if (lines.empty()) lines.push_back({m.sequence ? m.sequence->name + ": encode (E) to see the codec" : "edmc", theme::kTextDim});
    ImDrawList* d = ImGui::GetWindowDrawList();
    const float line = ImGui::GetTextLineHeight();
    float y = r.y + 0.5f * (r.h - float(lines.size()) * (line + 4));
    for (const auto& [text, col] : lines) {
      // Shrink to fit: drop the trailing parts a narrow window has no room for.
      std::string t = text;
      while (ImGui::CalcTextSize(t.c_str()).x > r.w - 40 && t.rfind("   ") != std::string::npos) t.resize(t.rfind("   "));
      d->AddText({r.x + 20, y}, col, t.c_str());
      y += line + 4;
    }
    ImGui::PopFont();
  }
  ImGui::End();
}

}  // namespace edmc::studio
