// The timeline: transport (first, step back, play/pause, step, last), loop, speed, and a scrub
// track with a marker per frame (I-frames tall and orange, P-frames short and cyan, key frames, the
// frames an optimised node layout was fitted to, a green triangle over theirs) over alternating
// GoF bands, and, when the run edits its reconstructions, a lane of ticks under them: each
// P-frame that refined (green), added a patch (blue) or deleted faces (red). Click or drag the
// track to scrub.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "app/studio/frame_queries.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

// The number in frame t's file name when the timeline labels by file (-1 otherwise).
int FileNumberOf(const Model& m, int t) {
  const LoadedSequence* s = m.sequence.get();
  if (!m.view.file_numbers || !s || t < 0 || t >= int(s->file_numbers.size())) return -1;
  return s->file_numbers[size_t(t)];
}

enum class Icon { kFirst, kBack, kPlay, kPause, kForward, kLast };

// A square button with a drawn icon (the fonts have no reliable media glyphs).
bool IconButton(const char* id, Icon icon, const char* tip) {
  const float s = ImGui::GetFrameHeight();
  const bool pressed = ImGui::Button(id, {s * 1.25f, s});
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  const ImVec2 c{0.5f * (a.x + b.x), 0.5f * (a.y + b.y)};
  const float h = 0.26f * s;
  ImDrawList* d = ImGui::GetWindowDrawList();
  const ImU32 col = theme::kText;
  auto tri = [&](float x, float dir) { d->AddTriangleFilled({x, c.y - h}, {x, c.y + h}, {x + dir * 1.6f * h, c.y}, col); };
  auto bar = [&](float x) { d->AddRectFilled({x, c.y - h}, {x + 0.45f * h, c.y + h}, col); };
  switch (icon) {
    case Icon::kPlay: tri(c.x - 0.7f * h, 1); break;
    case Icon::kPause: bar(c.x - 0.75f * h), bar(c.x + 0.3f * h); break;
    case Icon::kBack: tri(c.x + 0.5f * h, -1), bar(c.x + 0.5f * h); break;
    case Icon::kForward: tri(c.x - 0.5f * h, 1), bar(c.x - 0.95f * h); break;
    case Icon::kFirst: bar(c.x - 1.1f * h), tri(c.x + 0.9f * h, -1); break;
    case Icon::kLast: tri(c.x - 0.9f * h, 1), bar(c.x + 0.65f * h); break;
  }
  return pressed;
}

// Optional widgets come only while there is room on the row (keys reach them all the same).
bool Room(float width) { return ImGui::GetContentRegionAvail().x >= width; }

void Transport(Model& m, int count) {
  Playback& p = m.playback;
  if (IconButton("##first", Icon::kFirst, "First frame (Home)")) StepFrame(p, -count, count);
  ImGui::SameLine(0, 4);
  if (IconButton("##back", Icon::kBack, "Previous frame (Left)")) StepFrame(p, -1, count);
  ImGui::SameLine(0, 4);
  if (IconButton("##play", p.playing ? Icon::kPause : Icon::kPlay, "Play / pause (Space)")) TogglePlay(p, count);
  ImGui::SameLine(0, 4);
  if (IconButton("##fwd", Icon::kForward, "Next frame (Right)")) StepFrame(p, 1, count);
  ImGui::SameLine(0, 4);
  if (IconButton("##last", Icon::kLast, "Last frame (End)")) StepFrame(p, count, count);
  ImGui::SameLine(0, 12);
  ImGui::AlignTextToFramePadding();
  const int file = FileNumberOf(m, m.frame());
  if (file >= 0) ImGui::Text("File %d  (%d / %d)", file, m.frame(), std::max(0, count - 1));
  else ImGui::Text("Frame %d / %d", count ? m.frame() : 0, std::max(0, count - 1));
  ImGui::SameLine(0, 16);
  if (!Room(130)) return ImGui::NewLine();
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("##speed", &p.speed, kMinSpeed, kMaxSpeed, "speed %.2gx", ImGuiSliderFlags_Logarithmic);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Playback speed, at %.0f fps (- and + keys)", p.fps);
  ImGui::SameLine(0, 12);
  if (!Room(ImGui::CalcTextSize("Loop (L)").x + 40)) return ImGui::NewLine();
  ImGui::Checkbox("Loop (L)", &p.loop);
  const bool numbered = m.sequence && !m.sequence->file_numbers.empty();
  if (!numbered) return;
  ImGui::SameLine(0, 12);
  if (!Room(ImGui::CalcTextSize("File #").x + 40)) return ImGui::NewLine();
  ImGui::Checkbox("File #", &m.view.file_numbers);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Number frames by their files (cesiumman_0010.obj: 10), not by position");
}

