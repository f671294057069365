// MeshRenderer: the mesh programs, the colormap texture and the draw call (see mesh_renderer.h).
#include "render/mesh_renderer.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "render/colormap.h"
#include "render/gl.h"

namespace edmc::render {
namespace {

constexpr int kColormapTexels = 256;

// The shader samples this texture, built from the CPU colormap, so a legend drawn with
// ColormapRgb shows exactly the rendered colours.
GLuint MakeColormapTexture(Colormap map) {
  uint8_t texels[kColormapTexels * 4];
  for (int i = 0; i < kColormapTexels; ++i) {
    const Rgb c = ColormapRgb(map, float(i) / float(kColormapTexels - 1));
    texels[4 * i] = static_cast<uint8_t>(std::lround(c.r * 255.0f));
    texels[4 * i + 1] = static_cast<uint8_t>(std::lround(c.g * 255.0f));
    texels[4 * i + 2] = static_cast<uint8_t>(std::lround(c.b * 255.0f));
    texels[4 * i + 3] = 255;
  }
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kColormapTexels, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return tex;
}

// (min, 1 / span) as the shader wants it; an empty or invalid range puts every value mid-map.
glm::vec2 ScalarRange(float lo, float hi) {
  const float span = hi - lo;
  if (!std::isfinite(lo) || !std::isfinite(span) || !(span > 0.0f)) return {std::isfinite(lo) ? lo - 0.5f : -0.5f, 1.0f};
  return {lo, 1.0f / span};
}

// Constant values for streams the mesh does not have (context state, so set before each draw).
void SetAbsentStreamDefaults(const bool* has) {
  if (!has[2]) glVertexAttrib1f(2, 0.0f);
  if (!has[3]) glVertexAttrib3f(3, 1.0f, 1.0f, 1.0f);
  if (!has[4]) glVertexAttrib1f(4, 0.0f);
  if (!has[5]) glVertexAttribI4i(5, -1, 0, 0, 0);
}

}  // namespace

Result<MeshRenderer> MeshRenderer::Create() {
  Result<GlProgram> solid = GlProgram::FromShaders({"mesh.vert", "mesh.frag"});
  if (!solid) return Error{solid.error()};
  Result<GlProgram> wire = GlProgram::FromShaders({"mesh.vert", "mesh.geom", "mesh.frag"}, "#define WIREFRAME 1\n");
  if (!wire) return Error{wire.error()};
  MeshRenderer r;
  r.solid_ = std::move(*solid);
  r.wireframe_ = std::move(*wire);
  for (int m = 0; m < kColormapCount; ++m) r.colormap_tex_[m] = MakeColormapTexture(Colormap(m));
  return r;
}

MeshRenderer::MeshRenderer(MeshRenderer&& other) noexcept
    : solid_(std::move(other.solid_)),
      wireframe_(std::move(other.wireframe_)),
      colormap_tex_() {
  for (int m = 0; m < kColormapCount; ++m) colormap_tex_[m] = std::exchange(other.colormap_tex_[m], 0);
}

MeshRenderer& MeshRenderer::operator=(MeshRenderer&& other) noexcept {
  if (this != &other) {
    if (colormap_tex_[0]) glDeleteTextures(kColormapCount, colormap_tex_);
    solid_ = std::move(other.solid_);
    wireframe_ = std::move(other.wireframe_);
    for (int m = 0; m < kColormapCount; ++m) colormap_tex_[m] = std::exchange(other.colormap_tex_[m], 0);
  }
  return *this;
}

MeshRenderer::~MeshRenderer() {
  if (colormap_tex_[0]) glDeleteTextures(kColormapCount, colormap_tex_);
}

void MeshRenderer::Draw(const GpuMesh& mesh, const ViewParams& view, const MeshStyle& style) {
  if (mesh.empty() || mesh.vao_ == 0 || colormap_tex_[0] == 0) return;
  GlProgram& p = style.wireframe ? wireframe_ : solid_;
  ColorMode mode = style.color_mode;
  if ((mode == ColorMode::kScalar && !mesh.has_[GpuMesh::kScalar]) || (mode == ColorMode::kTint && !mesh.has_[GpuMesh::kTint]))
    mode = ColorMode::kUniform;

  p.Use();
  p.Set("u_model_view", view.view);
  p.Set("u_projection", view.projection);
  p.Set("u_normal_matrix", glm::mat3(glm::transpose(glm::inverse(view.view))));
  p.Set("u_use_mask", style.use_highlight_mask && mesh.has_[GpuMesh::kMask] ? 1 : 0);
  p.Set("u_active_region", mesh.has_[GpuMesh::kRegion] ? style.highlight_region : -1);
  p.Set("u_color_mode", static_cast<int>(mode));
  p.Set("u_base_color", style.base_color);
  p.Set("u_scalar_range", ScalarRange(style.scalar_min, style.scalar_max));
  p.Set("u_colormap", 0);
  p.Set("u_no_data_color", palette::kNoData);
  p.Set("u_flat", style.shading == Shading::kFlat ? 1 : 0);
  p.Set("u_highlight_color", style.highlight_color);
  // Outline (and dim the rest) only when there is a mask to outline.
  p.Set("u_highlight_outline", style.highlight_outline && style.use_highlight_mask && mesh.has_[GpuMesh::kMask] ? 1 : 0);
  p.Set("u_outline_color", style.outline_color);
  p.Set("u_specular", style.specular);
  const float opacity = std::clamp(style.opacity, 0.0f, 1.0f);
  p.Set("u_opacity", opacity);
  if (style.wireframe) {
    p.Set("u_viewport", glm::vec2(view.viewport));
    p.Set("u_wire_color", style.wire_color);
    p.Set("u_wire_opacity", style.wire_opacity);
    p.Set("u_wire_width", style.wire_width_px);
  }
  glActiveTexture(GL_TEXTURE0);
  const int map = std::clamp(static_cast<int>(style.colormap), 0, kColormapCount - 1);
  glBindTexture(GL_TEXTURE_2D, colormap_tex_[map]);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // two-sided: the inside of holes is drawn too
  const bool blend = opacity < 1.0f;
  glDepthMask(blend ? GL_FALSE : GL_TRUE);  // a translucent surface hides nothing drawn after it
  if (blend) {
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  } else {
    glDisable(GL_BLEND);
  }
  SetAbsentStreamDefaults(mesh.has_);
  glBindVertexArray(mesh.vao_);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(3 * mesh.triangle_count_), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace edmc::render
