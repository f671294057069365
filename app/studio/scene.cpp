#include "app/studio/scene.h"

#include <algorithm>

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

// A node hovered in the views previews its region; a selected node wins over the hover.
int HighlightedNode(const Model& model) { return model.selected_node >= 0 ? model.selected_node : model.hovered_node; }

}  // namespace

render::Result<std::unique_ptr<Scene>> Scene::Create(int samples) {
  std::unique_ptr<Scene> s(new Scene());
  auto renderer = render::MeshRenderer::Create();
  if (!renderer) return render::Error{"mesh renderer: " + renderer.error()};
  s->renderer_ = std::move(*renderer);
  auto background = render::Background::Create();
  if (!background) return render::Error{"background: " + background.error()};
  s->background_ = std::move(*background);
  auto glyphs = render::NodeGlyphs::Create();
  if (!glyphs) return render::Error{"node glyphs: " + glyphs.error()};
  s->glyphs_ = std::move(*glyphs);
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

void Scene::UploadCoded(const Model& model) {
  const EncodedFrame* f = model.coded_frame();
  const uint64_t key = f ? Key(model.result_generation, model.frame()) : 0;
  if (key == coded_key_) return;
  coded_key_ = key;
  mask_key_ = 0;  // the mask belongs to the mesh; re-send it
  if (!f || f->mesh.empty()) {
    coded_mesh_ = render::GpuMesh();
    coded_topology_ = 0;
    nodes_drawn_ = 0;
    return;
  }
  // Every frame of a GoF has the decoded I-frame's topology: only positions change.
  const uint64_t topology = Key(model.result_generation, int(f->info.gof));
  const bool same = topology == coded_topology_ && coded_mesh_.vertex_count() == f->mesh.vertex_count();
  const bool ok = same ? coded_mesh_.UpdatePositions(f->mesh.position_data(), f->mesh.vertex_count()).ok()
                       : coded_mesh_.Upload(Arrays(f->mesh)).ok();
  if (!ok) {
    coded_mesh_ = render::GpuMesh();
    coded_topology_ = 0;
    return;
  }
  coded_topology_ = topology;
  if (!same)
    if (const GofOverlay* o = model.overlay(); o && o->tints.size() == 3 * f->mesh.vertex_count())
      (void)coded_mesh_.SetTints(o->tints.data(), f->mesh.vertex_count());
  if (f->vertex_error.size() == f->mesh.vertex_count())
    (void)coded_mesh_.SetScalars(f->vertex_error.data(), f->vertex_error.size());
  const std::vector<float> centres = NodeCentres(model);
  nodes_drawn_ = centres.size() / 3;
  if (!centres.empty()) (void)glyphs_.Update(centres.data(), nodes_drawn_, nullptr, NodeRadius(model) / model.view.node_scale);
}

void Scene::UploadMask(const Model& model, int node) {
  const uint64_t key = coded_key_ ^ (uint64_t(node + 2) << 48);
  if (key == mask_key_ || coded_mesh_.empty()) return;
  mask_key_ = key;
  mask_node_ = node;
  std::vector<uint8_t> mask = RegionMask(model, node);
  if (mask.size() != coded_mesh_.vertex_count()) mask.assign(coded_mesh_.vertex_count(), 0);
  (void)coded_mesh_.SetHighlightMask(mask.data(), mask.size());
}

Scene::ViewState Scene::StateOf(const Model& model, ViewId view) const {
  ViewState s;
  const glm::ivec2 px = size(view);
  const render::ViewParams vp = render::MakeViewParams(model.camera, px.x, px.y);
  s.view = vp.view;
  s.projection = vp.projection;
  s.wireframe = model.view.wireframe;
  s.flat = model.view.flat;
  if (view == ViewId::kSource) {
    s.source_key = source_key_;
    return s;
  }
  s.coded_key = coded_key_;
  if (view == ViewId::kDecoded) {
    s.mask_key = mask_key_;
    s.regions = model.view.show_regions;
    s.nodes = model.view.show_nodes;
    s.hidden_nodes = model.view.show_hidden_nodes;
    s.node_scale = model.view.node_scale;
    s.highlighted = HighlightedNode(model);
  } else {
    const HeatRange r = CurrentHeatRange(model);
    s.heat_min = r.min;
    s.heat_max = r.max;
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

void Scene::Draw(const Model& model, ViewId view) {
  View& v = (*active_)[Index(view)];
  const render::ViewParams vp = render::MakeViewParams(model.camera, v.target.width(), v.target.height());
  v.target.Bind();
  v.target.Clear({0, 0, 0, 1});
  background_.Draw();
  render::MeshStyle style = BaseStyle(model);
  if (view == ViewId::kSource) {
    renderer_.Draw(source_mesh_, vp, style);
  } else if (view == ViewId::kDecoded) {
    style.color_mode = model.view.show_regions ? render::ColorMode::kTint : render::ColorMode::kUniform;
    style.use_highlight_mask = mask_node_ >= 0;
    renderer_.Draw(coded_mesh_, vp, style);
    if (model.view.show_nodes && nodes_drawn_ > 0 && !coded_mesh_.empty()) {
      render::NodeStyle ns;
      ns.radius_scale = model.view.node_scale;
      ns.highlighted = HighlightedNode(model);
      ns.show_occluded = model.view.show_hidden_nodes;
      glyphs_.Draw(vp, ns);
    }
  } else {
    const HeatRange r = CurrentHeatRange(model);
    style.color_mode = render::ColorMode::kScalar;
    style.scalar_min = r.min;
    style.scalar_max = r.max;
    style.specular = 0.1f;  // highlights would read as error colours
    const EncodedFrame* f = model.coded_frame();
    if (f && f->vertex_error.size() == f->mesh.vertex_count()) renderer_.Draw(coded_mesh_, vp, style);
  }
  v.target.Resolve();
  ++redraws_;
}

void Scene::Render(const Model& model) {
  UploadSource(model);
  UploadCoded(model);
  UploadMask(model, HighlightedNode(model));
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
