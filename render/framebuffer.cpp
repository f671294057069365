// Offscreen render target (see framebuffer.h): FBO with an RGBA8 texture and a depth
// renderbuffer, plus an optional multisampled FBO blitted into it.
#include "render/framebuffer.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

#include "render/gl.h"

namespace edmc::render {
namespace {

constexpr int kMaxSide = 16384;

std::string FboStatusName(GLenum status) {
  switch (status) {
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "incomplete attachment";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "missing attachment";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "unsupported format combination";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "inconsistent multisampling";
    default: return "status " + std::to_string(status);
  }
}

// Saves and restores both framebuffer bindings around an operation.
class FramebufferBindingGuard {
 public:
  FramebufferBindingGuard() {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_);
  }
  ~FramebufferBindingGuard() {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_));
  }

 private:
  GLint draw_ = 0, read_ = 0;
};

}  // namespace

Result<Framebuffer> Framebuffer::Create(int width, int height, int samples) {
  Framebuffer fb;
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  fb.samples_ = samples > 1 ? std::min(samples, std::max<int>(max_samples, 1)) : 0;
  if (fb.samples_ == 1) fb.samples_ = 0;
  Status st = fb.Resize(width, height);
  if (!st) return Error{st.error()};
  return fb;
}

Framebuffer::Framebuffer(Framebuffer&& other) noexcept { *this = std::move(other); }

Framebuffer& Framebuffer::operator=(Framebuffer&& other) noexcept {
  if (this != &other) {
    Release();
    width_ = std::exchange(other.width_, 0);
    height_ = std::exchange(other.height_, 0);
    samples_ = std::exchange(other.samples_, 0);
    resolve_fbo_ = std::exchange(other.resolve_fbo_, 0);
    color_tex_ = std::exchange(other.color_tex_, 0);
    depth_rb_ = std::exchange(other.depth_rb_, 0);
    msaa_fbo_ = std::exchange(other.msaa_fbo_, 0);
    msaa_color_rb_ = std::exchange(other.msaa_color_rb_, 0);
    msaa_depth_rb_ = std::exchange(other.msaa_depth_rb_, 0);
  }
  return *this;
}

Framebuffer::~Framebuffer() { Release(); }

void Framebuffer::Release() {
  const GLuint fbos[] = {resolve_fbo_, msaa_fbo_};
  const GLuint rbs[] = {depth_rb_, msaa_color_rb_, msaa_depth_rb_};
  if (resolve_fbo_ || msaa_fbo_) glDeleteFramebuffers(2, fbos);
  if (depth_rb_ || msaa_color_rb_ || msaa_depth_rb_) glDeleteRenderbuffers(3, rbs);
  if (color_tex_) glDeleteTextures(1, &color_tex_);
  resolve_fbo_ = msaa_fbo_ = color_tex_ = depth_rb_ = msaa_color_rb_ = msaa_depth_rb_ = 0;
}

Status Framebuffer::Resize(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    return Error{"Framebuffer: size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1..16384"};
  if (width == width_ && height == height_ && color_tex_ != 0) return Status::Ok();
  Release();
  width_ = width;
  height_ = height;
  return Allocate();
}

Status Framebuffer::Allocate() {
  FramebufferBindingGuard guard;
  glGenTextures(1, &color_tex_);
  glBindTexture(GL_TEXTURE_2D, color_tex_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);

  glGenFramebuffers(1, &resolve_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_tex_, 0);
  if (samples_ == 0) {  // drawn into directly, so it needs its own depth
    glGenRenderbuffers(1, &depth_rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  }
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) return Error{"Framebuffer: colour target " + FboStatusName(status)};

  if (samples_ > 1) {
    glGenRenderbuffers(1, &msaa_color_rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_color_rb_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width_, height_);
    glGenRenderbuffers(1, &msaa_depth_rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_rb_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, width_, height_);
    glGenFramebuffers(1, &msaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_rb_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_rb_);
    status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      return Error{"Framebuffer: " + std::to_string(samples_) + "x multisampled target " + FboStatusName(status)};
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return Status::Ok();
}

void Framebuffer::Bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, DrawFbo());
  glViewport(0, 0, width_, height_);
}

void Framebuffer::Clear(const glm::vec4& rgba) const {
  glClearColor(rgba.r, rgba.g, rgba.b, rgba.a);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void Framebuffer::Resolve() const {
  if (samples_ <= 1 || msaa_fbo_ == 0) return;
  FramebufferBindingGuard guard;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

std::vector<uint8_t> Framebuffer::ReadPixels() const {
  if (resolve_fbo_ == 0) return {};
  Resolve();
  FramebufferBindingGuard guard;
  const size_t row = static_cast<size_t>(width_) * 4;
  std::vector<uint8_t> bottom_up(row * height_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  // GL's first row is the bottom one; images and ImGui want the top one first.
  std::vector<uint8_t> top_down(bottom_up.size());
  for (int y = 0; y < height_; ++y)
    std::memcpy(&top_down[row * y], &bottom_up[row * (height_ - 1 - y)], row);
  return top_down;
}

}  // namespace edmc::render
