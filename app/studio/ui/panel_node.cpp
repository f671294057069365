// The selected (or hovered) key node: its index, vertex, control-region size, and this frame's
// rotation (axis-angle) and translation; with an optimised layout, its ADMM removal cost.
#include <imgui.h>

#include "app/studio/frame_queries.h"
#include "app/studio/model_queries.h"
#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

void DrawNodePanel(PanelContext& c) {
  if (!ImGui::CollapsingHeader("Key node", ImGuiTreeNodeFlags_DefaultOpen)) return;
  Model& m = c.model;
  const bool selected = m.selected_node >= 0;
  const int side = selected ? m.selected_side : m.hovered_side;
  const NodeInfo n = DescribeNode(m, selected ? m.selected_node : m.hovered_node, side);
  if (n.index < 0) {
    ImGui::TextDisabled(m.overlay() ? "Hover or click a node in the decoded view" : "No key nodes in this frame");
    ImGui::Spacing();
    return;
  }
  ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(theme::kHighlight), "Node %d%s", n.index,
                     m.comparing() ? (side == 1 ? " of B" : " of A") : "");
  ImGui::SameLine();
  ImGui::TextDisabled(selected ? "(selected)" : "(hovered)");
  if (selected) {
    ImGui::SameLine(ImGui::GetContentRegionAvail().x - 40);
    if (ImGui::SmallButton("Clear")) m.selected_node = -1;
  }
  if (ImGui::BeginTable("##node", 2, ImGuiTableFlags_SizingFixedFit)) {
    auto row = [](const char* k, const std::string& v) {
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%s", k);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(v.c_str());
    };
    row("vertex", std::to_string(n.vertex) + " of the I-frame");
    row("region", FormatCount(n.region_vertices) + " vertices");
    if (n.has_motion) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "%.2f deg about (%.2f, %.2f, %.2f)", n.angle_degrees, n.axis.x(), n.axis.y(),
                    n.axis.z());
      row("R", buf);
      std::snprintf(buf, sizeof buf, "(%s, %s, %s)", FormatValue(n.translation.x()).c_str(),
                    FormatValue(n.translation.y()).c_str(), FormatValue(n.translation.z()).c_str());
      row("T", buf);
    } else {
      row("R, T", "I-frame: no motion sent");
    }
    if (n.cost >= 0)  // what the ADMM optimiser would have lost without it
      row("removal cost", FormatValue(n.cost) + "  (" + std::to_string(n.cost_rank) + ". cheapest of " +
                              std::to_string(NodeCosts(m, side).size()) + ")");
    ImGui::EndTable();
  }
  ImGui::Spacing();
}

}  // namespace edmc::studio
