#include "app/studio/scene.h"

#include <algorithm>

#include "app/studio/ab_compare.h"
#include "app/studio/frame_queries.h"
#include "app/studio/model_queries.h"
#include "render/palette.h"
#include "render/view.h"

namespace edmc::studio {

namespace {

static_assert(sizeof(Face) == 3 * sizeof(uint32_t), "faces are passed to GL as packed index triples");

// One key for "which mesh": a generation and a frame (or GoF) index, never 0 for real content.
uint64_t Key(uint64_t generation, int index) { return (generation << 24) ^ uint64_t(index + 1); }

render::MeshArrays Arrays(const Mesh& m) {
  return {m.position_data(), m.vertex_count(), m.faces.empty() ? nullptr : m.faces[0].data(), m.face_count()};
}

// A node hovered in the views previews its region; a selected node wins over the hover. Node ids
// belong to one run: the other side highlights nothing.
int HighlightedNode(const Model& model, int side) {
  if (model.selected_node >= 0) return model.selected_side == side ? model.selected_node : -1;
  return model.hovered_side == side ? model.hovered_node : -1;
}

}  // namespace

render::Result<std::unique_ptr<Scene>> Scene::Create(int samples) {
  std::unique_ptr<Scene> s(new Scene());
  auto renderer = render::MeshRenderer::Create();
  if (!renderer) return render::Error{"mesh renderer: " + renderer.error()};
  s->renderer_ = std::move(*renderer);
  auto background = render::Background::Create();
  if (!background) return render::Error{"background: " + background.error()};
  s->background_ = std::move(*background);
  for (CodedSide& side : s->sides_)
    for (render::NodeGlyphs* g : {&side.glyphs, &side.worst}) {
      auto glyphs = render::NodeGlyphs::Create();
      if (!glyphs) return render::Error{"node glyphs: " + glyphs.error()};
      *g = std::move(*glyphs);
    }
  for (ViewSet* set : {&s->fine_, &s->fast_})
    for (View& v : *set) {
      auto fb = render::Framebuffer::Create(1, 1, set == &s->fine_ ? samples : 0);
      if (!fb) return render::Error{"view framebuffer: " + fb.error()};
      v.target = std::move(*fb);
    }
  return s;
}

render::Status Scene::SetViewSize(ViewId view, int width, int height) {
  width = std::clamp(width, 1, 8192);
  height = std::clamp(height, 1, 8192);
  for (ViewSet* set : {&fine_, &fast_}) {
    View& v = (*set)[Index(view)];
    if (v.target.width() == width && v.target.height() == height) continue;
    v.valid = false;
    render::Status st = v.target.Resize(width, height);
    if (!st) return st;
  }
  return render::Status::Ok();
}

glm::ivec2 Scene::size(ViewId view) const {
  const render::Framebuffer& t = (*active_)[Index(view)].target;
  return {t.width(), t.height()};
}

void Scene::Invalidate() {
  for (ViewSet* set : {&fine_, &fast_})
    for (View& v : *set) v.valid = false;
}

void Scene::UploadSource(const Model& model) {
  const uint64_t key = model.source_frame() ? Key(model.sequence_generation, model.frame()) : 0;
  if (key == source_key_) return;
  source_key_ = key;
  if (const Mesh* m = model.source_frame(); m && !m->empty()) {
    if (!source_mesh_.Upload(Arrays(*m)).ok()) source_mesh_ = render::GpuMesh();
  } else {
    source_mesh_ = render::GpuMesh();
  }
}

bool Scene::Shows(const Model& model, ImageKind kind, int side) const {
  for (int v = 0; v < kViewCount; ++v) {
    const ImageContent c = ContentOf(model, ViewId(v));
    if (c.kind == kind && (side < 0 || c.side == side)) return true;
  }
  return false;
}

// The key of what a side shows of the current frame: run, frame, before or after the residuals,
// and the node colours.
uint64_t Scene::CodedKey(const Model& model, int side) const {
  if (!model.coded_frame(side)) return 0;
  const uint64_t key = Key(model.result_generation * 2 + uint64_t(side), model.frame());
  const bool by_cost = model.view.nodes_by_cost && !NodeCosts(model, side).empty();
  return key ^ (uint64_t(ShowsBeforeResidual(model, side, false)) << 62) ^ (uint64_t(by_cost) << 61);
}

void Scene::UploadCoded(const Model& model, int side) {
  CodedSide& c = sides_[side];
  const EncodedFrame* f = model.coded_frame(side);
  const uint64_t key = CodedKey(model, side);
  if (key == c.key) return;
  c.key = key;
  c.mask_key = 0;  // the mask and the scalars belong to the mesh; re-send them
  c.signed_scalars = c.before_scalars = false;
  if (!f || f->mesh.empty()) {
    c.mesh = render::GpuMesh();
    c.topology = 0;
    c.nodes_drawn = 0;
    return;
  }
  // Frames of a GoF share their faces while their vertex and face counts agree: inside a GoF
  // edits (method.md 7) only add vertices or remove faces, so equal counts mean equal faces.
  const std::vector<Vec3>& positions = *ShownPositions(model, side);
  const uint64_t topology = Key(model.result_generation * 2 + uint64_t(side), int(f->info.gof));
  const bool same = topology == c.topology && c.mesh.vertex_count() == f->mesh.vertex_count() &&
                    c.mesh.triangle_count() == f->mesh.face_count();
  Mesh shown;
  if (!same && &positions != &f->mesh.positions) shown = f->mesh, shown.positions = positions;
  const Mesh& upload = shown.empty() ? f->mesh : shown;
  const bool ok = same ? c.mesh.UpdatePositions(positions.data()->data(), positions.size()).ok()
                       : c.mesh.Upload(Arrays(upload)).ok();
  if (!ok) {
    c.mesh = render::GpuMesh();
    c.topology = 0;
    return;
  }
  c.topology = topology;
  if (!same)
    if (const GofOverlay* o = model.overlay(side); o && o->tints.size() == 3 * f->mesh.vertex_count())
      (void)c.mesh.SetTints(o->tints.data(), f->mesh.vertex_count());
  UploadScalars(model, side);
  const std::vector<float> centres = NodeCentres(model, side);
  c.nodes_drawn = centres.size() / 3;
  const std::vector<float> colors =
      model.view.nodes_by_cost ? NodeCostColors(NodeCosts(model, side), kNodeCostColormap) : std::vector<float>{};
  if (!centres.empty())
    (void)c.glyphs.Update(centres.data(), c.nodes_drawn, nullptr, NodeRadius(model) / model.view.node_scale,
                          colors.size() == centres.size() ? colors.data() : nullptr);
}

// The heatmap's values: the signed distance when that is shown and known, else the distance of
// M'_t or (asked for) of the prediction before its residuals.
void Scene::UploadScalars(const Model& model, int side) {
  CodedSide& c = sides_[side];
  const EncodedFrame* f = model.coded_frame(side);
  const CodingResult* r = model.result_of(side);
  if (!f || c.mesh.empty()) return;
  const size_t t = size_t(model.frame());
  const bool before = ShowsBeforeResidual(model, side, true);
  const bool want_signed = !before && model.view.signed_error && r && t < r->signed_error.size() &&
                           r->signed_error[t].size() == f->mesh.vertex_count();
  if (want_signed) (void)c.mesh.SetScalars(r->signed_error[t].data(), f->mesh.vertex_count());
  else if (const std::vector<float>* e = ShownErrors(model, side)) (void)c.mesh.SetScalars(e->data(), e->size());
  c.signed_scalars = want_signed;
  c.before_scalars = before;
}

void Scene::UploadMask(const Model& model, int side, int node) {
  CodedSide& c = sides_[side];
  const uint64_t key = c.key ^ (uint64_t(node + 2) << 48);
  if (key == c.mask_key || c.mesh.empty()) return;
  c.mask_key = key;
  c.mask_node = node;
  std::vector<uint8_t> mask = RegionMask(model, node, side);
  if (mask.size() != c.mesh.vertex_count()) mask.assign(c.mesh.vertex_count(), 0);
  (void)c.mesh.SetHighlightMask(mask.data(), mask.size());
}

// The source frame with run `side`'s source_to_decoded errors, when an image shows them.
void Scene::UploadSourceHeat(const Model& model, int side) {
  CodedSide& c = sides_[side];
  const CodingResult* r = model.result_of(side);
  const Mesh* src = model.source_frame();
  const size_t t = size_t(model.frame());
  const bool known = r && src && !src->empty() && t < r->source_error.size() && r->source_error[t].size() == src->vertex_count();
  const uint64_t key = known && Shows(model, ImageKind::kErrorSource, side) ? source_key_ ^ (CodedKey(model, side) << 1) : 0;
  if (key == c.source_heat_key) return;
  c.source_heat_key = key;
  if (!key) return;
  if (!c.source_heat.Upload(Arrays(*src)).ok() || !c.source_heat.SetScalars(r->source_error[t].data(), src->vertex_count()).ok()) {
    c.source_heat = render::GpuMesh();
    c.source_heat_key = 0;
  }
}

// The face-origin meshes of run `side`'s frame as shown, when the decoded view asks for them:
// remade with the frame or its positions (CodedKey), never while they are off.
void Scene::UploadOrigin(const Model& model, int side) {
  CodedSide& c = sides_[side];
  const EncodedFrame* f = model.coded_frame(side);
  const uint64_t key = model.view.face_origin && f && Shows(model, ImageKind::kDecoded, side) ? c.key : 0;
  if (key == c.origin_key) return;
  c.origin_key = key;
  c.origin = render::GpuMesh();
  c.deleted = render::GpuMesh();
  if (!key) return;
  const std::vector<Vec3>& positions = *ShownPositions(model, side);
  const OriginMesh o = MakeOriginMesh(*f, positions);
  if (o.triangles() > 0) {
    const render::MeshArrays a{o.positions.data(), o.positions.size() / 3, o.indices.data(), o.triangles(), o.normals.data()};
    if (!c.origin.Upload(a).ok() || !c.origin.SetTints(o.tints.data(), o.positions.size() / 3).ok()) c.origin = render::GpuMesh();
  }
  if (!f->deleted_faces.empty()) {
    const render::MeshArrays a{positions.data()->data(), positions.size(), f->deleted_faces[0].data(), f->deleted_faces.size()};
    if (!c.deleted.Upload(a).ok()) c.deleted = render::GpuMesh();
  }
}

// A - B on A's M'_t (decoded side) or on M_t (source side), when an image shows it.
void Scene::UploadDiff(const Model& model) {
  const AbFrame& ab = model.ab;
  const ImageContent content = ContentOf(model, ViewId::kErrorB);
  const bool on_source = content.diff_on_source;
  const std::vector<float>& values = on_source ? ab.diff_source : ab.diff_decoded;
  const Mesh* mesh = on_source ? model.source_frame() : model.coded_frame(0) ? &model.coded_frame(0)->mesh : nullptr;
  const bool usable = content.kind == ImageKind::kDiff && ab.valid() && ab.frame == model.frame() && mesh &&
                      values.size() == mesh->vertex_count() && !mesh->empty();
  const uint64_t key = usable ? (Key(model.result_generation, model.frame()) ^ (uint64_t(on_source) << 60)) ^
                                    (on_source ? source_key_ << 1 : 0)
                              : 0;
  if (key == diff_key_) return;
  diff_key_ = key;
  if (!key) return;
  if (!diff_mesh_.Upload(Arrays(*mesh)).ok() || !diff_mesh_.SetScalars(values.data(), values.size()).ok()) {
    diff_mesh_ = render::GpuMesh();
    diff_key_ = 0;
  }
}

// The worst point of run `side` in this frame, as one glyph.
void Scene::UploadWorst(const Model& model, int side) {
  CodedSide& c = sides_[side];
  const CodingResult* r = model.result_of(side);
  const size_t t = size_t(model.frame());
  const WorstPoint* w = r && t < r->worst.size() && r->worst[t].valid ? &r->worst[t] : nullptr;
  const uint64_t key = w ? Key(model.result_generation * 2 + uint64_t(side), model.frame()) ^ uint64_t(model.view.node_scale * 1000) : 0;
  if (key == c.worst_key) return;
  c.worst_key = key;
  c.has_worst = w && c.worst.Update(w->position.data(), 1, nullptr, 0.8f * NodeRadius(model), nullptr, render::palette::kWorst).ok();
}

Scene::ViewState Scene::StateOf(const Model& model, ViewId view) const {
  ViewState s;
  const glm::ivec2 px = size(view);
  const render::ViewParams vp = render::MakeViewParams(model.camera, px.x, px.y);
  s.view = vp.view;
  s.projection = vp.projection;
  s.wireframe = model.view.wireframe;
  s.flat = model.view.flat;
  const ImageContent content = ContentOf(model, view);
  s.kind = int(content.kind) | (content.diff_on_source ? 16 : 0);
  s.side = content.side;
  const int worst_side = std::max(0, content.side);
  s.worst_key = model.view.show_worst && sides_[worst_side].has_worst ? sides_[worst_side].worst_key : 0;
  switch (content.kind) {
    case ImageKind::kNone: return s;
    case ImageKind::kSource: s.source_key = source_key_; return s;
    case ImageKind::kDecoded: break;
    case ImageKind::kErrorDecoded:
    case ImageKind::kErrorSource:
    case ImageKind::kDiff: {
      const HeatRange r = CurrentHeatRange(model);
      s.heat_min = r.min;
      s.heat_max = r.max;
      s.colormap = int(model.view.colormap);
      break;
    }
  }
  if (content.kind == ImageKind::kDiff) {
    s.heat_key = diff_key_;
    s.heat_max = content.diff_on_source ? model.ab.range_source : model.ab.range_decoded;
    return s;
  }
  const CodedSide& c = sides_[s.side];
  s.coded_key = c.key;
  s.mask_key = c.mask_key;
  s.highlighted = HighlightedNode(model, s.side);
  if (content.kind == ImageKind::kDecoded) {
    s.regions = model.view.show_regions;
    s.nodes = model.view.show_nodes;
    s.hidden_nodes = model.view.show_hidden_nodes;
    s.node_scale = model.view.node_scale;
    s.face_origin = model.view.face_origin;
    s.origin_key = c.origin_key;
  } else if (content.kind == ImageKind::kErrorSource) {
    s.heat_key = c.source_heat_key;
  } else {
    s.signed_error = c.signed_scalars;
    s.before_error = c.before_scalars;
  }
  return s;
}

render::MeshStyle Scene::BaseStyle(const Model& model) const {
  render::MeshStyle style;
  style.shading = model.view.flat ? render::Shading::kFlat : render::Shading::kSmooth;
  style.wireframe = model.view.wireframe;
  style.wire_opacity = 0.35f;
  return style;
}

// A heatmap: the shown range through the chosen colormap (A - B: cool-warm, symmetric).
void Scene::DrawHeat(const Model& model, const render::GpuMesh& mesh, const render::ViewParams& vp, bool outline) {
  const HeatRange r = CurrentHeatRange(model);
  render::MeshStyle style = BaseStyle(model);
  style.color_mode = render::ColorMode::kScalar;
  style.scalar_min = r.min;
  style.scalar_max = r.max;
  style.colormap = model.view.colormap;
  style.specular = 0.1f;  // highlights would read as error colours
  // The selected region as an outline: a tint would change the error colours under it.
  style.use_highlight_mask = outline;
  style.highlight_outline = true;
  renderer_.Draw(mesh, vp, style);
}

void Scene::DrawWorst(const Model& model, int side, const render::ViewParams& vp) {
  const CodedSide& c = sides_[side];
  if (!model.view.show_worst || !c.has_worst) return;
  render::NodeStyle ns;
  ns.radius_scale = 1.0f;
  ns.occluded_alpha = 0.55f;  // the worst point is worth seeing through the surface
  sides_[side].worst.Draw(vp, ns);
}

// M'_t (regions tint, selected region, or its faces' origins), the faces the frame deleted
// (translucent, wire over them: they are gone, and what is behind them shows), the key nodes
// and the worst point.
void Scene::DrawDecoded(const Model& model, int side, const render::ViewParams& vp) {
  CodedSide& c = sides_[side];
  render::MeshStyle style = BaseStyle(model);
  if (model.view.face_origin && !c.origin.empty()) {
    style.color_mode = render::ColorMode::kTint;
    renderer_.Draw(c.origin, vp, style);
  } else {
    style.color_mode = model.view.show_regions && !model.view.face_origin ? render::ColorMode::kTint : render::ColorMode::kUniform;
    style.use_highlight_mask = c.mask_node >= 0;
    renderer_.Draw(c.mesh, vp, style);
  }
  if (model.view.face_origin && !c.deleted.empty()) {
    render::MeshStyle deleted = BaseStyle(model);
    deleted.base_color = render::palette::kDeleted;
    deleted.opacity = 0.45f;
    deleted.wireframe = true;
    deleted.wire_color = 0.45f * render::palette::kDeleted;  // the edges: they were faces, now gone
    deleted.wire_opacity = 0.8f;
    renderer_.Draw(c.deleted, vp, deleted);
  }
  if (model.view.show_nodes && c.nodes_drawn > 0 && !c.mesh.empty()) {
    render::NodeStyle ns;
    ns.radius_scale = model.view.node_scale;
    ns.highlighted = HighlightedNode(model, side);
    ns.show_occluded = model.view.show_hidden_nodes;
    c.glyphs.Draw(vp, ns);
  }
  if (!c.mesh.empty()) DrawWorst(model, side, vp);
}

void Scene::Draw(const Model& model, ViewId view) {
  View& v = (*active_)[Index(view)];
  const render::ViewParams vp = render::MakeViewParams(model.camera, v.target.width(), v.target.height());
  v.target.Bind();
  v.target.Clear({0, 0, 0, 1});
  background_.Draw();
  render::MeshStyle style = BaseStyle(model);
  const ImageContent content = ContentOf(model, view);
  const int side = content.side;
  switch (content.kind) {
    case ImageKind::kNone: break;
    case ImageKind::kSource:
      renderer_.Draw(source_mesh_, vp, style);
      DrawWorst(model, 0, vp);
      break;
    case ImageKind::kDecoded: DrawDecoded(model, side, vp); break;
    case ImageKind::kErrorDecoded:
      if (ShownErrors(model, side)) {
        DrawHeat(model, sides_[side].mesh, vp, sides_[side].mask_node >= 0);
        DrawWorst(model, side, vp);
      }
      break;
    case ImageKind::kErrorSource:
      if (sides_[side].source_heat_key) {
        DrawHeat(model, sides_[side].source_heat, vp, false);
        DrawWorst(model, side, vp);
      }
      break;
    case ImageKind::kDiff:
      if (diff_key_) {
        const float r = content.diff_on_source ? model.ab.range_source : model.ab.range_decoded;
        const float range = r > 0 ? r : 1e-6f;
        style.color_mode = render::ColorMode::kScalar;
        style.scalar_min = -range;
        style.scalar_max = range;
        style.colormap = render::Colormap::kCoolWarm;  // blue: A better, grey: equal, red: B better
        style.specular = 0.1f;
        renderer_.Draw(diff_mesh_, vp, style);
        DrawWorst(model, 0, vp);
      }
      break;
  }
  v.target.Resolve();
  ++redraws_;
}

void Scene::Render(const Model& model) {
  UploadSource(model);
  for (int side = 0; side < 2; ++side) {
    UploadCoded(model, side);
    CodedSide& c = sides_[side];
    const size_t t = size_t(model.frame());
    const CodingResult* r = model.result_of(side);
    const bool can_sign = r && t < r->signed_error.size() && !r->signed_error[t].empty();
    const bool before = ShowsBeforeResidual(model, side, true);
    if (c.before_scalars != before || c.signed_scalars != (model.view.signed_error && can_sign && !before))
      UploadScalars(model, side);
    UploadMask(model, side, HighlightedNode(model, side));
    UploadSourceHeat(model, side);
    UploadOrigin(model, side);
    UploadWorst(model, side);
  }
  UploadDiff(model);
  for (int i = 0; i < kViewCount; ++i) {
    View& v = (*active_)[size_t(i)];
    const ViewState state = StateOf(model, ViewId(i));
    if (v.valid && state == v.drawn) continue;
    Draw(model, ViewId(i));
    v.drawn = state;
    v.valid = true;
  }
}

}  // namespace edmc::studio
