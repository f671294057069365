// The run list: every encode, sweep point and opened stream of this sequence with its settings
// and figures, the A/B pair to compare (radio buttons), keep / discard, and the list as CSV.
// Each run is a card: its name first, then its figures on one line (bpvf, RMSE and Hausdorff
// over the diagonal, the I/P count, the whole job's time in seconds) and its GoF structure as a
// strip (I-frames orange, P-frames cyan), readable from the first frame it is shown at any
// sidebar width. When the compared runs' GoFs differ, a warning offers the fixed-structure re-run.
#include <imgui.h>

#include "app/studio/caption.h"
#include "app/studio/jobs.h"

#include <cstdio>
#include <string>

#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

// Seconds in one unit whatever the size, so a column of them reads at a glance.
std::string SecondsText(double s) {
  char buf[32];
  if (s < 0) return "-";
  std::snprintf(buf, sizeof buf, s < 10 ? "%.2f s" : "%.0f s", s);
  return buf;
}

void RunTooltip(const Run& r) {
  ImGui::BeginTooltip();
  ImGui::Text("#%d  %s  (%s)", r.id, r.name.c_str(), RunOriginName(r.origin));
  ImGui::Text("%s bpvf, %d frames: %s, GoFs %s", FormatValue(r.bpvf).c_str(), r.frames, FrameTypesText(r).c_str(),
              GofStructureText(r).c_str());
  if (r.evaluated) {
    ImGui::Text("RMSE %s (%s diag)", FormatValue(r.rmse).c_str(), FormatPercent(r.rmse_over_diag).c_str());
    ImGui::Text("Hausdorff %s (%s diag)", FormatValue(r.hausdorff).c_str(), FormatPercent(r.hausdorff_over_diag).c_str());
  }
  if (r.encode_seconds >= 0) ImGui::Text("encode %s", SecondsText(r.encode_seconds).c_str());
  if (r.job_seconds >= 0) ImGui::Text("whole job (code, decode, measure) %s", SecondsText(r.job_seconds).c_str());
  ImGui::Text("I/P decision %s", r.settings.mode_decision && !r.intra() ? "on" : "off");
  if (!r.result) ImGui::TextDisabled("reconstruction dropped (memory): figures only");
  ImGui::TextDisabled("right click: keep, discard");
  ImGui::EndTooltip();
}

// The run's frames as a strip: an orange tick per I-frame, a short cyan one per P-frame.
void StructureStrip(const Run& r, float width) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = 6, n = float(std::max<size_t>(1, r.intra_frames.size()));
  const float cell = std::max(1.0f, width / n);
  ImDrawList* d = ImGui::GetWindowDrawList();
  for (size_t t = 0; t < r.intra_frames.size() && float(t) * cell < width; ++t) {
    const float x = p.x + float(t) * cell;
    const bool intra = r.intra_frames[t] != 0;
    d->AddRectFilled({x, p.y + (intra ? 0 : 2)}, {x + std::max(1.0f, cell - 1), p.y + h}, intra ? theme::kIntra : theme::kPredicted);
  }
  ImGui::Dummy({width, h + 1});
}

// One run; returns the id to discard, or -1.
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
  const float width = ImGui::GetContentRegionAvail().x;
  const std::string id = std::string(r.kept ? "* " : "") + "#" + std::to_string(r.id) + "  ";
  // Shorter by whole parts: a stream's settings in brackets go first, then the qp.
  const std::string bare = r.name.substr(0, r.name.find(" ("));
  const std::string name = FitText({id + r.name, id + bare, id + bare.substr(0, bare.find(", qp")), id}, width);
  ImGui::Selectable(name.c_str(), false, ImGuiSelectableFlags_AllowItemOverlap);
  if (ImGui::IsItemHovered() && m.view.tooltips) RunTooltip(r);
  if (ImGui::BeginPopupContextItem("##run_menu")) {
    if (ImGui::MenuItem(r.kept ? "Unkeep" : "Keep")) r.kept = !r.kept;
    if (ImGui::MenuItem("Discard")) discard = r.id;
    ImGui::EndPopup();
  }
  const std::string bpvf = FormatValue(r.bpvf) + " bpvf";
  const std::string rmse = r.evaluated ? "RMSE " + FormatPercent(r.rmse_over_diag) : "";
  const std::string haus = r.evaluated ? "H " + FormatPercent(r.hausdorff_over_diag) : "";
  // Fixed GoFs (no I/P decision) said with the I/P count: the name's suffix is the first to go.
  const std::string ip = FrameTypesText(r) + (FixedGofs(r.settings) ? " fixed" : "");
  const std::string time = timings ? SecondsText(r.job_seconds >= 0 ? r.job_seconds : r.encode_seconds) : "";
  auto join = [](std::initializer_list<std::string> parts) {
    std::string out;
    for (const std::string& p : parts)
      if (!p.empty()) out += (out.empty() ? "" : "  ") + p;
    return out;
  };
  const std::string figures = FitText({join({bpvf, rmse, haus, ip, time}), join({bpvf, rmse, ip, time}), join({bpvf, rmse, ip}),
                                       join({bpvf, rmse}), bpvf},
                                      width);
  ImGui::TextDisabled("%s", figures.c_str());
  StructureStrip(r, width);
  ImGui::PopID();
  return discard;
}

