// Key nodes drawn as instanced spheres: one low-poly sphere mesh, per-instance centre, radius and
// colour; the highlighted node is drawn bigger and brighter. Nodes hidden behind the surface can
// show through faintly, so the whole layout stays readable.
#pragma once

#include <cstddef>

#include <glm/glm.hpp>

#include "render/gl_program.h"
#include "render/palette.h"
#include "render/result.h"
#include "render/view.h"

namespace edmc::render {

struct NodeStyle {
  float radius_scale = 1.0f;       // multiplies every radius (a UI slider)
  int highlighted = -1;            // node index drawn bigger and brighter; -1: none
  float highlight_scale = 1.6f;
  glm::vec3 highlight_color = palette::kHighlight;
  bool show_occluded = true;       // draw nodes behind the surface as faint ghosts
  float occluded_alpha = 0.28f;
};

// Needs a current GL 3.3+ context for every call, including the destructor. Move-only.
class NodeGlyphs {
 public:
  // Builds the sphere mesh (icosphere of `subdivisions`, 2 gives 320 triangles) and the program.
  static Result<NodeGlyphs> Create(int subdivisions = 2);

  NodeGlyphs() = default;
  NodeGlyphs(NodeGlyphs&& other) noexcept;
  NodeGlyphs& operator=(NodeGlyphs&& other) noexcept;
  NodeGlyphs(const NodeGlyphs&) = delete;
  NodeGlyphs& operator=(const NodeGlyphs&) = delete;
  ~NodeGlyphs();

  // Replaces all instances: centers_xyz holds count x 3 floats; radii (count floats) and rgb
  // (count x 3 sRGB floats) may be null, then every node gets default_radius / default_color.
  // Fails, with nothing changed, on a null centres pointer, non-finite centres or radii, or more
  // than 2^20 nodes.
  Status Update(const float* centers_xyz, std::size_t count, const float* radii, float default_radius,
                const float* rgb = nullptr, const glm::vec3& default_color = palette::kAccent);

  // Draws into the bound framebuffer, depth-tested against what is already there (draw the mesh
  // first). Leaves depth testing enabled and blending disabled.
  void Draw(const ViewParams& view, const NodeStyle& style);

  std::size_t count() const { return count_; }

 private:
  void Release();
  void DrawPass(const ViewParams& view, const NodeStyle& style, float alpha);

  GlProgram program_;
  unsigned vao_ = 0, sphere_vbo_ = 0, sphere_ibo_ = 0, instance_vbo_ = 0;
  int sphere_index_count_ = 0;
  std::size_t count_ = 0;
};

}  // namespace edmc::render
