#include <imgui.h>

#include "app/studio/ui/panels.h"

namespace edmc::studio {

std::string FitText(const std::vector<std::string>& longest_first, float width) {
  for (const std::string& t : longest_first)
    if (ImGui::CalcTextSize(t.c_str()).x <= width) return t;
  return longest_first.empty() ? std::string() : longest_first.back();
}

void SameLineIfFits(float width) {
  ImGui::SameLine();
  if (ImGui::GetContentRegionAvail().x < width) ImGui::NewLine();
}

float CheckboxWidth(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label).x;
}

bool BeginFixedWindow(const char* name, const Rect& r, int extra_flags) {
  ImGui::SetNextWindowPos({r.x, r.y});
  ImGui::SetNextWindowSize({r.w, r.h});
  // Panels never come to the front of each other: they stay in the order they were first drawn
  // (the sidebar last, so on a small window it floats over the views); popups and the browser
  // float above them all.
  const int flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                    ImGuiWindowFlags_NoTitleBar | extra_flags;
  return ImGui::Begin(name, nullptr, flags);
}

}  // namespace edmc::studio