// The key-frame mark: a small triangle pointing down onto the frame's marker.
void KeyMark(ImDrawList* d, float x, float top, float half) {
  d->AddTriangleFilled({x - half, top}, {x + half, top}, {x, top + 1.2f * half}, theme::kKeyFrame);
}

// The edit ticks' kinds as words in their colours, ending at `right` (when there is room).
void EditsLegend(ImDrawList* d, float right, float y) {
  const char* words[] = {"refined", "patch", "deleted"};
  const ImU32 cols[] = {theme::kRefined, theme::kPatch, theme::kDeleted};
  float w = 0;
  for (const char* t : words) w += ImGui::CalcTextSize(t).x + 8;
  float x = right - w;
  if (x < ImGui::GetItemRectMax().x + 16) return;
  for (int i = 0; i < 3; ++i) {
    d->AddText({x, y}, cols[i], words[i]);
    x += ImGui::CalcTextSize(words[i]).x + 8;
  }
}

void Legend(bool key_frames, bool edits) {
  ImDrawList* d = ImGui::GetWindowDrawList();
  const float line = ImGui::GetTextLineHeight();
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowWidth() - 12;
  const float y = ImGui::GetItemRectMin().y + 0.5f * (ImGui::GetItemRectSize().y - line);
  const float wp = ImGui::CalcTextSize("P-frame").x, wi = ImGui::CalcTextSize("I-frame").x;
  const float wk = key_frames ? ImGui::CalcTextSize("key frame").x + 30 : 0;
  if (right - wp - wi - wk - 40 < ImGui::GetItemRectMax().x + 16) key_frames = false;
  if (right - wp - wi - 40 < ImGui::GetItemRectMax().x + 16) return;  // no room beside the controls
  float x = right - wp;
  if (key_frames) {
    x -= wk;
    d->AddText({right - ImGui::CalcTextSize("key frame").x, y}, theme::kTextDim, "key frame");
    KeyMark(d, right - ImGui::CalcTextSize("key frame").x - 8, y + 0.25f * line, 4);
  }
  d->AddText({x, y}, theme::kTextDim, "P-frame");
  d->AddRectFilled({x - 10, y + 0.35f * line}, {x - 6, y + 0.85f * line}, theme::kPredicted);
  x -= wi + 30;
  d->AddText({x, y}, theme::kTextDim, "I-frame");
  d->AddRectFilled({x - 10, y + 0.05f * line}, {x - 6, y + 0.95f * line}, theme::kIntra);
  if (edits) EditsLegend(d, x - 30, y);
}

// Frame t's edits as one tick in the lane under its marker, split into the kinds it made.
void EditTick(ImDrawList* d, const FrameEdits& e, float x, float half, float top, float bottom) {
  ImU32 cols[3];
  int n = 0;
  if (e.refined) cols[n++] = theme::kRefined;
  if (e.patched) cols[n++] = theme::kPatch;
  if (e.deleted) cols[n++] = theme::kDeleted;
  const float w = std::max(2.0f, 2 * half + 2), part = w / float(std::max(n, 1));
  for (int i = 0; i < n; ++i)
    d->AddRectFilled({x - 0.5f * w + i * part, top}, {x - 0.5f * w + (i + 1) * part, bottom}, cols[i]);
}

// "  refined, patch, deleted faces" for the track's tooltip.
std::string EditsText(const FrameEdits& e) {
  std::string t;
  if (e.refined) t += ", refined";
  if (e.patched) t += ", patch";
  if (e.deleted) t += ", deleted faces";
  return t.empty() ? t : " (" + t.substr(2) + ")";
}

