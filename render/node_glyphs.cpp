// Instanced node spheres (see node_glyphs.h). Instance data is interleaved
// (centre xyz, radius, colour rgb: 7 floats) in one buffer with attribute divisor 1.
#include "render/node_glyphs.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "render/gl.h"
#include "render/icosphere.h"

namespace edmc::render {
namespace {

constexpr std::size_t kMaxNodes = std::size_t(1) << 20;
constexpr int kInstanceFloats = 7;

}  // namespace

Result<NodeGlyphs> NodeGlyphs::Create(int subdivisions) {
  Result<GlProgram> program = GlProgram::FromShaders({"nodes.vert", "nodes.frag"});
  if (!program) return Error{program.error()};
  NodeGlyphs g;
  g.program_ = std::move(*program);
  const PlainMesh sphere = MakeIcosphere(subdivisions);
  g.sphere_index_count_ = static_cast<int>(sphere.indices.size());

  glGenVertexArrays(1, &g.vao_);
  glGenBuffers(1, &g.sphere_vbo_);
  glGenBuffers(1, &g.sphere_ibo_);
  glGenBuffers(1, &g.instance_vbo_);
  glBindVertexArray(g.vao_);
  glBindBuffer(GL_ARRAY_BUFFER, g.sphere_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sphere.positions.size() * sizeof(float)), sphere.positions.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.sphere_ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(sphere.indices.size() * sizeof(uint32_t)), sphere.indices.data(), GL_STATIC_DRAW);

  glBindBuffer(GL_ARRAY_BUFFER, g.instance_vbo_);
  const GLsizei stride = kInstanceFloats * sizeof(float);
  const int sizes[3] = {3, 1, 3};  // centre, radius, colour
  size_t offset = 0;
  for (int a = 0; a < 3; ++a) {
    glEnableVertexAttribArray(1 + a);
    glVertexAttribPointer(1 + a, sizes[a], GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset * sizeof(float)));
    glVertexAttribDivisor(1 + a, 1);
    offset += static_cast<size_t>(sizes[a]);
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return g;
}

NodeGlyphs::NodeGlyphs(NodeGlyphs&& other) noexcept { *this = std::move(other); }

NodeGlyphs& NodeGlyphs::operator=(NodeGlyphs&& other) noexcept {
  if (this != &other) {
    Release();
    program_ = std::move(other.program_);
    vao_ = std::exchange(other.vao_, 0);
    sphere_vbo_ = std::exchange(other.sphere_vbo_, 0);
    sphere_ibo_ = std::exchange(other.sphere_ibo_, 0);
    instance_vbo_ = std::exchange(other.instance_vbo_, 0);
    sphere_index_count_ = std::exchange(other.sphere_index_count_, 0);
    count_ = std::exchange(other.count_, 0);
  }
  return *this;
}

NodeGlyphs::~NodeGlyphs() { Release(); }

void NodeGlyphs::Release() {
  if (vao_ == 0) return;
  glDeleteVertexArrays(1, &vao_);
  const GLuint buffers[] = {sphere_vbo_, sphere_ibo_, instance_vbo_};
  glDeleteBuffers(3, buffers);
  vao_ = sphere_vbo_ = sphere_ibo_ = instance_vbo_ = 0;
}

Status NodeGlyphs::Update(const float* centers_xyz, std::size_t count, const float* radii, float default_radius,
                          const float* rgb, const glm::vec3& default_color) {
  if (vao_ == 0) return Error{"NodeGlyphs::Update: not created"};
  if (count > kMaxNodes) return Error{"NodeGlyphs::Update: " + std::to_string(count) + " nodes exceed 2^20"};
  if (count > 0 && centers_xyz == nullptr) return Error{"NodeGlyphs::Update: centres are null"};
  std::vector<float> data(count * kInstanceFloats);
  for (std::size_t i = 0; i < count; ++i) {
    const float r = radii ? radii[i] : default_radius;
    const float* c = centers_xyz + 3 * i;
    if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
      return Error{"NodeGlyphs::Update: centre of node " + std::to_string(i) + " is not finite"};
    if (!std::isfinite(r) || r < 0.0f) return Error{"NodeGlyphs::Update: radius of node " + std::to_string(i) + " is negative or not finite"};
    float* d = &data[i * kInstanceFloats];
    d[0] = c[0], d[1] = c[1], d[2] = c[2], d[3] = r;
    d[4] = rgb ? rgb[3 * i] : default_color.r;
    d[5] = rgb ? rgb[3 * i + 1] : default_color.g;
    d[6] = rgb ? rgb[3 * i + 2] : default_color.b;
  }
  glBindBuffer(GL_ARRAY_BUFFER, instance_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  count_ = count;
  return Status::Ok();
}

void NodeGlyphs::DrawPass(const ViewParams& view, const NodeStyle& style, float alpha) {
  program_.Set("u_view", view.view);
  program_.Set("u_projection", view.projection);
  program_.Set("u_radius_scale", style.radius_scale);
  program_.Set("u_highlight", style.highlighted);
  program_.Set("u_highlight_scale", style.highlight_scale);
  program_.Set("u_highlight_color", style.highlight_color);
  program_.Set("u_alpha", alpha);
  glBindVertexArray(vao_);
  glDrawElementsInstanced(GL_TRIANGLES, sphere_index_count_, GL_UNSIGNED_INT, nullptr, static_cast<GLsizei>(count_));
  glBindVertexArray(0);
}

void NodeGlyphs::Draw(const ViewParams& view, const NodeStyle& style) {
  if (vao_ == 0 || count_ == 0) return;
  program_.Use();
  glEnable(GL_DEPTH_TEST);
  // The sphere is closed and wound outward: culling its back halves keeps the ghost pass from
  // drawing each hidden sphere twice.
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  if (style.show_occluded && style.occluded_alpha > 0.0f) {
    // Ghost pass: only where something nearer is already drawn, blended, depth left as is.
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    DrawPass(view, style, style.occluded_alpha);
    glDisable(GL_BLEND);
  }
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  DrawPass(view, style, 1.0f);
  glDisable(GL_CULL_FACE);
}

}  // namespace edmc::render

