// The synchronized views: source M_t, decoded M'_t (key nodes, control regions) and the error
// heatmap, sharing one orbit camera; while two runs are compared the decoded and error columns
// show A | B side by side (or one of them, flipped with B). Left drag rotates, right/middle (or Shift+left) drag
// pans, the wheel zooms, a double click fits. Hovering the decoded view picks key nodes; a click
// selects one (or clears the selection).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "app/studio/focus.h"
#include "app/studio/frame_queries.h"
#include "app/studio/image_content.h"
#include "app/studio/model_queries.h"
#include "app/studio/scene.h"
#include "app/studio/ui/format.h"
#include "app/studio/ui/panels.h"
#include "app/studio/ui/theme.h"

namespace edmc::studio {

namespace {

// A constructor, not an aggregate: most titles have no `shortest`, and an aggregate initialiser
// that leaves it out warns (-Wmissing-field-initializers).
struct Titles {
  Titles(std::string l = "", std::string r = "", std::string s = "", std::string ss = "")
      : left(std::move(l)), right(std::move(r)), short_left(std::move(s)), shortest(std::move(ss)) {}
  std::string left, right;
  std::string short_left;  // when the view is too narrow for `left`
  std::string shortest;    // narrower still (empty: short_left is the last)
};

// "A  #3" and the run's name: which run a view of a comparison shows.
std::string RunTag(const Model& m, int side) {
  if (!m.comparing()) return "";
  const Run* r = m.runs.Find(side == 1 ? m.runs.b : m.runs.a);
  return std::string(side == 1 ? "B" : "A") + (r ? "  #" + std::to_string(r->id) + " " + r->name : "");
}

// The frame as the timeline labels it: by position, or by the number in its file's name.
std::string FrameLabel(const Model& m) {
  const LoadedSequence* s = m.sequence.get();
  const int t = m.frame();
  if (m.view.file_numbers && s && t < int(s->file_numbers.size()) && s->file_numbers[size_t(t)] >= 0)
    return "file " + std::to_string(s->file_numbers[size_t(t)]);
  return "frame " + std::to_string(t);
}

std::string MeanOf(const std::vector<float>* e) {
  if (!e || e->empty()) return "";
  double sum = 0;
  size_t n = 0;
  for (float v : *e)
    if (std::isfinite(v)) sum += v, ++n;
  return n ? "mean " + FormatValue(sum / double(n)) + " units" : "";
}

Titles DecodedTitles(const Model& m, int side) {
  const EncodedFrame* f = m.coded_frame(side);
  if (!f) return {"Decoded  M'_t", "", "Decoded"};
  std::string r = std::string(f->info.type == format::FrameType::kIntra ? "I-frame" : "P-frame") + "  |  GoF " +
                  std::to_string(f->info.gof);
  if (f->model) r += "  |  " + std::to_string(f->model->node_vertices.size()) + " nodes";
  const bool intra = f->info.type == format::FrameType::kIntra;
  if (ShowsBeforeResidual(m, side, false)) return {"Before residual  GT(M'_t-1)", r, "Before residual"};
  return {intra ? "Decoded  M'_t" : "Predicted  M'_t", r, intra ? "Decoded" : "Predicted"};
}

Titles TitlesOf(const Model& m, ViewId v) {
  const ImageContent content = ContentOf(m, v);
  const int side = std::max(0, content.side);
  const EncodedFrame* f = m.coded_frame(side);
  const size_t t = size_t(m.frame());
  const CodingResult* r = m.result_of(side);
  const std::string tag = RunTag(m, side);
  switch (content.kind) {
    case ImageKind::kNone: return {};
    case ImageKind::kSource: {
      const Mesh* s = m.source_frame();
      return {"Source  M_t", s ? FrameLabel(m) + "  |  " + FormatCount(s->vertex_count()) + " verts" : "", "Source"};
    }
    case ImageKind::kDecoded: {
      if (tag.empty()) return DecodedTitles(m, side);
      std::string right = f ? std::string(f->info.type == format::FrameType::kIntra ? "I" : "P") : "";
      if (f && f->model) right += "  |  " + std::to_string(f->model->node_vertices.size()) + " nodes";
      return {tag, right, tag.substr(0, tag.find(' ', 4))};
    }
    case ImageKind::kErrorDecoded: {
      const std::string what = ShowsBeforeResidual(m, side, true) ? "Error before residual" : "decoded -> source";
      if (!tag.empty()) return {tag.substr(0, tag.find(' ', 4)) + "  " + what, MeanOf(ShownErrors(m, side)), tag.substr(0, 1) + "  D -> S", tag.substr(0, 1)};
      return {"Error on M'_t:  " + what, MeanOf(ShownErrors(m, side)), "Decoded -> source", "D -> S"};
    }
    case ImageKind::kErrorSource: {
      const std::vector<float>* e = r && t < r->source_error.size() && !r->source_error[t].empty() ? &r->source_error[t] : nullptr;
      if (!tag.empty()) return {tag.substr(0, tag.find(' ', 4)) + "  source -> decoded", MeanOf(e), tag.substr(0, 1) + "  S -> D"};
      return {"Error on M_t:  source -> decoded", MeanOf(e), "Source -> decoded", "S -> D"};
    }
    case ImageKind::kDiff:
      return {"A - B error" + std::string(content.diff_on_source ? " on M_t" : " on A's M'_t"), "blue: A better, red: B",
              "A - B error", "A - B"};
  }
  return {};
}

// Why a view is empty, longest wording first, or nothing when it shows something.
std::vector<std::string> EmptyReason(const PanelContext& c, ViewId v) {
  const Model& m = c.model;
  if (!m.sequence && !m.result)
    return c.worker.busy() ? std::vector<std::string>{"Loading..."}
                           : std::vector<std::string>{"Open a sequence (O) or drop it here", "Open (O)"};
  const ImageContent content = ContentOf(m, v);
  if (content.kind == ImageKind::kSource) {
    if (m.source_frame()) return {};
    return {"No source sequence for this stream", "No source"};
  }
  if (content.kind == ImageKind::kDiff) {
    if (m.ab.valid() && m.ab.frame == m.frame()) return {};
    return {"No errors to compare in this frame", "No errors"};
  }
  const int side = std::max(0, content.side);
  const EncodedFrame* f = m.coded_frame(side);
  if (!f) {
    if (side == 1 && m.result_b) return {"Run B has no frame " + std::to_string(m.frame()), "No frame"};
    if (c.worker.busy()) return {"Encoding..."};
    return {"Press Encode (E) to see the reconstruction", "Press Encode (E)", "Encode (E)"};
  }
  if (content.kind == ImageKind::kErrorDecoded && f->vertex_error.empty()) return {"No source to compare with", "No source"};
  if (content.kind == ImageKind::kErrorSource) {
    const CodingResult* r = m.result_of(side);
    const size_t t = size_t(m.frame());
    if (!r || t >= r->source_error.size() || r->source_error[t].empty()) return {"No source to compare with", "No source"};
  }
  return {};
}

void Title(ImDrawList* d, const Rect& r, const Titles& t, float line) {
  const float h = std::floor(line + 10);
  d->AddRectFilled({r.x, r.y}, {r.x + r.w, r.y + h}, IM_COL32(27, 28, 32, 255));
  d->PushClipRect({r.x, r.y}, {r.x + r.w - 4, r.y + h}, true);
  std::vector<std::string> lefts = {t.left, t.short_left};
  if (!t.shortest.empty()) lefts.push_back(t.shortest);
  lefts.push_back("");
  const std::string left = FitText(lefts, r.w - 20);
  d->AddText({r.x + 10, r.y + 5}, theme::kText, left.c_str());
  const float w = ImGui::CalcTextSize(t.right.c_str()).x;
  if (w + ImGui::CalcTextSize(left.c_str()).x + 40 < r.w)
    d->AddText({r.x + r.w - w - 10, r.y + 5}, theme::kTextDim, t.right.c_str());
  d->PopClipRect();
}

// Under each image: what its colours mean and a few facts (never over the mesh).
void Footer(PanelContext& c, ViewId v, const Rect& r, bool any_error) {
  if (r.empty()) return;
  ImDrawList* d = ImGui::GetWindowDrawList();
  const Model& m = c.model;
  const float line = ImGui::GetTextLineHeight(), x = r.x + 12, y = r.y + 6, room = r.w - 24;
  d->AddRectFilled({r.x, r.y}, {r.x + r.w, r.y + r.h}, IM_COL32(24, 25, 28, 255));
  d->PushClipRect({r.x, r.y}, {r.x + r.w - 6, r.y + r.h}, true);
  auto dot = [&](float px, float py, ImU32 col, const char* label) {
    d->AddCircleFilled({px + 5, py + 0.5f * line}, 4.5f, col);
    d->AddText({px + 14, py}, theme::kTextDim, label);
    return px + 14 + ImGui::CalcTextSize(label).x + 16;
  };
  if (v == ViewId::kSource) {
    if (const Mesh* s = m.source_frame()) {
      const std::string v = FormatCount(s->vertex_count()), f = FormatCount(s->face_count());
      const std::string facts = FitText({v + " vertices  |  " + f + " faces", v + " verts, " + f + " faces", v + " verts"}, room);
      d->AddText({x, y}, theme::kText, facts.c_str());
      d->AddText({x, y + line + 2}, theme::kTextDim,
                 FitText({"the captured frame: its own vertices and faces", "as captured", ""}, room).c_str());
    }
  } else if (v == ViewId::kDecoded) {
    const EncodedFrame* f = m.coded_frame();
    if (f && m.view.face_origin) {
      DrawOriginLegend(d, x, y, room, CountFaceOrigins(*f));
      d->AddText({x, y + line + 2}, theme::kTextDim,
                 FitText({"faces by origin (U); deleted: this frame's DELF, translucent", "faces by origin (U)", ""}, room).c_str());
    } else if (f && f->model) {
      const bool wide = room > 2 * ImGui::CalcTextSize("selected / hovered  key node").x;
      const std::vector<double> costs = m.view.nodes_by_cost ? NodeCosts(m) : std::vector<double>{};
      float px = costs.empty() ? dot(x, y, theme::kPredicted, "key node") : DrawNodeCostLegend(d, x, y, room, costs);
      if (costs.empty() || px + ImGui::CalcTextSize("selected").x + 20 < r.x + r.w)
        px = dot(px, y, theme::kHighlight, wide && costs.empty() ? "selected / hovered" : "selected");
      if (m.view.show_regions && px + ImGui::CalcTextSize("tint: dominant node").x < r.x + r.w)
        d->AddText({px, y}, theme::kTextDim, "tint: dominant node");
      const std::string nv = FormatCount(f->mesh.vertex_count()), q = std::to_string(f->model->binding.q);
      const std::string facts = FitText({"I-frame topology: " + nv + " vertices, Q = " + q + " nodes each",
                                         nv + " vertices, Q = " + q, nv + " verts"},
                                        room);
      d->AddText({x, y + line + 2}, theme::kTextDim, facts.c_str());
    } else if (f) {
      d->AddText({x, y}, theme::kText, (FormatCount(f->mesh.vertex_count()) + " vertices").c_str());
      d->AddText({x, y + line + 2}, theme::kTextDim, "Draco I-frame: no key nodes");
    }
  } else if (any_error) {
    if (m.comparing() && m.view.ab_diff && !m.compare.flip) {  // B's half is the difference: two legends
      const float half = std::floor(0.5f * r.w);
      DrawHeatLegend(c, {r.x, r.y, half, r.h}, /*overlay=*/false);
      DrawDiffLegend(c, {r.x + half, r.y, r.w - half, r.h}, /*overlay=*/false);
    } else {
      DrawHeatLegend(c, r, /*overlay=*/false);
    }
  }
  d->PopClipRect();
}

// Rotate, pan, zoom and fit with the mouse over a view's image (the camera is shared).
void CameraInput(Model& m, const Rect& img) {
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemHovered() && io.MouseWheel != 0)  // toward what is under the cursor
    m.camera.ZoomToward(std::pow(1.12f, io.MouseWheel), io.MousePos.x - img.x, io.MousePos.y - img.y, int(img.w), int(img.h));
  if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) FitCamera(m);
  if (!ImGui::IsItemActive()) return;
  const ImVec2 d = io.MouseDelta;
  if (d.x == 0 && d.y == 0) return;
  const bool pan = io.MouseDown[ImGuiMouseButton_Right] || io.MouseDown[ImGuiMouseButton_Middle] ||
                   (io.MouseDown[ImGuiMouseButton_Left] && io.KeyShift);
  if (pan) m.camera.Pan(d.x, d.y, img.h);
  else if (io.MouseDown[ImGuiMouseButton_Left]) m.camera.RotateInView(d.x, d.y, img.h);
}

