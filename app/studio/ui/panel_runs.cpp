// The run list: every encode, sweep point and opened stream of this sequence with its settings
// and figures, the A/B pair to compare (radio buttons), keep / discard, and the list as CSV.
#include <imgui.h>

#include <cstdio>
#include <string>

#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

void RunTooltip(const Run& r) {
  ImGui::BeginTooltip();
  ImGui::Text("#%d  %s  (%s)", r.id, r.name.c_str(), RunOriginName(r.origin));
  ImGui::Text("%s bpvf, %d frames", FormatValue(r.bpvf).c_str(), r.frames);
  if (r.evaluated) {
    ImGui::Text("RMSE %s (%s diag)", FormatValue(r.rmse).c_str(), FormatPercent(r.rmse_over_diag).c_str());
    ImGui::Text("Hausdorff %s (%s diag)", FormatValue(r.hausdorff).c_str(), FormatPercent(r.hausdorff_over_diag).c_str());
  }
  if (r.encode_seconds >= 0) ImGui::Text("encode %s", FormatSeconds(r.encode_seconds).c_str());
  if (!r.result) ImGui::TextDisabled("reconstruction dropped (memory): figures only");
  ImGui::TextDisabled("right click: keep, discard");
  ImGui::EndTooltip();
}

// One row; returns the id to discard, or -1.
int Row(Model& m, Run& r, bool timings) {
  int discard = -1;
  ImGui::TableNextRow();
  ImGui::PushID(r.id);
  ImGui::TableNextColumn();
  ImGui::BeginDisabled(!r.result);
  if (ImGui::RadioButton("##a", m.runs.a == r.id)) m.SetPair(r.id, m.runs.b == r.id ? m.runs.a : m.runs.b);
  ImGui::TableNextColumn();
  if (ImGui::RadioButton("##b", m.runs.b == r.id)) {
    m.SetPair(m.runs.a == r.id ? m.runs.b : m.runs.a, r.id);
    m.SetCompare(true);
  }
  ImGui::EndDisabled();
  ImGui::TableNextColumn();
  char label[48];
  std::snprintf(label, sizeof label, "%s#%d", r.kept ? "* " : "", r.id);
  ImGui::Selectable(label, false, ImGuiSelectableFlags_SpanAllColumns | ImGuiSelectableFlags_AllowItemOverlap);
  if (ImGui::IsItemHovered()) RunTooltip(r);
  if (ImGui::BeginPopupContextItem("##run_menu")) {
    if (ImGui::MenuItem(r.kept ? "Unkeep" : "Keep")) r.kept = !r.kept;
    if (ImGui::MenuItem("Discard")) discard = r.id;
    ImGui::EndPopup();
  }
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(FormatValue(r.bpvf).c_str());
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(r.evaluated ? FormatValue(100 * r.rmse_over_diag).c_str() : "-");
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(r.evaluated ? FormatValue(100 * r.hausdorff_over_diag).c_str() : "-");
  if (timings) {
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(FormatSeconds(r.encode_seconds).c_str());
  }
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(r.name.c_str());
  ImGui::PopID();
  return discard;
}

}  // namespace

void DrawRunsPanel(PanelContext& c) {
  Model& m = c.model;
  const std::string header = "Runs (" + std::to_string(m.runs.runs.size()) + ")###runs";
  if (!ImGui::CollapsingHeader(header.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (m.runs.runs.empty()) {
    ImGui::TextDisabled("Every encode and sweep point is kept here");
    ImGui::Spacing();
    return;
  }
  bool compare = m.compare.on;
  if (ImGui::Checkbox("Compare A/B (V)", &compare)) m.SetCompare(compare);
  ImGui::SameLine();
  ImGui::BeginDisabled(!m.comparing());
  ImGui::Checkbox("Flip (B)", &m.compare.flip);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("One run at a time at full size; B switches between A and B");
  const bool timings = m.view.show_timings;
  const int columns = timings ? 8 : 7;
  const float row_h = ImGui::GetFrameHeight();
  const float height = std::min(8.5f, float(m.runs.runs.size()) + 1.5f) * row_h;
  const int flags = ImGuiTableFlags_ScrollX | ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg |
                    ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
  int discard = -1;
  if (ImGui::BeginTable("##runs", columns, flags, {0, height})) {
    ImGui::TableSetupScrollFreeze(3, 1);
    ImGui::TableSetupColumn("A");
    ImGui::TableSetupColumn("B");
    ImGui::TableSetupColumn("#");
    // The figures first, so a narrow sidebar shows what runs are compared by; the settings last.
    ImGui::TableSetupColumn("bpvf");
    ImGui::TableSetupColumn("RMSE %");  // of the bbox diagonal, as the stats panel says
    ImGui::TableSetupColumn("Haus. %");
    if (timings) ImGui::TableSetupColumn("time");
    ImGui::TableSetupColumn("settings");
    ImGui::TableHeadersRow();
    for (size_t i = m.runs.runs.size(); i-- > 0;)  // newest first
      if (int d = Row(m, m.runs.runs[i], timings); d >= 0) discard = d;
    ImGui::EndTable();
  }
  if (discard >= 0) {
    DiscardRun(m.runs, discard);
    m.SyncShown();
  }
  if (ImGui::SmallButton("Export CSV")) c.requests.export_runs = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("edmc-studio_<sequence>_runs.csv in the current folder");
  ImGui::SameLine();
  if (ImGui::SmallButton("Clear unkept")) {
    ClearUnkept(m.runs);
    m.SyncShown();
  }
  ImGui::Spacing();
}

}  // namespace edmc::studio
