// Drawing triangle meshes given as plain arrays: a GpuMesh holds one mesh's buffers, a
// MeshRenderer holds the programs and draws any GpuMesh into the bound target with a MeshStyle.
//
//   auto renderer = MeshRenderer::Create();        // once, with a current GL context
//   GpuMesh mesh;
//   mesh.Upload({xyz, vertex_count, indices, triangle_count});
//   mesh.SetScalars(error, vertex_count);           // optional per-vertex data
//   framebuffer.Bind(); framebuffer.Clear(...);
//   renderer->Draw(mesh, MakeViewParams(camera, w, h), style);
//   mesh.UpdatePositions(next_xyz, vertex_count);   // playback, same topology
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/colormap.h"
#include "render/gl_program.h"
#include "render/palette.h"
#include "render/result.h"
#include "render/view.h"

namespace edmc::render {

// A triangle mesh as plain arrays; nothing is owned.
struct MeshArrays {
  const float* positions = nullptr;  // vertex_count * 3 floats (x, y, z)
  std::size_t vertex_count = 0;
  const uint32_t* indices = nullptr;  // triangle_count * 3 vertex indices
  std::size_t triangle_count = 0;
  const float* normals = nullptr;  // optional vertex_count * 3; computed from the faces if null
};

// Checks sizes, null pointers, finite positions and every index < vertex_count. The error names
// the first offending element. Safe on untrusted arrays (of the stated sizes).
Status ValidateMeshArrays(const MeshArrays& mesh);

// Area-weighted vertex normals (the sum of the unnormalised face normals around each vertex),
// normalised; vertices without a non-degenerate face get (0, 0, 1). Indices must be valid.
std::vector<float> ComputeVertexNormals(const float* positions, std::size_t vertex_count,
                                        const uint32_t* indices, std::size_t triangle_count);

// One mesh on the GPU. Needs a current GL 3.3+ context for every call, including the
// destructor. Move-only. Every Set*/Update* fails, with nothing changed, if the count does not
// match the uploaded vertex count or the pointer is null.
class GpuMesh {
 public:
  GpuMesh() = default;
  GpuMesh(GpuMesh&& other) noexcept;
  GpuMesh& operator=(GpuMesh&& other) noexcept;
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  ~GpuMesh();

  // Replaces the mesh (new topology). Drops scalars, tints, mask and regions.
  Status Upload(const MeshArrays& mesh);
  // New positions for the same topology (playback); normals recomputed unless given.
  Status UpdatePositions(const float* positions, std::size_t vertex_count, const float* normals = nullptr);
  // One scalar per vertex for ColorMode::kScalar (NaN is drawn as "no data").
  Status SetScalars(const float* scalars, std::size_t count);
  // One sRGB colour per vertex (3 floats in [0, 1]) for ColorMode::kTint.
  Status SetTints(const float* rgb, std::size_t count);
  // Non-zero marks a vertex highlighted when MeshStyle::use_highlight_mask is set (e.g. the
  // control region of the selected node, which overlaps other regions).
  Status SetHighlightMask(const uint8_t* mask, std::size_t count);
  // One region id per vertex; vertices with id == MeshStyle::highlight_region are highlighted.
  Status SetRegions(const int32_t* region_ids, std::size_t count);

  std::size_t vertex_count() const { return vertex_count_; }
  std::size_t triangle_count() const { return triangle_count_; }
  bool empty() const { return triangle_count_ == 0; }
  // Axis-aligned bounds of the current positions (for Camera::Fit).
  glm::vec3 bounds_min() const { return bounds_min_; }
  glm::vec3 bounds_max() const { return bounds_max_; }

 private:
  friend class MeshRenderer;
  enum Stream { kPosition, kNormal, kScalar, kTint, kMask, kRegion, kStreamCount };

  void Release();
  void EnsureObjects();
  void StoreStream(Stream s, const void* data, std::size_t bytes);
  Status CheckCount(const void* data, std::size_t count, const char* what) const;
  void UpdateBounds(const float* positions);

  unsigned vao_ = 0;
  unsigned index_buffer_ = 0;
  unsigned buffers_[kStreamCount] = {};
  bool has_[kStreamCount] = {};
  std::size_t vertex_count_ = 0;
  std::size_t triangle_count_ = 0;
  std::vector<uint32_t> indices_;  // kept to recompute normals on UpdatePositions
  glm::vec3 bounds_min_{0.0f}, bounds_max_{0.0f};
};

enum class ColorMode { kUniform, kScalar, kTint };
enum class Shading { kSmooth, kFlat };

struct MeshStyle {
  Shading shading = Shading::kSmooth;
  ColorMode color_mode = ColorMode::kUniform;
  glm::vec3 base_color = palette::kMaterial;  // sRGB, for kUniform
  float scalar_min = 0.0f;                    // kScalar: maps to the colormap's start
  float scalar_max = 1.0f;                    // ... and end (values outside are clamped)
  Colormap colormap = Colormap::kTurbo;       // kScalar: which map
  float specular = 0.22f;
  // Below 1: blended over what is drawn (depth tested, not written), so what lies behind shows;
  // the target's alpha is left as it was (the studio shows view textures through ImGui).
  float opacity = 1.0f;

  bool wireframe = false;
  glm::vec3 wire_color = palette::kWire;
  float wire_opacity = 0.6f;
  float wire_width_px = 1.0f;

  bool use_highlight_mask = false;  // highlight vertices marked by GpuMesh::SetHighlightMask
  int highlight_region = -1;        // highlight vertices with this region id; -1: none
  glm::vec3 highlight_color = palette::kHighlight;
  // Outline instead of fill: the highlighted part keeps its colours (a heatmap stays readable)
  // and a line of outline_color is drawn where the highlight ends (the 0.5 level of the
  // highlight interpolated over the triangles, about 2 px wide); the rest is drawn at half
  // brightness, so a highlighted part with no border of its own still stands out.
  bool highlight_outline = false;
  glm::vec3 outline_color{1.0f, 1.0f, 1.0f};
};

// Programs and the colormap texture shared by all meshes. Needs a current GL 3.3+ context for
// every call, including the destructor. Move-only.
class MeshRenderer {
 public:
  // Compiles the programs; the error carries the driver's log.
  static Result<MeshRenderer> Create();

  MeshRenderer() = default;
  MeshRenderer(MeshRenderer&& other) noexcept;
  MeshRenderer& operator=(MeshRenderer&& other) noexcept;
  ~MeshRenderer();

  // Draws into the bound framebuffer with depth testing (leaves GL_DEPTH_TEST enabled, depth
  // writes on, culling and blending disabled). An empty mesh draws nothing. A colour mode whose per-vertex data is
  // missing draws as kUniform.
  void Draw(const GpuMesh& mesh, const ViewParams& view, const MeshStyle& style);

 private:
  GlProgram solid_;      // mesh.vert + mesh.frag
  GlProgram wireframe_;  // mesh.vert + mesh.geom + mesh.frag with WIREFRAME
  unsigned colormap_tex_[kColormapCount] = {};
};

}  // namespace edmc::render