// Hover picks a node in the decoded view; a click (no drag) selects it or clears the selection.
void NodeInput(Model& m, const Rect& img, int side) {
  ImGuiIO& io = ImGui::GetIO();
  const bool dragging = ImGui::IsItemActive() && io.MouseDragMaxDistanceSqr[0] > 9;
  if (ImGui::IsItemHovered() && !dragging) {
    m.hovered_node = PickNode(m, io.MousePos.x - img.x, io.MousePos.y - img.y, int(img.w), int(img.h), side);
    m.hovered_side = side;
  }
  if (ImGui::IsItemDeactivated() && io.MouseDragMaxDistanceSqr[0] <= 9 && !io.KeyShift) {
    m.selected_node = m.hovered_side == side ? m.hovered_node : -1;
    m.selected_side = side;
  }
  if (m.hovered_node >= 0 && m.hovered_side == side && !dragging && ImGui::IsItemHovered() && m.view.tooltips && !m.present) {
    const NodeInfo n = DescribeNode(m, m.hovered_node, side);
    const std::string cost = n.cost >= 0 ? "  |  removal cost " + FormatValue(n.cost) : "";
    ImGui::SetTooltip("node %d  |  %zu vertices%s%s", n.index, n.region_vertices, cost.c_str(),
                      m.selected_node == n.index && m.selected_side == side ? "  (selected)" : "\nclick to select");
  }
}

