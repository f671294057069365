// Drift inspection: where the prediction drifts worst. Per key node, the RMS error of its
// control region in this frame and in the worst frame of its GoF, sortable; jumps to the worst
// frame (of the GoF or the sequence) and steps through the regions from the worst down. The
// selected region is tinted in the decoded view and outlined in the error view.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/studio/focus.h"
#include "app/studio/model_queries.h"
#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/theme.h"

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

namespace {

void VersusRow(Model& m, const Versus& v, bool selectable, int exponent, double scale) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  const bool selected = selectable && m.selected_side == 0 && m.selected_node == v.node;
  // The name shrinks before a figure would ("head / torso" -> "torso", "node 49" -> "49").
  const std::string shorter = v.node >= 0 ? std::to_string(v.node) : v.name.substr(v.name.rfind(' ') + 1);
  const std::string name = FitText({v.name, shorter}, ImGui::GetContentRegionAvail().x);
  if (selectable) {
    if (ImGui::Selectable(name.c_str(), selected, ImGuiSelectableFlags_SpanAllColumns)) {
      m.selected_node = v.node;
      m.selected_side = 0;
      FrameRegion(m, 0, v.node);
    }
  } else {
    ImGui::TextUnformatted(name.c_str());
  }
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(FormatInUnits(scale * v.rms_a, exponent).c_str());
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(FormatInUnits(scale * v.rms_b, exponent).c_str());
  ImGui::TableNextColumn();
  const char w = v.winner();
  char buf[32];
  if (w == '=') std::snprintf(buf, sizeof buf, "=");
  else std::snprintf(buf, sizeof buf, "%c %.0f%%", w, 100 * v.margin());
  const ImVec4 col = w == 'A' ? ImVec4{0.45f, 0.62f, 1.0f, 1} : w == 'B' ? ImVec4{1.0f, 0.5f, 0.45f, 1} : theme::kDimText;
  ImGui::TextColored(col, "%s", buf);
}

}  // namespace

