// Drift inspection: where the prediction drifts worst. Per key node, the RMS error of its
// control region in this frame and in the worst frame of its GoF, sortable; jumps to the worst
// frame (of the GoF or the sequence) and steps through the regions from the worst down. The
// selected region is tinted in the decoded view and outlined in the error view.
#include <imgui.h>

#include <algorithm>
#include <string>
#include <vector>

#include "app/studio/focus.h"
#include "app/studio/model_queries.h"
#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"

namespace edmc::studio {

namespace {

// The run whose regions are inspected: the selection's side, else A.
int InspectedSide(const Model& m) { return m.selected_node >= 0 && m.comparing() ? m.selected_side : 0; }

void SortRows(std::vector<RegionError>& rows, const ImGuiTableSortSpecs* specs) {
  if (!specs || specs->SpecsCount == 0) {
    std::stable_sort(rows.begin(), rows.end(), [](const RegionError& a, const RegionError& b) { return a.rms > b.rms; });
    return;
  }
  const ImGuiTableColumnSortSpecs& s = specs->Specs[0];
  auto key = [&](const RegionError& e) -> double {
    switch (s.ColumnIndex) {
      case 0: return e.node;
      case 1: return double(e.vertices);
      case 2: return e.rms;
      case 3: return e.worst_frame;
      default: return e.worst_rms;
    }
  };
  const bool asc = s.SortDirection == ImGuiSortDirection_Ascending;
  std::stable_sort(rows.begin(), rows.end(), [&](const RegionError& a, const RegionError& b) {
    return asc ? key(a) < key(b) : key(a) > key(b);
  });
}

// A button of `width` with the longest label that fits.
bool HalfButton(const std::vector<std::string>& labels, float width) {
  const std::string label = FitText(labels, width - 2 * ImGui::GetStyle().FramePadding.x);
  return ImGui::Button(label.c_str(), {width, 0});
}

}  // namespace

void GoToWorstFrame(Model& m, bool gof_only) {
  const CodingResult* r = m.result_of(InspectedSide(m));
  if (!r) return;
  int first = 0, end = r->frame_count();
  if (gof_only) GofRange(*r, m.frame(), &first, &end);
  if (const int t = WorstFrame(*r, first, end); t >= 0) SeekFrame(m.playback, t, m.frame_count());
  m.playback.playing = false;
}

void SelectNextWorseRegion(Model& m) {
  const int side = InspectedSide(m);
  const int next = NextWorseRegion(m, m.selected_side == side ? m.selected_node : -1, side);
  if (next < 0) return;
  m.selected_node = next;
  m.selected_side = side;
  FrameRegion(m, side, next);  // from home the worst region is often under an arm
}

void DrawDriftPanel(PanelContext& c) {
  if (!ImGui::CollapsingHeader("Drift inspection", ImGuiTreeNodeFlags_DefaultOpen)) return;
  Model& m = c.model;
  const int side = InspectedSide(m);
  const CodingResult* r = m.result_of(side);
  if (!r) {
    ImGui::TextDisabled("Encode (E) to inspect the drift");
    ImGui::Spacing();
    return;
  }
  const float w = 0.5f * (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x);
  if (HalfButton({"Worst frame (G)", "Worst frame", "Worst"}, w)) GoToWorstFrame(m, false);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The frame of the sequence with the largest RMS error (G)");
  ImGui::SameLine();
  if (HalfButton({"Worst in GoF (Shift+G)", "Worst in GoF", "GoF worst"}, w)) GoToWorstFrame(m, true);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The worst frame of the current GoF (Shift+G)");
  std::vector<RegionError> rows = RegionErrors(m, side);
  ImGui::BeginDisabled(rows.empty());
  if (HalfButton({"Next worse region (])", "Next worse (])", "Next (])"}, w)) SelectNextWorseRegion(m);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Selects the region with the largest error in this frame, then the next one down (]),\n"
                      "and turns the camera to where it shows");
  ImGui::SameLine();
  const RegionError* sel = nullptr;
  for (const RegionError& e : rows)
    if (m.selected_side == side && e.node == m.selected_node) sel = &e;
  ImGui::BeginDisabled(!sel);
  if (HalfButton({"Its worst frame", "Its worst"}, w) && sel) SeekFrame(m.playback, sel->worst_frame, m.frame_count());
  ImGui::EndDisabled();
  ImGui::BeginDisabled(!CurrentWorstPoint(m, side));
  if (HalfButton({"Worst point (Z)", "Worst pt (Z)", "Z"}, w)) FocusWorstPoint(m, side);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    const WorstPoint* p = CurrentWorstPoint(m, side);
    ImGui::SetTooltip("The point of this frame farthest from the other surface, either direction (Z)%s",
                      p ? (std::string("\n") + FormatValue(p->distance) + (p->on_source ? " units: source surface the decoded one misses"
                                                                                          : " units: decoded surface off the source")).c_str()
                        : "");
  }
  ImGui::SameLine();
  if (HalfButton({"Frame it (.)", "Frame (.)", "."}, w)) FrameSelection(m);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Turn and zoom the camera to the selected region (or the worst point) (.)");
  if (rows.empty()) {
    ImGui::TextDisabled("No key nodes with errors in this frame");
    ImGui::Spacing();
    return;
  }
  const int flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg |
                    ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_BordersInnerV;
  const float height = std::min(9.0f, float(rows.size()) + 1.5f) * ImGui::GetTextLineHeightWithSpacing();
  if (ImGui::BeginTable("##regions", 5, flags, {0, height})) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("node");
    ImGui::TableSetupColumn("verts");
    ImGui::TableSetupColumn("RMS", ImGuiTableColumnFlags_DefaultSort | ImGuiTableColumnFlags_PreferSortDescending);
    ImGui::TableSetupColumn("worst");
    ImGui::TableSetupColumn("its RMS", ImGuiTableColumnFlags_PreferSortDescending);
    ImGui::TableHeadersRow();
    SortRows(rows, ImGui::TableGetSortSpecs());
    ImGuiListClipper clipper;
    clipper.Begin(int(rows.size()));
    while (clipper.Step())
      for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
        const RegionError& e = rows[size_t(i)];
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        const bool selected = m.selected_side == side && m.selected_node == e.node;
        const std::string id = std::to_string(e.node);
        if (ImGui::Selectable(id.c_str(), selected, ImGuiSelectableFlags_SpanAllColumns)) {
          m.selected_node = e.node;
          m.selected_side = side;
          FrameRegion(m, side, e.node);
        }
        ImGui::TableNextColumn();
        ImGui::Text("%zu", e.vertices);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(FormatValue(e.rms).c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%d", e.worst_frame);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(FormatValue(e.worst_rms).c_str());
      }
    ImGui::EndTable();
  }
  ImGui::TextDisabled("RMS of the region's vertex errors, scene units");
  ImGui::Spacing();
}

}  // namespace edmc::studio
