// The GL side of the studio: GpuMesh objects uploaded from the Model's plain arrays, the key-node
// and worst-point glyphs, and the views drawn into their own Framebuffers, which the views panel
// shows with ImGui::Image. What each image shows comes from ContentOf (image_content.h): the
// source, a run's decoded frame, a heatmap of either direction, or A - B. A view is redrawn only
// when what it shows changed (software GL is slow). Main thread only, with the GL context
// current; destroy it before the context.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "app/studio/image_content.h"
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
  size_t nodes_drawn(int side = 0) const { return sides_[side & 1].nodes_drawn; }
  int redraws() const { return redraws_; }  // views drawn so far (to check the caching)

  // Which run a view shows: -1 the source, 0 run A, 1 run B (the B views, or flipped to B).
  static int SideOf(const Model& model, ViewId view) { return ContentOf(model, view).side; }

 private:
  // Everything a view's picture depends on; a view is redrawn when this changes.
  struct ViewState {
    uint64_t source_key = 0, coded_key = 0, mask_key = 0, heat_key = 0, worst_key = 0;
    glm::mat4 view{0.0f}, projection{0.0f};
    bool wireframe = false, flat = false, regions = false, nodes = false, hidden_nodes = false, signed_error = false;
    bool before_error = false;  // the heatmap of the prediction before its residuals
    bool face_origin = false;
    uint64_t origin_key = 0;
    float node_scale = 0, heat_min = 0, heat_max = 0;
    int highlighted = -2, side = -1, colormap = 0, kind = 0;
    bool operator==(const ViewState&) const = default;
  };
  // What one run (A or B) shows of the current frame: its mesh on the GPU, the source frame with
  // its source_to_decoded errors, its key nodes and its worst point.
  struct CodedSide {
    render::GpuMesh mesh;
    render::GpuMesh source_heat;
    // ViewSettings::face_origin: the mesh in its faces' origin colours, and the faces the frame
    // deleted (either may be empty), made for the frame and positions of `origin_key`.
    render::GpuMesh origin, deleted;
    uint64_t origin_key = 0;
    render::NodeGlyphs glyphs, worst;
    uint64_t key = 0, topology = 0, mask_key = 0, source_heat_key = 0, worst_key = 0;
    int mask_node = -1;
    bool signed_scalars = false;
    bool before_scalars = false;  // the scalars are the errors before the residuals
    bool has_worst = false;
    size_t nodes_drawn = 0;
  };
  struct View {
    render::Framebuffer target;
    ViewState drawn;
    bool valid = false;
  };

  Scene() = default;
  static size_t Index(ViewId v) { return size_t(v); }
  bool Shows(const Model& model, ImageKind kind, int side) const;
  void UploadSource(const Model& model);
  uint64_t CodedKey(const Model& model, int side) const;
  void UploadCoded(const Model& model, int side);
  void UploadScalars(const Model& model, int side);
  void UploadMask(const Model& model, int side, int node);
  void UploadSourceHeat(const Model& model, int side);
  void UploadOrigin(const Model& model, int side);
  void DrawDecoded(const Model& model, int side, const render::ViewParams& vp);
  void UploadWorst(const Model& model, int side);
  void UploadDiff(const Model& model);
  ViewState StateOf(const Model& model, ViewId view) const;
  void Draw(const Model& model, ViewId view);
  void DrawHeat(const Model& model, const render::GpuMesh& mesh, const render::ViewParams& vp, bool outline);
  void DrawWorst(const Model& model, int side, const render::ViewParams& vp);
  render::MeshStyle BaseStyle(const Model& model) const;

  render::MeshRenderer renderer_;
  render::Background background_;
  using ViewSet = std::array<View, kViewCount>;
  ViewSet fine_, fast_;
  ViewSet* active_ = &fine_;
  render::GpuMesh source_mesh_;
  uint64_t source_key_ = 0;
  CodedSide sides_[2];
  render::GpuMesh diff_mesh_;  // A's M'_t or M_t with A - B
  uint64_t diff_key_ = 0;
  int redraws_ = 0;
};

}  // namespace edmc::studio
