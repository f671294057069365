// Statistics: the open sequence (frames, vertices, size) and the figures of the current result:
// frame types, stream size, bpvf, the paper's sequence RMSE and Hausdorff (also relative to the
// bbox diagonal), encode and decode times, and the current frame's own rate and error.
#include <imgui.h>

#include <algorithm>

#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"

namespace edmc::studio {

namespace {

void Row(const char* key, const std::string& value) {
  ImGui::TableNextColumn();
  ImGui::TextDisabled("%s", key);
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(value.c_str());
}

std::string WithRelative(double v, double diag) {
  return FormatValue(v) + (diag > 0 ? "  (" + FormatPercent(v / diag) + " diag)" : "");
}

void SequenceRows(const Model& m) {
  const LoadedSequence* s = m.sequence.get();
  if (!s) {
    Row("sequence", m.result ? "stream only, no source" : "none (File > Open, O)");
    return;
  }
  size_t lo = SIZE_MAX, hi = 0;
  for (const Mesh& f : s->frames) lo = std::min(lo, f.vertex_count()), hi = std::max(hi, f.vertex_count());
  Row("sequence", s->name);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", s->input.c_str());
  if (!m.result) Row("frames", std::to_string(s->frames.size()));
  Row("verts/frame", lo == hi ? FormatCount(lo) : FormatCount(lo) + " - " + FormatCount(hi));
  if (!m.result) Row("bbox diag", FormatValue(s->diag) + " units");
}

void ResultRows(const Model& m, const CodingResult& r) {
  const int p = r.pframe_count();
  Row("frames", std::to_string(r.frame_count()) + "  (" + std::to_string(r.frame_count() - p) + " I, " +
                    std::to_string(p) + " P)");
  Row("stream", FormatBytes(r.stream_bytes) + "  (" + FormatBits(8 * r.stream_bytes) + ")");
  Row("bpvf", FormatValue(r.bpvf()) + "  (" + FormatCount(r.source_vertices) + " src verts)");
  if (r.evaluated) {
    Row("RMSE (seq)", WithRelative(r.summary.rmse_seq, r.summary.diag));
    Row("Hausdorff", WithRelative(r.summary.hausdorff, r.summary.diag));
  } else {
    Row("RMSE", "no source to compare");
  }
  if (m.view.show_timings) {
    Row("encode", FormatSeconds(r.encode_seconds));
    double admm = 0;  // the optimiser's share of the encode (method.md 5)
    int gofs = 0;
    for (const EncodedFrame& f : r.frames)
      if (f.admm_seconds > 0) admm += f.admm_seconds, ++gofs;
    if (gofs) Row("  of it ADMM", FormatSeconds(admm) + " (" + std::to_string(gofs) + (gofs == 1 ? " GoF)" : " GoFs)"));
    Row("decode", FormatSeconds(r.decode_seconds));
  }
  const EncodedFrame* f = m.coded_frame();
  if (!f) return;
  std::string frame = std::string(f->info.type == format::FrameType::kIntra ? "I" : "P") + ", " + FormatBits(f->info.bits);
  if (r.evaluated && size_t(m.frame()) < r.frame_errors.size())
    frame += ", RMS " + WithRelative(r.frame_errors[size_t(m.frame())].rms_sym, m.diag());
  const std::string key = "frame " + std::to_string(m.frame());
  Row(key.c_str(), frame);
}

// Comparing: the figures of A and B side by side.
void CompareRows(const Model& m) {
  // Equal stretch columns: proportional ones start at zero width before ImGui has measured them,
  // and a window that sleeps until the next event would keep one-character columns.
  if (!ImGui::BeginTable("##ab", 3, ImGuiTableFlags_SizingStretchSame | ImGuiTableFlags_RowBg)) return;
  ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("Hausdorff").x + 6);
  ImGui::TableSetupColumn("A");
  ImGui::TableSetupColumn("B");
  ImGui::TableHeadersRow();
  const CodingResult* r[2] = {m.result.get(), m.result_b.get()};
  auto row = [&](const char* key, auto value) {
    ImGui::TableNextColumn();
    ImGui::TextDisabled("%s", key);
    for (const CodingResult* x : r) {
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(value(*x).c_str());
    }
  };
  row("bpvf", [](const CodingResult& x) { return FormatValue(x.bpvf()); });
  row("RMSE", [](const CodingResult& x) { return x.evaluated ? FormatPercent(x.summary.rmse_seq_over_diag) : std::string("-"); });
  row("Hausdorff", [](const CodingResult& x) { return x.evaluated ? FormatPercent(x.summary.hausdorff_over_diag) : std::string("-"); });
  row("frames", [](const CodingResult& x) { return std::to_string(x.frame_count()) + " (" + std::to_string(x.pframe_count()) + " P)"; });
  if (m.view.show_timings) row("encode", [](const CodingResult& x) { return FormatSeconds(x.encode_seconds); });
  const int t = m.frame();
  const double diag = m.diag();  // % of the diagonal, as RMSE above and every other panel
  row("frame RMS", [t, diag](const CodingResult& x) {
    if (!x.evaluated || size_t(t) >= x.frame_errors.size()) return std::string("-");
    const double v = x.frame_errors[size_t(t)].rms_sym;
    return diag > 0 ? FormatPercent(v / diag) : FormatValue(v);
  });
  ImGui::EndTable();
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled("RMSE, Hausdorff, frame RMS: %% of the bbox diagonal");
  ImGui::PopTextWrapPos();
}

}  // namespace

void DrawStatsPanel(PanelContext& c) {
  if (!ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (c.model.comparing()) {
    CompareRows(c.model);
    ImGui::Spacing();
    return;
  }
  if (ImGui::BeginTable("##stats", 2, ImGuiTableFlags_SizingStretchSame | ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("k", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("verts/frame").x + 6);
    ImGui::TableSetupColumn("v", ImGuiTableColumnFlags_WidthStretch);
    SequenceRows(c.model);
    if (c.model.result) ResultRows(c.model, *c.model.result);
    ImGui::EndTable();
  }
  if (!c.model.result) ImGui::TextDisabled("Encode (E) to see rate and distortion");
  ImGui::Spacing();
}

}  // namespace edmc::studio
