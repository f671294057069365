// Display options: overlays on the decoded view, shading, and the heatmap's range (fixed over
// the sequence so drift shows as a colour change along a GoF, per frame, or typed in).
#include <imgui.h>

#include <algorithm>

#include "app/studio/model_queries.h"
#include "app/studio/ui/panels.h"

namespace edmc::studio {

namespace {

// The lock: one top for every run, as a share of the bbox diagonal (a figure that does not
// depend on the run), chosen once from the first run or typed in.
void LockControls(Model& m) {
  ViewSettings& v = m.view;
  bool locked = HeatLocked(m);
  if (ImGui::Checkbox("Lock top at", &locked)) {
    v.heat_lock = locked ? HeatLock::kOn : HeatLock::kOff;
    if (locked && v.lock_fraction <= 0) RefitLock(m);
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The same colour scale for every run (and the drift plot's axis).\n"
                      "By default locked while two runs are compared.");
  ImGui::SameLine();
  double percent = 100 * v.lock_fraction;
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("% diag").x - 12);
  if (ImGui::InputDouble("% diag", &percent, 0, 0, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue) && percent > 0) {
    v.lock_fraction = std::min(percent, 100.0) / 100;
    v.heat_lock = HeatLock::kOn;
    v.lock_typed = true;
  }
  if (v.heat_lock == HeatLock::kAuto) {
    ImGui::TextDisabled("%s", FitText({"auto: locked while comparing", "auto: comparing"},
                                      ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("Fit to data").x - 24).c_str());
    ImGui::SameLine();
  }
  if (ImGui::SmallButton("Fit to data")) {
    v.lock_typed = false;
    RefitLock(m);
  }
  if (ImGui::IsItemHovered() && v.tooltips)
    ImGui::SetTooltip("The 98th percentile of the shown run's (and B's) vertex errors, both directions,\n"
                      "to the nearest 1-2-5 step of the bbox diagonal");
}

void ColourControls(Model& m) {
  ViewSettings& v = m.view;
  int map = int(v.colormap);
  const char* names[] = {"Turbo", "Viridis", "Cool-warm (diverging)"};
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Colours").x - 12);
  if (ImGui::Combo("Colours", &map, names, render::kColormapCount)) v.colormap = render::Colormap(map);
  if (ImGui::Checkbox("Signed error (outside +, inside -)", &v.signed_error) && v.signed_error)
    v.colormap = render::Colormap::kCoolWarm;  // a signed value wants the diverging map
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Distance with the side of the source surface: where the reconstruction\n"
                      "bulges out (+, red) or sinks in (-, blue)");
}

// Which way the heatmap measures: the brief's two directions, or both side by side (I).
void DirectionControls(Model& m) {
  ViewSettings& v = m.view;
  int side = int(v.error_side);
  const char* names[] = {"On M'_t: decoded -> source", "On M_t: source -> decoded", "Both, side by side"};
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Error (I)").x - 12);
  if (ImGui::Combo("Error (I)", &side, names, 3)) v.error_side = ErrorSide(side);
  if (ImGui::IsItemHovered() && v.tooltips)
    ImGui::SetTooltip("decoded -> source: each decoded vertex's distance to the source surface (surface that\n"
                      "should not be there). source -> decoded: each source vertex's distance to the decoded\n"
                      "surface (surface that is missing). Comparing two runs shows one direction.");
  ImGui::Checkbox("Worst point", &v.show_worst);
  if (ImGui::IsItemHovered() && v.tooltips)
    ImGui::SetTooltip("Mark the point of the frame farthest from the other surface, either direction (Z goes there)");
}

void HeatRangeControls(Model& m) {
  ViewSettings& v = m.view;
  int mode = int(v.heat_mode);
  ImGui::TextUnformatted("Heatmap");
  DirectionControls(m);
  LockControls(m);
  ColourControls(m);
  ImGui::BeginDisabled(HeatLocked(m));
  ImGui::RadioButton("Sequence", &mode, int(HeatRangeMode::kSequence));
  ImGui::SameLine();
  ImGui::RadioButton("Frame", &mode, int(HeatRangeMode::kFrame));
  ImGui::SameLine();
  if (ImGui::RadioButton("Custom", &mode, int(HeatRangeMode::kCustom)) && v.heat_mode != HeatRangeMode::kCustom) {
    const HeatRange r = CurrentHeatRange(m);  // start typing from what is shown
    v.custom_min = r.min;
    v.custom_max = r.max;
  }
  ImGui::EndDisabled();
  v.heat_mode = HeatRangeMode(mode);
  if (v.heat_mode != HeatRangeMode::kCustom || HeatLocked(m)) return;
  ImGui::PushItemWidth(0.5f * (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x));
  ImGui::InputFloat("##min", &v.custom_min, 0, 0, "min %.4g");
  ImGui::SameLine();
  ImGui::InputFloat("##max", &v.custom_max, 0, 0, "max %.4g");
  ImGui::PopItemWidth();
  v.custom_min = std::max(0.0f, v.custom_min);
  if (v.custom_max <= v.custom_min) v.custom_max = v.custom_min + 1e-6f;
}

// The prediction before its residuals, in the decoded view and in the heatmap (X: both).
void ResidualControls(ViewSettings& v) {
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted("Before residual (X):");
  ImGui::SameLine();
  ImGui::Checkbox("view", &v.decoded_before_residual);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The decoded view shows the prediction GT(M'_t-1) before the residuals were added\n"
                      "(P-frames with residuals; others are shown as they are)");
  ImGui::SameLine();
  ImGui::Checkbox("error", &v.error_before_residual);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The heatmap shows the error of the prediction before the residuals");
}

}  // namespace

void DrawDisplayPanel(PanelContext& c) {
  if (!ImGui::CollapsingHeader("Display")) return;
  ViewSettings& v = c.model.view;
  if (ImGui::BeginTable("##toggles", 2)) {
    ImGui::TableNextColumn();
    ImGui::Checkbox("Nodes (N)", &v.show_nodes);
    ImGui::TableNextColumn();
    ImGui::Checkbox("Regions (C)", &v.show_regions);
    ImGui::TableNextColumn();
    ImGui::Checkbox("Wireframe (W)", &v.wireframe);
    ImGui::TableNextColumn();
    ImGui::Checkbox("Flat (S)", &v.flat);
    ImGui::TableNextColumn();
    ImGui::Checkbox("Hidden nodes", &v.show_hidden_nodes);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Nodes behind the surface as faint ghosts");
    ImGui::TableNextColumn();
    ImGui::Checkbox("Node cost (K)", &v.nodes_by_cost);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Colour key nodes by what removing them cost the ADMM optimiser (Optimised layout):\n"
                        "blue nodes were cheap to lose, red ones hold regions that move on their own");
    ImGui::TableNextColumn();
    ImGui::Checkbox("Face origin (U)", &v.face_origin);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Colour the decoded faces by what made them: the I-frame's (clay), a refinement's split\n"
                        "(green) or a topology patch (blue); the faces this frame deleted in translucent red");
    ImGui::EndTable();
  }
  ResidualControls(v);
  ImGui::PushItemWidth(-ImGui::CalcTextSize("Node size").x - 12);
  ImGui::SliderFloat("Node size", &v.node_scale, 0.3f, 4.0f, "%.1fx", ImGuiSliderFlags_Logarithmic);
  ImGui::PopItemWidth();
  HeatRangeControls(c.model);
  ImGui::Spacing();
}

}  // namespace edmc::studio
