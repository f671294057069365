// The GL side of the studio: GpuMesh objects uploaded from the Model's plain arrays, the key-node
// glyphs, and the three views (source M_t, decoded M'_t, error heatmap) drawn into their own
// Framebuffers, which the views panel shows with ImGui::Image. A view is redrawn only when what
// it shows changed (software GL is slow). Main thread only, with the GL context current; destroy
// it before the context.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "app/studio/model.h"
#include "app/studio/options.h"
#include "render/background.h"
#include "render/framebuffer.h"
#include "render/mesh_renderer.h"
#include "render/node_glyphs.h"

namespace edmc::studio {

class Scene {
 public:
  // Compiles the programs and makes 1x1 views. samples > 1: the still views are multisampled
  // (anti-aliased); while the picture moves, views are drawn without (3x faster with llvmpipe).
  static render::Result<std::unique_ptr<Scene>> Create(int samples = 4);

  // Moving (camera dragged, playback): draw the fast, aliased set. Call before the UI uses
  // texture(), so the texture shown is the one Render draws this frame.
  void SetInteractive(bool moving) { active_ = moving ? &fast_ : &fine_; }

  // Pixel size of a view's image (clamped to 1..8192). Reallocates only on a change.
  render::Status SetViewSize(ViewId view, int width, int height);
  // Uploads what changed in the model, then redraws the views whose inputs changed.
  void Render(const Model& model);
  // Forgets what is drawn, so the next Render redraws every view.
  void Invalidate();

  unsigned texture(ViewId view) const { return (*active_)[Index(view)].target.color_texture(); }
  glm::ivec2 size(ViewId view) const;
  render::Image ReadView(ViewId view) const { return (*active_)[Index(view)].target.ReadImage(); }
  size_t nodes_drawn() const { return nodes_drawn_; }
  int redraws() const { return redraws_; }  // views drawn so far (to check the caching)

 private:
  // Everything a view's picture depends on; a view is redrawn when this changes.
  struct ViewState {
    uint64_t source_key = 0, coded_key = 0, mask_key = 0;
    glm::mat4 view{0.0f}, projection{0.0f};
    bool wireframe = false, flat = false, regions = false, nodes = false, hidden_nodes = false;
    float node_scale = 0, heat_min = 0, heat_max = 0;
    int highlighted = -2;
    bool operator==(const ViewState&) const = default;
  };
  struct View {
    render::Framebuffer target;
    ViewState drawn;
    bool valid = false;
  };

  Scene() = default;
  static size_t Index(ViewId v) { return size_t(v); }
  void UploadSource(const Model& model);
  void UploadCoded(const Model& model);
  void UploadMask(const Model& model, int node);
  ViewState StateOf(const Model& model, ViewId view) const;
  void Draw(const Model& model, ViewId view);
  render::MeshStyle BaseStyle(const Model& model) const;

  render::MeshRenderer renderer_;
  render::Background background_;
  render::NodeGlyphs glyphs_;
  using ViewSet = std::array<View, kViewCount>;
  ViewSet fine_, fast_;
  ViewSet* active_ = &fine_;
  render::GpuMesh source_mesh_, coded_mesh_;
  uint64_t source_key_ = 0, coded_key_ = 0, coded_topology_ = 0, mask_key_ = 0;
  int mask_node_ = -1;
  size_t nodes_drawn_ = 0;
  int redraws_ = 0;
};

}  // namespace edmc::studio
