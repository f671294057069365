// The keys of the studio (one table, shown by the help overlay and handled here, so the two
// cannot disagree) and the help overlay itself (H).
#include <imgui.h>

#include <algorithm>

#include "app/studio/options.h"
#include "app/studio/focus.h"
#include "app/studio/frame_queries.h"
#include "app/studio/ui/keys.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

struct KeyHelp {
  const char* keys;
  const char* what;
};

constexpr KeyHelp kKeys[] = {
    {"Space", "play / pause"},
    {"Left / Right", "previous / next frame (pauses)"},
    {"Home / End", "first / last frame"},
    {"L", "loop on / off"},
    {"- / +", "slower / faster playback"},
    {"E", "encode with the encoder panel's settings (a new run)"},
    {"V", "compare runs A and B (decoded and error views split A | B)"},
    {"B", "flip: show A or B at full size, one key to switch"},
    {"G / Shift+G", "go to the worst frame of the sequence / of this GoF"},
    {"]", "select the next worse control region (worst first) and turn the camera to it"},
    {"Z", "go to the worst point of this frame (either direction), marked in every view"},
    {". (or keypad .)", "frame the selection: the selected region, else the worst point"},
    {"I", "error direction: on the decoded mesh / on the source / both side by side"},
    {"M", "comparing: A - B error view instead of B's heatmap (blue: A better, red: B)"},
    {"1 2 3 4", "camera: front, side, top, three-quarter"},
    {"T", "turntable on / off"},
    {"D", "presentation layout (Esc leaves it)"},
    {"Esc", "cancel the job; else close help, leave presentation, clear the selection"},
    {"N", "key nodes on / off"},
    {"C", "control regions (tint by dominant node)"},
    {"K", "colour key nodes by their ADMM removal cost"},
    {"X", "show the prediction before / after the residuals (view and heatmap)"},
    {"U", "decoded faces by origin (refined, patch) and the frame's deleted faces"},
    {"W", "wireframe"},
    {"S", "flat / smooth shading"},
    {"F", "fit the sequence in view (keeps the direction)"},
    {"R", "reset the camera (facing the person)"},
    {"O", "open a sequence or .edm (file browser)"},
    {"P", "save a screenshot of the window (PNG)"},
    {"Tab", "show / hide the settings sidebar"},
    {"H or F1", "this help"},
    {"Ctrl+Q", "quit"},
};

constexpr KeyHelp kMouse[] = {
    {"left drag", "rotate (all views share one camera; a drag across a view turns half a turn)"},
    {"right / middle drag, Shift+left", "pan"},
    {"wheel", "zoom toward the cursor"},
    {"double click", "fit the camera"},
    {"hover a node", "its index and control region (decoded view)"},
    {"click a node / empty space", "select it / clear the selection"},
    {"drop a folder or file", "open it (sequence or .edm)"},
};

void Table(const char* id, const KeyHelp* rows, size_t n) {
  if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) return;
  for (size_t i = 0; i < n; ++i) {
    ImGui::TableNextColumn();
    ImGui::TextColored({0.35f, 0.80f, 0.97f, 1.0f}, "%s", rows[i].keys);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(rows[i].what);
  }
  ImGui::EndTable();
}

bool Pressed(int key, bool repeat = false) { return ImGui::IsKeyPressed(key, repeat); }

void ViewKeys(Model& m) {
  if (Pressed('N')) m.view.show_nodes = !m.view.show_nodes;
  if (Pressed('C')) m.view.show_regions = !m.view.show_regions;
  if (Pressed('K')) m.view.nodes_by_cost = !m.view.nodes_by_cost;
  if (Pressed('X')) ToggleBeforeResidual(m.view);
  if (Pressed('U')) m.view.face_origin = !m.view.face_origin;
  if (Pressed('W')) m.view.wireframe = !m.view.wireframe;
  if (Pressed('S')) m.view.flat = !m.view.flat;
  if (Pressed('F')) FitCamera(m);
  if (Pressed('R')) ResetCamera(m);
}

