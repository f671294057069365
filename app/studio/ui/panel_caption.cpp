// The presentation layout's caption, in large type, the same in the window and in a video: for
// the shown run (and B while comparing) its settings, its rate, how many times smaller than
// Draco all-intra it is (caption.h: the Draco demo's pairing, else Draco at the same qp, which
// the studio makes when it is missing), and its error relative to the bbox diagonal. When a
// line is too long its wording shrinks; the figures never go (bpvf, the ratio, RMSE), and at
// worst the type does.
#include <imgui.h>

#include <cstdio>
#include <string>
#include <vector>

#include "app/studio/caption.h"
#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

void DrawCaption(PanelContext& c) {
  const Rect& r = c.layout.caption;
  if (r.empty()) return;
  if (BeginFixedWindow("##caption", r, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoInputs)) {
    Model& m = c.model;
    ImGui::PushFont(LargeFont());
    std::vector<std::vector<std::string>> lines = CaptionLines(m);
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
    m.caption_shown.clear();
    for (const auto& options : lines) {
      const std::string text = FitText(options, room);
      m.caption_shown.push_back(text);  // what --report says the caption says
      d->AddText(ImGui::GetFont(), ImGui::GetFontSize(), {r.x + 20, y}, col, text.c_str());
      y += line + 4;
    }
    ImGui::SetWindowFontScale(1);
    ImGui::PopFont();
  }
  ImGui::End();
}

}  // namespace edmc::studio
