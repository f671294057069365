// The menu bar: every action of the studio in one place, with its key, and the worker's
// progress (stage, frame i of F, Cancel) at the right end so it is visible from every panel.
#include <imgui.h>

#include <algorithm>
#include <numbers>

#include "app/studio/options.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/progress_text.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

void ApplyCameraPreset(Model& m, CameraPreset preset) {
  constexpr float kPi = std::numbers::pi_v<float>;
  float yaw = m.front_yaw, pitch = 0.08f;
  switch (preset) {
    case CameraPreset::kFront: break;
    case CameraPreset::kSide: yaw += 0.5f * kPi; break;
    case CameraPreset::kTop: pitch = 0.5f * kPi; break;  // clamped to 89 degrees
    case CameraPreset::kThreeQuarter: yaw += 0.6f, pitch = 0.3f; break;
  }
  m.camera.set_orbit(yaw, pitch, m.camera.distance());
  FitCamera(m);
}

namespace {

void RecentMenu(PanelContext& c, bool busy) {
  if (!ImGui::BeginMenu("Open recent", !c.model.recent.empty())) return;
  for (const std::string& path : c.model.recent)
    if (ImGui::MenuItem(path.c_str(), nullptr, false, !busy)) c.requests.open = path;
  ImGui::EndMenu();
}

void FileMenu(PanelContext& c) {
  if (!ImGui::BeginMenu("File")) return;
  const bool busy = c.worker.busy();
  if (ImGui::MenuItem("Open...", "O", false, !busy)) c.model.show_browser = true;
  RecentMenu(c, busy);
  if (ImGui::MenuItem("Open bundled CesiumMan", nullptr, false, !busy)) c.requests.open = DefaultSequence();
  ImGui::Separator();
  if (ImGui::MenuItem("Save screenshot", "P")) c.requests.screenshot = true;
  if (ImGui::BeginMenu("Save view as PNG")) {
    for (int v = 0; v < kViewCount; ++v)
      if (ImGui::MenuItem(ViewName(ViewId(v)))) c.requests.view_screenshot = v;
    ImGui::EndMenu();
  }
  const bool frames = c.model.frame_count() > 0;
  if (ImGui::MenuItem("Export video of playback (MP4)", nullptr, false, frames)) c.requests.video = true;
  if (ImGui::MenuItem("Export turntable video (MP4)", nullptr, false, frames)) c.requests.turntable_video = true;
  if (ImGui::MenuItem("Record playback (PNG sequence)", nullptr, false, frames)) c.requests.record = true;
  if (ImGui::MenuItem("Export runs as CSV", nullptr, false, !c.model.runs.runs.empty())) c.requests.export_runs = true;
  if (ImGui::MenuItem("Export key nodes as CSV", nullptr, false, c.model.overlay() != nullptr)) c.requests.export_nodes = true;
  ImGui::Separator();
  if (ImGui::MenuItem("Quit", "Ctrl+Q")) c.requests.quit = true;
  ImGui::EndMenu();
}

void EncodeMenu(PanelContext& c) {
  if (!ImGui::BeginMenu("Encode")) return;
  const bool busy = c.worker.busy(), open = c.model.sequence != nullptr;
  if (ImGui::MenuItem("Encode", "E", false, !busy && open)) c.requests.encode = true;
  if (ImGui::MenuItem("Rate-distortion sweep", nullptr, false, !busy && open)) {
    c.model.rd.fixed_structure = false;
    c.requests.rd_sweep = true;
  }
  // Node counts compared without the I/P decision moving the GoFs (their own RD curve).
  if (ImGui::MenuItem("Rate-distortion sweep, fixed GoFs", nullptr, false, !busy && open)) {
    c.model.rd.fixed_structure = true;
    c.requests.rd_sweep = true;
  }
  if (ImGui::MenuItem("Draco reference at A's qp", nullptr, false, !busy && open && c.model.result))
    c.requests.draco_reference = true;
  if (ImGui::MenuItem("Draco at A's quality, compared", nullptr, false, !busy && open && c.model.result))
    c.requests.equal_quality_draco = true;
  if (ImGui::MenuItem("Draco at A's rate, compared", nullptr, false, !busy && open && c.model.result))
    c.requests.equal_rate_draco = true;
  if (ImGui::MenuItem("Re-run A and B with fixed GoFs", nullptr, false, !busy && open && c.model.comparing()))
    c.requests.fixed_rerun = true;
  if (ImGui::MenuItem("Cancel", "Esc", false, busy)) c.requests.cancel = true;
  ImGui::EndMenu();
}

void ViewMenu(PanelContext& c) {
  if (!ImGui::BeginMenu("View")) return;
  ViewSettings& v = c.model.view;
  ImGui::MenuItem("Key nodes", "N", &v.show_nodes);
  ImGui::MenuItem("Control regions", "C", &v.show_regions);
  ImGui::MenuItem("Faces by origin", "U", &v.face_origin);
  ImGui::MenuItem("Wireframe", "W", &v.wireframe);
  ImGui::MenuItem("Flat shading", "S", &v.flat);
  ImGui::Separator();
  bool compare = c.model.compare.on;
  if (ImGui::MenuItem("Compare A/B", "V", &compare)) c.model.SetCompare(compare);
  ImGui::MenuItem("Flip A/B (one at a time)", "B", &c.model.compare.flip, c.model.comparing());
  ImGui::MenuItem("Presentation layout", "D", &c.model.present);
  ImGui::MenuItem("Turntable", "T", &c.model.turntable);
  if (ImGui::BeginMenu("Camera")) {
    for (int p = 0; p < 4; ++p) {
      const std::string key = std::to_string(p + 1);
      if (ImGui::MenuItem(CameraPresetName(CameraPreset(p)), key.c_str())) ApplyCameraPreset(c.model, CameraPreset(p));
    }
    ImGui::EndMenu();
  }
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
    // Longest first: the whole progress text, then shorter ones; the time left stays longest.
    std::vector<std::string> texts = JobProgressTexts(c.worker);
    texts.insert(texts.begin() + 1, JobStageText(c.worker));
    texts.push_back(c.worker.label());
    std::stable_sort(texts.begin(), texts.end(), [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
    const float bar = 180, cancel = ImGui::CalcTextSize("Cancel").x + 16;
    const float room = right - ImGui::GetCursorPosX() - 20 - bar - cancel - 24;
    const std::string text = FitText(texts, room);
    const float x = right - bar - cancel - ImGui::CalcTextSize(text.c_str()).x - 24;
    ImGui::SameLine(std::max(x, ImGui::GetCursorPosX() + 20));
    ImGui::TextUnformatted(text.c_str());
    ImGui::SameLine();
    ImGui::ProgressBar(JobFraction(c.worker), {bar, 0}, "");
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel")) c.requests.cancel = true;
    return;
  }
  if (c.model.messages.empty()) return;
  const Message& m = c.model.messages.back();
  // A long message is cut at the window's edge; the whole of it is under Messages.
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
