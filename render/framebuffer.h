// An offscreen colour + depth target. The studio draws each view into its own Framebuffer and
// shows color_texture() as an ImGui image; tests and screenshots read it back with ReadPixels.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/image_io.h"
#include "render/result.h"

namespace edmc::render {

// Needs a current GL 3.3+ context for every call, including the destructor. Move-only.
class Framebuffer {
 public:
  // width x height pixels (1..16384). samples > 1 renders multisampled (clamped to
  // GL_MAX_SAMPLES) and resolves into the colour texture; 0 or 1 renders into it directly.
  static Result<Framebuffer> Create(int width, int height, int samples = 0);

  Framebuffer() = default;
  Framebuffer(Framebuffer&& other) noexcept;
  Framebuffer& operator=(Framebuffer&& other) noexcept;
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
  ~Framebuffer();

  // Reallocates the attachments if the size differs (contents are then undefined).
  Status Resize(int width, int height);
  // Binds for drawing (the multisampled target, if any) and sets the viewport to the whole target.
  void Bind() const;
  // Clears colour (sRGB, alpha) and depth of the bound target. Call after Bind().
  void Clear(const glm::vec4& rgba) const;
  // Copies the multisampled target into the colour texture (no-op without multisampling).
  // Restores the previous framebuffer bindings.
  void Resolve() const;
  // Resolves, then returns the pixels as RGBA8, rows top-down (width * height * 4 bytes).
  std::vector<uint8_t> ReadPixels() const;
  Image ReadImage() const { return Image{width_, height_, ReadPixels()}; }

  // GL_TEXTURE_2D, RGBA8, valid after Resolve(). GL's rows run bottom-up, so show it in ImGui
  // with uv0 = (0, 1), uv1 = (1, 0).
  unsigned color_texture() const { return color_tex_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  Status Allocate();
  void Release();
  unsigned DrawFbo() const { return samples_ > 1 ? msaa_fbo_ : resolve_fbo_; }

  int width_ = 0, height_ = 0, samples_ = 0;
  unsigned resolve_fbo_ = 0, color_tex_ = 0, depth_rb_ = 0;           // single-sample target
  unsigned msaa_fbo_ = 0, msaa_color_rb_ = 0, msaa_depth_rb_ = 0;     // multisampled target
};

}  // namespace edmc::render
