#include "app/studio/ui/theme.h"

#include <filesystem>

namespace edmc::studio {

namespace {

ImFont* g_large_font = nullptr;

void Colors(ImGuiStyle& s) {
  ImVec4* c = s.Colors;
  const ImVec4 bg{0.105f, 0.110f, 0.122f, 1.0f};
  const ImVec4 panel{0.135f, 0.141f, 0.155f, 1.0f};
  const ImVec4 frame{0.190f, 0.198f, 0.216f, 1.0f};
  const ImVec4 accent{0.15f, 0.62f, 0.80f, 1.0f};
  c[ImGuiCol_Text] = {0.87f, 0.88f, 0.89f, 1.0f};
  c[ImGuiCol_TextDisabled] = theme::kDimText;
  c[ImGuiCol_WindowBg] = panel;
  c[ImGuiCol_ChildBg] = {0, 0, 0, 0};
  c[ImGuiCol_PopupBg] = {0.12f, 0.125f, 0.137f, 0.98f};
  c[ImGuiCol_Border] = {0.26f, 0.27f, 0.29f, 1.0f};
  c[ImGuiCol_FrameBg] = frame;
  c[ImGuiCol_FrameBgHovered] = {0.235f, 0.245f, 0.267f, 1.0f};
  c[ImGuiCol_FrameBgActive] = {0.27f, 0.28f, 0.30f, 1.0f};
  c[ImGuiCol_TitleBg] = bg;
  c[ImGuiCol_TitleBgActive] = bg;
  c[ImGuiCol_MenuBarBg] = bg;
  c[ImGuiCol_ScrollbarBg] = {0, 0, 0, 0};
  c[ImGuiCol_CheckMark] = {0.35f, 0.80f, 0.97f, 1.0f};
  c[ImGuiCol_SliderGrab] = accent;
  c[ImGuiCol_SliderGrabActive] = {0.35f, 0.80f, 0.97f, 1.0f};
  c[ImGuiCol_Button] = {0.21f, 0.22f, 0.24f, 1.0f};
  c[ImGuiCol_ButtonHovered] = {0.26f, 0.36f, 0.43f, 1.0f};
  c[ImGuiCol_ButtonActive] = accent;
  c[ImGuiCol_Header] = {0.19f, 0.20f, 0.22f, 1.0f};
  c[ImGuiCol_HeaderHovered] = {0.24f, 0.30f, 0.35f, 1.0f};
  c[ImGuiCol_HeaderActive] = {0.22f, 0.40f, 0.50f, 1.0f};
  c[ImGuiCol_Separator] = c[ImGuiCol_Border];
  c[ImGuiCol_PlotHistogram] = accent;
  c[ImGuiCol_TableHeaderBg] = frame;
  c[ImGuiCol_TableRowBgAlt] = {1, 1, 1, 0.025f};
  c[ImGuiCol_ModalWindowDimBg] = {0, 0, 0, 0.45f};
}

}  // namespace

const char* SetupStudioStyle(bool ttf, float size) {
  ImGuiStyle& s = ImGui::GetStyle();
  s = ImGuiStyle();
  s.WindowPadding = {10, 8};
  s.FramePadding = {7, 4};
  s.ItemSpacing = {8, 6};
  s.ItemInnerSpacing = {6, 4};
  s.ScrollbarSize = 11;
  s.GrabMinSize = 9;
  s.WindowBorderSize = 1;
  s.FrameBorderSize = 0;
  s.WindowRounding = 0;
  s.ChildRounding = 3;
  s.FrameRounding = 3;
  s.PopupRounding = 3;
  s.GrabRounding = 3;
  s.ScrollbarRounding = 3;
  s.TabRounding = 3;
  Colors(s);

  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is computed, nothing to persist
  io.Fonts->Clear();
  g_large_font = nullptr;
  const char* path = EDMC_UI_FONT;
  if (ttf && path[0] != '\0' && std::filesystem::exists(path)) {
    ImFontConfig config;
    config.OversampleH = 2;
    if (io.Fonts->AddFontFromFileTTF(path, size, &config) != nullptr) {
      g_large_font = io.Fonts->AddFontFromFileTTF(path, 2 * size, &config);
      return "DejaVu Sans";
    }
  }
  io.Fonts->AddFontDefault();
  ImFontConfig big;
  big.SizePixels = 26;  // ProggyClean scaled: blocky, but only tests and font-less machines see it
  g_large_font = io.Fonts->AddFontDefault(&big);
  return "ProggyClean";
}

ImFont* LargeFont() { return g_large_font ? g_large_font : ImGui::GetFont(); }

}  // namespace edmc::studio