// Comparing: which run wins in each body part and in each of A's control regions this frame
// (B's error taken at the same places on A's surface), the regions where they differ most
// first, in the view area under the source image: in view, whole numbers, kept during playback.
void DrawVersusPanel(PanelContext& c) {
  Model& m = c.model;
  const Rect& r = c.layout.versus;
  // A child of the source column's window: a window of its own made later would sit under the
  // views (ImGui puts new no-bring-to-front windows at the back).
  ImGui::SetCursorScreenPos({r.x, r.y});
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {8, 6});
  ImGui::PushStyleColor(ImGuiCol_ChildBg, ImGui::GetStyleColorVec4(ImGuiCol_WindowBg));
  if (ImGui::BeginChild("##versus_panel", {r.w, r.h}, false, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_AlwaysUseWindowPadding)) {
    const WinnerTable t = ComputeWinnerTable(m);
    const float room = ImGui::GetContentRegionAvail().x;
    if (!t.valid) {
      ImGui::TextDisabled("%s", FitText({"A vs B: no errors to compare in this frame", "A vs B: no errors", ""}, room).c_str());
    } else {
      // In % of the diagonal, one exponent for the table: "2.27" (1e-2 %) is never cut.
      const double pct = m.diag() > 0 ? 100 / m.diag() : 1;
      const int exponent = ColumnExponent(pct * t.largest);
      const std::string unit = (m.diag() > 0 ? "1e" + std::to_string(exponent) + " % of diag" : "1e" + std::to_string(exponent));
      const std::string wins = "A wins " + std::to_string(t.a_wins) + ", B " + std::to_string(t.b_wins) + " of " +
                               std::to_string(t.regions.size()) + " regions";
      ImGui::TextUnformatted(FitText({"A vs B in frame " + std::to_string(m.frame()) + ":  " + wins + "  (RMS, " + unit + ")",
                                      "A vs B:  " + wins + "  (" + unit + ")", "A vs B:  " + wins, wins, "A vs B"},
                                     room).c_str());
      const int flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp |
                        ImGuiTableFlags_BordersInnerV;
      if (ImGui::BeginTable("##versus", 4, flags, ImGui::GetContentRegionAvail())) {
        ImGui::TableSetupScrollFreeze(0, 1);
        ImGui::TableSetupColumn("where", ImGuiTableColumnFlags_WidthStretch);
        // Wide enough for every figure the exponent gives ("99.9", "0.235") and for "B 100%".
        for (const char* h : {"A", "B"}) ImGui::TableSetupColumn(h, ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("0.000").x);
        ImGui::TableSetupColumn("better", ImGuiTableColumnFlags_WidthFixed,
                                std::max(ImGui::CalcTextSize("B 100%").x, ImGui::CalcTextSize("better").x));
        ImGui::TableHeadersRow();
        for (const Versus& v : t.parts) VersusRow(m, v, false, exponent, pct);
        for (const Versus& v : t.regions) VersusRow(m, v, true, exponent, pct);
        ImGui::EndTable();
      }
    }
  }
  ImGui::EndChild();
  ImGui::PopStyleColor();
  ImGui::PopStyleVar();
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
  const int flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV;
  // One unit for the column, in % of the diagonal (1e-2 % on a person): "2.32" fits where
  // "0.0232" was cut.
  const double pct = m.diag() > 0 ? 100 / m.diag() : 1;
  float largest = 0;
  for (const RegionError& e : rows) largest = std::max({largest, e.rms, e.worst_rms});
  const int exponent = ColumnExponent(pct * largest);
  float wheel = 0;
  const float num = ImGui::CalcTextSize("00.0").x + 4;
  // A sortable header needs room for its label and the sort arrow.
  auto header = [](const char* label) { return ImGui::CalcTextSize(label).x + ImGui::GetFontSize() + 6; };
  const float height = std::min(9.0f, float(rows.size()) + 1.5f) * ImGui::GetTextLineHeightWithSpacing();
  if (ImGui::BeginTable("##regions", 5, flags, {0, height})) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("node", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("verts", ImGuiTableColumnFlags_WidthFixed, std::max(ImGui::CalcTextSize("99999").x, header("verts")));
    ImGui::TableSetupColumn("RMS", ImGuiTableColumnFlags_DefaultSort | ImGuiTableColumnFlags_PreferSortDescending |
                                       ImGuiTableColumnFlags_WidthFixed, std::max(num, header("RMS")));
    ImGui::TableSetupColumn("worst", ImGuiTableColumnFlags_WidthFixed, header("worst"));
    ImGui::TableSetupColumn("its", ImGuiTableColumnFlags_PreferSortDescending | ImGuiTableColumnFlags_WidthFixed,
                            std::max(num, header("its")));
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
        ImGui::TextUnformatted(FormatInUnits(pct * e.rms, exponent).c_str());
        ImGui::TableNextColumn();
        ImGui::Text("%d", e.worst_frame);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(FormatInUnits(pct * e.worst_rms, exponent).c_str());
      }
    wheel = UnusedWheel();
    ImGui::EndTable();
  }
  ScrollByWheel(wheel);  // at the table's end the sidebar scrolls on
  const std::string unit = "1e" + std::to_string(exponent);
  const std::string of = m.diag() > 0 ? " % of diag" : " units";
  ImGui::TextDisabled("%s", FitText({"RMS of the region's vertex errors, in " + unit + of + "; its: in its worst frame",
                                     "RMS of the region, " + unit + of, "RMS in " + unit + of, ""},
                                    ImGui::GetContentRegionAvail().x).c_str());
  if (m.comparing())
    ImGui::TextDisabled("%s", FitText({"A vs B, which run wins where: under the source view", "A vs B: under the source view", ""},
                                      ImGui::GetContentRegionAvail().x).c_str());
  ImGui::Spacing();
}

}  // namespace edmc::studio
