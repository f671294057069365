// Display options: overlays on the decoded view, shading, and the heatmap's range (fixed over
// the sequence so drift shows as a colour change along a GoF, per frame, or typed in).
#include <imgui.h>

#include <algorithm>

#include "app/studio/model_queries.h"
#include "app/studio/ui/panels.h"

namespace edmc::studio {

namespace {

void HeatRangeControls(Model& m) {
  ViewSettings& v = m.view;
  int mode = int(v.heat_mode);
  ImGui::TextUnformatted("Heatmap range");
  ImGui::RadioButton("Sequence", &mode, int(HeatRangeMode::kSequence));
  ImGui::SameLine();
  ImGui::RadioButton("Frame", &mode, int(HeatRangeMode::kFrame));
  ImGui::SameLine();
  if (ImGui::RadioButton("Custom", &mode, int(HeatRangeMode::kCustom)) && v.heat_mode != HeatRangeMode::kCustom) {
    const HeatRange r = CurrentHeatRange(m);  // start typing from what is shown
    v.custom_min = r.min;
    v.custom_max = r.max;
  }
  v.heat_mode = HeatRangeMode(mode);
  if (v.heat_mode != HeatRangeMode::kCustom) return;
  ImGui::PushItemWidth(0.5f * (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x));
  ImGui::InputFloat("##min", &v.custom_min, 0, 0, "min %.4g");
  ImGui::SameLine();
  ImGui::InputFloat("##max", &v.custom_max, 0, 0, "max %.4g");
  ImGui::PopItemWidth();
  v.custom_min = std::max(0.0f, v.custom_min);
  if (v.custom_max <= v.custom_min) v.custom_max = v.custom_min + 1e-6f;
}

}  // namespace

void DrawDisplayPanel(PanelContext& c) {
  if (!ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) return;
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
    ImGui::EndTable();
  }
  ImGui::PushItemWidth(-ImGui::CalcTextSize("Node size").x - 12);
  ImGui::SliderFloat("Node size", &v.node_scale, 0.3f, 4.0f, "%.1fx", ImGuiSliderFlags_Logarithmic);
  ImGui::PopItemWidth();
  HeatRangeControls(c.model);
  ImGui::Spacing();
}

}  // namespace edmc::studio
