// The menu bar: every action of the studio in one place, with its key, and the worker's
// progress (stage, frame i of F, Cancel) at the right end so it is visible from every panel.
#include <imgui.h>

#include <algorithm>

#include "app/studio/options.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/progress_text.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

void FileMenu(PanelContext& c) {
  if (!ImGui::BeginMenu("File")) return;
  const bool busy = c.worker.busy();
  if (ImGui::MenuItem("Open...", "O", false, !busy)) c.model.show_browser = true;
  if (ImGui::MenuItem("Open bundled CesiumMan", nullptr, false, !busy)) c.requests.open = DefaultSequence();
  ImGui::Separator();
  if (ImGui::MenuItem("Save screenshot", "P")) c.requests.screenshot = true;
  if (ImGui::BeginMenu("Save view as PNG")) {
    for (int v = 0; v < kViewCount; ++v)
      if (ImGui::MenuItem(ViewName(ViewId(v)))) c.requests.view_screenshot = v;
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Record playback (PNG sequence)", nullptr, false, c.model.frame_count() > 0)) c.requests.record = true;
  ImGui::Separator();
  if (ImGui::MenuItem("Quit", "Ctrl+Q")) c.requests.quit = true;
  ImGui::EndMenu();
}

void EncodeMenu(PanelContext& c) {
  if (!ImGui::BeginMenu("Encode")) return;
  const bool busy = c.worker.busy(), open = c.model.sequence != nullptr;
  if (ImGui::MenuItem("Encode", "E", false, !busy && open)) c.requests.encode = true;
  if (ImGui::MenuItem("Rate-distortion sweep", nullptr, false, !busy && open)) c.requests.rd_sweep = true;
  if (ImGui::MenuItem("Cancel", "Esc", false, busy)) c.requests.cancel = true;
  ImGui::EndMenu();
}

void ViewMenu(PanelContext& c) {
  if (!ImGui::BeginMenu("View")) return;
  ViewSettings& v = c.model.view;
  ImGui::MenuItem("Key nodes", "N", &v.show_nodes);
  ImGui::MenuItem("Control regions", "C", &v.show_regions);
  ImGui::MenuItem("Wireframe", "W", &v.wireframe);
  ImGui::MenuItem("Flat shading", "S", &v.flat);
  ImGui::Separator();
  bool sidebar = !c.layout.sidebar.empty();
  if (ImGui::MenuItem("Settings sidebar", "Tab", &sidebar)) c.model.sidebar = sidebar ? 1 : 0;
  if (ImGui::MenuItem("Fit camera", "F")) FitCamera(c.model);
  if (ImGui::MenuItem("Reset camera", "R")) ResetCamera(c.model);
  ImGui::EndMenu();
}

// Right-aligned: what the worker does, or the last message.
void StatusArea(PanelContext& c) {
  const float right = ImGui::GetWindowWidth() - 2 * ImGui::GetStyle().WindowPadding.x - 8;
  if (c.worker.busy()) {
    const std::string text = c.worker.label() + ": " + ProgressText(c.worker.progress());
    const float bar = 180, cancel = ImGui::CalcTextSize("Cancel").x + 16;
    const float x = right - bar - cancel - ImGui::CalcTextSize(text.c_str()).x - 24;
    ImGui::SameLine(std::max(x, ImGui::GetCursorPosX() + 20));
    ImGui::TextUnformatted(text.c_str());
    ImGui::SameLine();
    ImGui::ProgressBar(ProgressFraction(c.worker.progress()), {bar, 0}, "");
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel")) c.requests.cancel = true;
    return;
  }
  if (c.model.messages.empty()) return;
  const Message& m = c.model.messages.back();
  const float w = ImGui::CalcTextSize(m.text.c_str()).x;
  ImGui::SameLine(std::max(right - w, ImGui::GetCursorPosX() + 20));
  ImGui::TextColored(m.error ? theme::kErrorText : theme::kDimText, "%s", m.text.c_str());
}

}  // namespace

void DrawMenuBar(PanelContext& c) {
  if (!ImGui::BeginMainMenuBar()) return;
  ImGui::TextColored({0.35f, 0.80f, 0.97f, 1.0f}, "edmc studio");
  ImGui::Spacing();
  FileMenu(c);
  EncodeMenu(c);
  ViewMenu(c);
  if (ImGui::BeginMenu("Help")) {
    ImGui::MenuItem("Keys and mouse", "H", &c.model.show_help);
    ImGui::EndMenu();
  }
  StatusArea(c);
  ImGui::EndMainMenuBar();
}

}  // namespace edmc::studio