// The frame's worst point as a ring on the image (the glyph in 3D may be small or hidden), with
// its distance when there is room.
void WorstMarker(const Model& m, const Rect& img, int side) {
  const WorstPoint* w = CurrentWorstPoint(m, side);
  if (!m.view.show_worst || !w) return;
  const glm::vec3 p = m.camera.WorldToPixel({w->position.x(), w->position.y(), w->position.z()}, int(img.w), int(img.h));
  if (!(p.z > -1 && p.z < 1) || p.x < 0 || p.y < 0 || p.x > img.w || p.y > img.h) return;
  ImDrawList* d = ImGui::GetWindowDrawList();
  const ImVec2 c{img.x + p.x, img.y + p.y};
  const ImU32 col = IM_COL32(255, 51, 217, 255);
  d->PushClipRect({img.x, img.y}, {img.x + img.w, img.y + img.h}, true);
  d->AddCircle(c, 11.0f, IM_COL32(0, 0, 0, 160), 0, 4.0f);
  d->AddCircle(c, 11.0f, col, 0, 2.0f);
  // Its size in % of the diagonal and its direction, whatever the room (the direction is what
  // says where to look: missing surface, or surface that should not be there).
  const std::string value = "worst " + (m.diag() > 0 ? FormatPercent(w->distance / m.diag()) : FormatValue(w->distance));
  const std::string dir_long = w->on_source ? "missing surface (source -> decoded)" : "off the source (decoded -> source)";
  const std::string dir = w->on_source ? "missing surface" : "off the source", arrow = w->on_source ? "S->D" : "D->S";
  const float right = img.x + img.w - c.x - 20, left = c.x - img.x - 20;
  const bool to_left = right < 0.5f * ImGui::CalcTextSize((value + " " + dir).c_str()).x && left > right;
  const float room = std::min(0.6f * img.w, to_left ? left : right);
  const std::string size = m.diag() > 0 ? FormatPercent(w->distance / m.diag()) : FormatValue(w->distance);
  const std::string label =
      FitText({value + ": " + dir_long, value + ": " + dir, value + " " + arrow, size + " " + arrow, arrow, ""}, room);
  const ImVec2 s = ImGui::CalcTextSize(label.c_str());
  // Beside the ring at its height, never over the spot itself.
  const float x = to_left ? c.x - 17 - s.x : c.x + 17, y = std::clamp(c.y - 0.5f * s.y, img.y + 2, img.y + img.h - s.y - 2);
  if (!label.empty()) {
    d->AddRectFilled({x - 2, y - 1}, {x + s.x + 2, y + s.y + 1}, theme::kOverlayBg, 3.0f);
    d->AddText({x, y}, col, label.c_str());
  }
  d->PopClipRect();
}