void Track(Model& m, int count) {
  const float w = ImGui::GetContentRegionAvail().x, h = std::floor(1.7f * ImGui::GetTextLineHeight());
  const ImVec2 a = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##track", {std::max(w, 10.0f), h});
  ImDrawList* d = ImGui::GetWindowDrawList();
  const ImVec2 b{a.x + w, a.y + h};
  d->AddRectFilled(a, b, theme::kPlotBg, 3.0f);
  if (count <= 0) return;
  const float cell = w / float(count);
  auto x_of = [&](int t) { return a.x + (float(t) + 0.5f) * cell; };
  const CodingResult* r = m.result.get();
  const int rn = r ? r->frame_count() : 0;  // run A's frames (B may have more)
  if (r) {  // GoF bands
    for (int t = 0; t < rn;) {
      int e = t + 1;
      while (e < rn && r->frames[size_t(e)].info.gof == r->frames[size_t(t)].info.gof) ++e;
      if (r->frames[size_t(t)].info.gof % 2 == 1)
        d->AddRectFilled({a.x + t * cell, a.y}, {a.x + e * cell, b.y}, IM_COL32(255, 255, 255, 12));
      t = e;
    }
  }
  // Runs with edits keep a lane at the bottom for their ticks; the I/P marks end above it.
  const float lane = r && HasEdits(*r) ? std::max(3.0f, std::floor(0.2f * h)) : 0, end = b.y - 3 - (lane > 0 ? lane + 1 : 0);
  for (int t = 0; t < count; ++t) {
    const bool intra = r && t < rn ? r->frames[size_t(t)].info.type == format::FrameType::kIntra : false;
    const float x = x_of(t), half = std::clamp(0.2f * cell, 1.0f, 2.5f);
    if (!r) d->AddLine({x, b.y - 0.3f * h}, {x, b.y - 3}, theme::kAxis);
    else if (intra) d->AddRectFilled({x - half, a.y + 3}, {x + half, end}, theme::kIntra);
    else d->AddRectFilled({x - half, a.y + 0.45f * h}, {x + half, end}, theme::kPredicted);
    if (lane > 0 && t < rn) EditTick(d, EditsOf(r->frames[size_t(t)].info), x, half, b.y - 2 - lane, b.y - 2);
    if (r && t < rn && IsKeyFrame(*r, t)) KeyMark(d, x, a.y + 0.12f * h, std::max(3.0f, std::min(0.4f * cell, 6.0f)));
  }
  const float px = x_of(m.frame());
  d->AddRectFilled({px - 0.5f * cell, a.y}, {px + 0.5f * cell, b.y}, IM_COL32(255, 255, 255, 40));
  d->AddLine({px, a.y}, {px, b.y}, IM_COL32(255, 255, 255, 230), 2.0f);
  if (ImGui::IsItemActive() || (ImGui::IsItemHovered() && ImGui::IsMouseClicked(0))) {
    const int t = int(std::floor((ImGui::GetIO().MousePos.x - a.x) / cell));
    SeekFrame(m.playback, t, count);
  }
  if (ImGui::IsItemHovered()) {
    const int t = std::clamp(int(std::floor((ImGui::GetIO().MousePos.x - a.x) / cell)), 0, count - 1);
    const char* type = !r || t >= r->frame_count() ? ""
                       : r->frames[size_t(t)].info.type == format::FrameType::kIntra ? "  I-frame"
                       : IsKeyFrame(*r, t)                                            ? "  P-frame, key frame of its GoF"
                                                                                      : "  P-frame";
    const std::string edits = r && t < r->frame_count() ? EditsText(EditsOf(r->frames[size_t(t)].info)) : "";
    if (const int file = FileNumberOf(m, t); file >= 0) ImGui::SetTooltip("frame %d (file %d)%s%s", t, file, type, edits.c_str());
    else ImGui::SetTooltip("frame %d%s%s", t, type, edits.c_str());
  }
}

}  // namespace

void DrawTimelinePanel(PanelContext& c) {
  if (BeginFixedWindow("##timeline", c.layout.timeline, ImGuiWindowFlags_NoScrollbar)) {
    const int count = c.model.frame_count();
    Transport(c.model, count);
    const CodingResult* r = c.model.result.get();
    bool keys = false;
    for (int t = 0; r && t < r->frame_count() && !keys; ++t) keys = IsKeyFrame(*r, t);
    Legend(keys, r && HasEdits(*r));
    Track(c.model, count);
  }
  ImGui::End();
}

}  // namespace edmc::studio