void PlaybackKeys(Model& m) {
  const int n = m.frame_count();
  if (Pressed(keys::kSpace)) TogglePlay(m.playback, n);
  if (Pressed(keys::kLeft, true)) StepFrame(m.playback, -1, n);
  if (Pressed(keys::kRight, true)) StepFrame(m.playback, 1, n);
  if (Pressed(keys::kHome)) StepFrame(m.playback, -n, n);
  if (Pressed(keys::kEnd)) StepFrame(m.playback, n, n);
  if (Pressed('L')) m.playback.loop = !m.playback.loop;
  if (Pressed(keys::kMinus, true) || Pressed(keys::kKeypadSubtract, true)) ScaleSpeed(m.playback, 1 / 1.25f);
  if (Pressed(keys::kEqual, true) || Pressed(keys::kKeypadAdd, true)) ScaleSpeed(m.playback, 1.25f);
}

// A/B, drift jumps, camera presets, turntable and the presentation layout.
void CompareKeys(Model& m) {
  if (Pressed('V')) m.SetCompare(!m.compare.on);
  if (Pressed('B') && m.comparing()) {
    // From side by side, B first shows B alone; then it switches between the two.
    if (!m.compare.flip) m.compare.flip = true, m.compare.show_b = true;
    else m.compare.show_b = !m.compare.show_b;
  }
  if (Pressed('G')) GoToWorstFrame(m, ImGui::GetIO().KeyShift);
  if (Pressed(keys::kRightBracket, true)) SelectNextWorseRegion(m);
  if (Pressed('Z')) FocusWorstPoint(m);
  if (Pressed(keys::kPeriod) || Pressed(keys::kKeypadDecimal)) FrameSelection(m);
  if (Pressed('M') && m.comparing()) {
    m.view.ab_diff = !m.view.ab_diff;
    const EncodedFrame *a = m.coded_frame(0), *b = m.coded_frame(1);
    const bool any_p = (a && a->info.type != format::FrameType::kIntra) || (b && b->info.type != format::FrameType::kIntra);
    if (m.view.ab_diff && !any_p) OpenOnWorstPFrame(m);  // an I-frame both share is grey
  }
  if (Pressed('I')) m.view.error_side = ErrorSide((int(m.view.error_side) + 1) % 3);
  for (int p = 0; p < 4; ++p)
    if (Pressed('1' + p)) ApplyCameraPreset(m, CameraPreset(p));
  if (Pressed('T')) m.turntable = !m.turntable;
  if (Pressed('D')) m.present = !m.present;
}

}  // namespace

void HandleShortcuts(PanelContext& c) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;  // typing a path or a number
  Model& m = c.model;
  if (io.KeyCtrl) {
    if (Pressed('Q')) c.requests.quit = true;
    return;
  }
  PlaybackKeys(m);
  ViewKeys(m);
  CompareKeys(m);
  if (Pressed('E') && !c.worker.busy() && m.sequence) c.requests.encode = true;
  if (Pressed('O')) m.show_browser = !m.show_browser;
  if (Pressed('P')) c.requests.screenshot = true;
  if (Pressed('H') || Pressed(keys::kF1)) m.show_help = !m.show_help;
  if (Pressed(keys::kTab)) m.sidebar = c.layout.sidebar.empty() ? 1 : 0;
  if (Pressed(keys::kEscape)) {
    if (c.worker.busy()) c.requests.cancel = true;
    else if (m.show_help || m.show_browser) m.show_help = m.show_browser = false;
    else if (m.present) m.present = false;
    else m.selected_node = -1;
  }
}

void DrawHelpOverlay(PanelContext& c) {
  // A modal popup: ImGui dims everything behind it and keeps the clicks off the views.
  const char* title = "Keys and mouse  (H to close)";
  bool& show = c.model.show_help;
  if (show && !ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos({0.5f * io.DisplaySize.x, 0.5f * io.DisplaySize.y}, ImGuiCond_Always, {0.5f, 0.5f});
  ImGui::SetNextWindowSizeConstraints({0, 0}, {io.DisplaySize.x - 40, io.DisplaySize.y - 40});
  const int flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove;
  if (!ImGui::BeginPopupModal(title, &show, flags)) return;
  if (!show) ImGui::CloseCurrentPopup();
  Table("##keys", kKeys, std::size(kKeys));
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::Spacing();
  Table("##mouse", kMouse, std::size(kMouse));
  ImGui::Spacing();
  ImGui::TextColored(theme::kDimText, "Views: source M_t | decoded or predicted M'_t | distance of M'_t to the source.");
  ImGui::EndPopup();
}

}  // namespace edmc::studio