// A selected (or hovered) region dims the rest of the heatmap: say so on the image, so a
// darker heatmap during playback is never taken for a smaller error.
void DimmedBadge(const Model& m, const Rect& img, int side) {
  const bool selected = m.selected_node >= 0 && m.selected_side == side;
  const bool hovered = m.selected_node < 0 && m.hovered_node >= 0 && m.hovered_side == side;
  if (!selected && !hovered) return;
  const std::string node = std::to_string(selected ? m.selected_node : m.hovered_node);
  const std::string text = FitText({"region of node " + node + (selected ? " selected" : "") + ": the rest dimmed (Esc)",
                                    "node " + node + ": rest dimmed", "dimmed", ""},
                                   img.w - 16);
  if (text.empty()) return;
  ImDrawList* d = ImGui::GetWindowDrawList();
  const ImVec2 s = ImGui::CalcTextSize(text.c_str());
  d->AddRectFilled({img.x + 6, img.y + 6}, {img.x + 14 + s.x, img.y + 10 + s.y}, theme::kOverlayBg, 3.0f);
  d->AddText({img.x + 10, img.y + 8}, theme::kHighlight, text.c_str());
}

// One image of a column: its title, the picture, mouse input, and why it is empty if it is.
void DrawImage(PanelContext& c, ViewId v, const Rect& img, float title_y, bool* shows_error) {
  ImDrawList* d = ImGui::GetWindowDrawList();
  const float line = ImGui::GetTextLineHeight();
  const Rect title{img.x - 1, title_y, img.w + 2, img.y - title_y};
  Title(d, title, TitlesOf(c.model, v), line);
  ImGui::SetCursorScreenPos({img.x, img.y});
  ImGui::PushID(int(v));
  ImGui::InvisibleButton("##canvas", {img.w, img.h},
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  ImGui::PopID();
  const unsigned tex = c.scene.texture(v);
  d->AddImage(reinterpret_cast<ImTextureID>(static_cast<uintptr_t>(tex)), {img.x, img.y}, {img.x + img.w, img.y + img.h},
              {0, 1}, {1, 0});
  CameraInput(c.model, img);
  const ImageContent content = ContentOf(c.model, v);
  if (content.kind == ImageKind::kDecoded) NodeInput(c.model, img, content.side);
  if (content.kind != ImageKind::kNone) WorstMarker(c.model, img, std::max(0, content.side));
  const std::vector<std::string> empty = EmptyReason(c, v);
  if (!empty.empty()) {
    const std::string text = FitText(empty, img.w - 16);
    const ImVec2 s = ImGui::CalcTextSize(text.c_str());
    d->PushClipRect({img.x, img.y}, {img.x + img.w, img.y + img.h}, true);
    d->AddText({img.x + std::max(4.0f, 0.5f * (img.w - s.x)), img.y + 0.5f * (img.h - s.y)}, theme::kTextDim, text.c_str());
    d->PopClipRect();
  } else if (content.error()) {
    *shows_error = true;
    DimmedBadge(c.model, img, std::max(0, content.side));
  }
}

// A column: source, decoded (A | B when split) or error (A | B), with its footer.
void DrawColumn(PanelContext& c, int column) {
  const Rect& r = c.layout.views[size_t(column)];
  const std::string name = "##view_" + std::to_string(column);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {0, 0});
  if (BeginFixedWindow(name.c_str(), r, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
    bool shows_error = false;
    DrawImage(c, ViewId(column), c.layout.images[size_t(column)], r.y, &shows_error);
    const Rect& second = c.layout.images[size_t(column + 2)];
    if (column > 0 && !second.empty()) DrawImage(c, ViewId(column + 2), second, r.y, &shows_error);
    if (column == 0 && !c.layout.versus.empty()) DrawVersusPanel(c);  // comparing: the winner table
    const Rect& footer = c.layout.footers[size_t(column)];
    if (column == 2 && shows_error && footer.empty()) {  // small views: the legends as strips over them
      // In the UI's own type, also in the presentation layout: in its large type the strips had
      // room for neither the A - B range nor the whole lock ("locked 0.1 % diag" was cut).
      ImGui::PushFont(ImGui::GetIO().Fonts->Fonts[0]);
      const Rect& a = c.layout.images[2];
      const Rect& b = c.layout.images[4];
      const bool diff_a = ContentOf(c.model, ViewId::kError).kind == ImageKind::kDiff;
      const bool diff_b = !b.empty() && ContentOf(c.model, ViewId::kErrorB).kind == ImageKind::kDiff;
      if (diff_a) DrawDiffLegend(c, a, /*overlay=*/true);
      else if (diff_b) DrawHeatLegend(c, a, /*overlay=*/true), DrawDiffLegend(c, b, /*overlay=*/true);
      else DrawHeatLegend(c, b.empty() ? a : Rect{a.x, a.y, b.x + b.w - a.x, a.h}, /*overlay=*/true);
      ImGui::PopFont();
    }
    Footer(c, ViewId(column), footer, shows_error);
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace

void DrawViewsPanel(PanelContext& c) {
  c.model.hovered_node = -1;
  for (int column = 0; column < 3; ++column) DrawColumn(c, column);
}

}  // namespace edmc::studio