// A checkbox that only means something while comparing, on the same line when it fits.
void ComparingCheckbox(Model& m, const char* label, bool* value, const char* hint) {
  SameLineIfFits(CheckboxWidth(label));
  ImGui::BeginDisabled(!m.comparing());
  ImGui::Checkbox(label, value);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled) && m.view.tooltips) ImGui::SetTooltip("%s", hint);
}

// Comparing runs whose GoFs are cut at different frames: what differs is not only the setting.
void StructureWarning(PanelContext& c) {
  Model& m = c.model;
  const Run* a = m.runs.Find(m.runs.a);
  const Run* b = m.runs.Find(m.runs.b);
  // Draco all-intra has no GoFs to compare: the equal-rate pair differs by design.
  if (!m.comparing() || !a || !b || a->intra() || b->intra() || SameStructure(*a, *b)) return;
  ImGui::PushTextWrapPos(0);
  ImGui::TextColored(theme::kErrorText, "%s", StructureDifference(*a, *b).c_str());
  ImGui::PopTextWrapPos();
  ImGui::BeginDisabled(c.worker.busy() || !m.sequence);
  if (ImGui::SmallButton(FitText({"Re-run both with fixed GoFs", "Re-run fixed GoFs"}, ImGui::GetContentRegionAvail().x - 12).c_str()))
    c.requests.fixed_rerun = true;
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled) && m.view.tooltips)
    ImGui::SetTooltip("Encodes A's and B's settings again without the I/P decision and the safety net\n"
                      "(--no-mode-decision --max-drift 0): every GoF has the GoF size, in both runs");
}

}  // namespace

void DrawRunsPanel(PanelContext& c) {
  Model& m = c.model;
  const std::string header = "Runs (" + std::to_string(m.runs.runs.size()) + ")###runs";
  if (!ImGui::CollapsingHeader(header.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (m.runs.runs.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, theme::kDimText);
    ImGui::TextWrapped("Every encode and sweep point is kept here");
    ImGui::PopStyleColor();
    ImGui::Spacing();
    return;
  }
  bool compare = m.compare.on;
  if (ImGui::Checkbox("Compare A/B (V)", &compare)) m.SetCompare(compare);
  ComparingCheckbox(m, "Flip (B)", &m.compare.flip, "One run at a time at full size; B switches between A and B");
  ComparingCheckbox(m, "A - B (M)", &m.view.ab_diff,
                    "The second heatmap shows A's error minus B's at the same place:\nblue where A is better, red where B is");
  StructureWarning(c);
  const bool timings = m.view.show_timings;
  const float row_h = 2 * ImGui::GetTextLineHeightWithSpacing() + 8 + ImGui::GetStyle().CellPadding.y * 2;
  const float height = std::min(4.5f, float(m.runs.runs.size()) + 0.6f) * row_h;
  const int flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV;
  int discard = -1;
  float wheel = 0;
  if (ImGui::BeginTable("##runs", 3, flags, {0, height})) {
    ImGui::TableSetupScrollFreeze(0, 1);
    const float radio = ImGui::GetFrameHeight() + 2;
    ImGui::TableSetupColumn("A", ImGuiTableColumnFlags_WidthFixed, radio);
    ImGui::TableSetupColumn("B", ImGuiTableColumnFlags_WidthFixed, radio);
    ImGui::TableSetupColumn("run: bpvf, RMSE and Hausdorff (% diag), frames, time", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
    for (int col = 0; col < 3; ++col) {
      ImGui::TableSetColumnIndex(col);
      const char* name = ImGui::TableGetColumnName(col);
      ImGui::TableHeader(col < 2 ? name : FitText({name, "run: bpvf, RMSE, H, frames", "run"}, ImGui::GetContentRegionAvail().x).c_str());
    }
    for (size_t i = m.runs.runs.size(); i-- > 0;)  // newest first
      if (int d = Row(m, m.runs.runs[i], timings); d >= 0) discard = d;
    wheel = UnusedWheel();
    ImGui::EndTable();
  }
  ScrollByWheel(wheel);  // at the list's end the sidebar scrolls on
  if (discard >= 0) {
    DiscardRun(m.runs, discard);
    m.SyncShown();
  }
  if (ImGui::SmallButton("Export CSV")) c.requests.export_runs = true;
  if (ImGui::IsItemHovered() && m.view.tooltips) ImGui::SetTooltip("edmc-studio_<sequence>_runs.csv in the current folder");
  SameLineIfFits(ImGui::CalcTextSize("Clear unkept").x + 2 * ImGui::GetStyle().FramePadding.x);
  if (ImGui::SmallButton("Clear unkept")) {
    ClearUnkept(m.runs);
    m.SyncShown();
  }
  const Run* a = m.runs.Find(m.runs.a);
  SameLineIfFits(ImGui::CalcTextSize("Draco at A's quality").x + 2 * ImGui::GetStyle().FramePadding.x);
  ImGui::BeginDisabled(c.worker.busy() || !m.sequence || !a || a->intra() || !a->evaluated);
  if (ImGui::SmallButton("Draco at A's quality"))
    c.requests.equal_quality_draco = true;
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled) && m.view.tooltips)
    ImGui::SetTooltip("Encodes Draco all-intra at the qp whose RMSE is nearest A's and compares the two:\n"
                      "the same quality, two codecs, and how many times the bits Draco needs for it\n"
                      "(Encode > Draco at A's rate pairs them at equal bits instead)");
  if (const std::string pair = DracoPairText(m); !pair.empty())
    ImGui::TextWrapped("%s", pair.c_str());
  ImGui::Spacing();
}

}  // namespace edmc::studio
