#include <imgui.h>

#include <algorithm>
#include <cmath>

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

float UnusedWheel() {
  const float wheel = ImGui::GetIO().MouseWheel;
  if (wheel == 0 || !ImGui::IsWindowHovered(ImGuiHoveredFlags_ChildWindows)) return 0;
  const bool at_top = ImGui::GetScrollY() <= 0.5f, at_bottom = ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 0.5f;
  return (wheel > 0 && at_top) || (wheel < 0 && at_bottom) ? wheel : 0;
}

void ScrollByWheel(float wheel) {
  if (wheel == 0 || ImGui::GetScrollMaxY() <= 0) return;
  // ImGui 1.86's step: five lines, at most two thirds of the window.
  const float step = std::floor(std::min(5 * ImGui::GetFontSize(), 0.67f * ImGui::GetWindowHeight()));
  ImGui::SetScrollY(std::clamp(ImGui::GetScrollY() - wheel * step, 0.0f, ImGui::GetScrollMaxY()));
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
