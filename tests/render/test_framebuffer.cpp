// The headless context and offscreen framebuffers: sizes, orientation of ReadPixels, MSAA.
#include <gtest/gtest.h>

#include "render/framebuffer.h"
#include "render/gl.h"
#include "tests/render/gl_test_env.h"

namespace edmc::test {
namespace {

using FramebufferTest = GlTest;

TEST_F(FramebufferTest, HeadlessContextIsCore33OrLaterWithAScreen) {
  GLint major = 0, minor = 0, mask = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  EXPECT_GE(major * 10 + minor, 33) << context_->Description();
  EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_NE(context_->Description().find(" | "), std::string::npos);
  EXPECT_EQ(context_->screen().width(), 64);
  EXPECT_EQ(context_->screen().height(), 64);
}

TEST_F(FramebufferTest, OtherContextsComeAndGoWithoutStealingOurs) {
  auto second = render::HeadlessContext::Create(0, 0);
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.error().find("headless screen"), std::string::npos) << second.error();
  // Our context is still current: GL calls still reach it.
  auto fb = render::Framebuffer::Create(4, 4);
  ASSERT_TRUE(fb.ok()) << fb.error();
  EXPECT_TRUE(glIsTexture(fb->color_texture()));
  // A new context becomes current; ours owns fb, so fb's texture is unknown there.
  auto third = render::HeadlessContext::Create(8, 8);
  ASSERT_TRUE(third.ok()) << third.error();
  EXPECT_EQ((*third)->screen().width(), 8);
  EXPECT_FALSE(glIsTexture(fb->color_texture()));
  ASSERT_TRUE(context_->MakeCurrent().ok());
  third->reset();  // destroyed while ours is current: ours stays current
  EXPECT_TRUE(glIsTexture(fb->color_texture()));
}

TEST_F(FramebufferTest, RejectsBadSizes) {
  EXPECT_FALSE(render::Framebuffer::Create(0, 10).ok());
  EXPECT_FALSE(render::Framebuffer::Create(10, -3).ok());
  EXPECT_FALSE(render::Framebuffer::Create(16385, 4).ok());
  auto fb = render::Framebuffer::Create(8, 8);
  ASSERT_TRUE(fb.ok());
  EXPECT_FALSE(fb->Resize(0, 8).ok());
}

// Clears the whole target dark, then the top quarter of rows red.
void PaintTopRed(const render::Framebuffer& fb) {
  fb.Bind();
  fb.Clear({0.0f, 0.0f, 0.2f, 1.0f});
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, fb.height() * 3 / 4, fb.width(), fb.height() - fb.height() * 3 / 4);  // GL's y runs upward
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

class FramebufferSamplesTest : public GlTest, public ::testing::WithParamInterface<int> {};

TEST_P(FramebufferSamplesTest, ReadPixelsReturnsRowsTopDown) {
  auto fb = render::Framebuffer::Create(20, 12, GetParam());
  ASSERT_TRUE(fb.ok()) << fb.error();
  PaintTopRed(*fb);
  const render::Image img = fb->ReadImage();
  ASSERT_EQ(img.rgba.size(), 20u * 12u * 4u);
  auto pixel = [&](int x, int y) { return &img.rgba[(size_t(y) * 20 + x) * 4]; };
  EXPECT_EQ(pixel(5, 0)[0], 255);
  EXPECT_EQ(pixel(5, 0)[2], 0);
  EXPECT_EQ(pixel(19, 2)[0], 255);
  EXPECT_EQ(pixel(5, 11)[0], 0);
  EXPECT_EQ(pixel(5, 11)[2], 51);
  EXPECT_EQ(pixel(0, 11)[3], 255);
}

TEST_P(FramebufferSamplesTest, ResizeReallocatesAndKeepsWorking) {
  auto fb = render::Framebuffer::Create(16, 16, GetParam());
  ASSERT_TRUE(fb.ok());
  ASSERT_TRUE(fb->Resize(33, 9).ok());
  EXPECT_EQ(fb->width(), 33);
  EXPECT_EQ(fb->height(), 9);
  PaintTopRed(*fb);
  const render::Image img = fb->ReadImage();
  EXPECT_EQ(img.width, 33);
  EXPECT_EQ(img.rgba.size(), 33u * 9u * 4u);
  EXPECT_EQ(img.rgba[0], 255);
  EXPECT_TRUE(glIsTexture(fb->color_texture()));
}

INSTANTIATE_TEST_SUITE_P(Samples, FramebufferSamplesTest, ::testing::Values(0, 4));

TEST_F(FramebufferTest, ResolveRestoresTheCallersBinding) {
  auto a = render::Framebuffer::Create(8, 8, 4);
  ASSERT_TRUE(a.ok());
  GLint before = 0, after = 0;
  context_->screen().Bind();
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &before);
  a->Resolve();
  (void)a->ReadPixels();
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &after);
  EXPECT_EQ(before, after);
}

TEST_F(FramebufferTest, MovedFramebufferOwnsTheObjects) {
  auto fb = render::Framebuffer::Create(8, 8);
  ASSERT_TRUE(fb.ok());
  const unsigned tex = fb->color_texture();
  render::Framebuffer moved = std::move(*fb);
  EXPECT_EQ(moved.color_texture(), tex);
  EXPECT_EQ(fb->color_texture(), 0u);
  { render::Framebuffer gone = std::move(moved); }
  EXPECT_FALSE(glIsTexture(tex)) << "the texture is freed with its last owner";
}

}  // namespace
}  // namespace edmc::test
