// What MeshRenderer draws, checked on pixels of small headless renders (no golden files): colour
// modes, highlight, playback updates, shading and wireframe variants, and bad input.
#include <gtest/gtest.h>

#include <limits>

#include "render/gl.h"
#include "render/mesh_renderer.h"
#include "tests/render/gl_test_env.h"
#include "tests/render/scenes.h"

namespace edmc::test {
namespace {

constexpr int kSize = 48;

struct Px {
  int r, g, b;
};

class MeshRendererTest : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    auto fb = render::Framebuffer::Create(kSize, kSize);
    ASSERT_TRUE(fb.ok()) << fb.error();
    fb_ = std::move(*fb);
    auto r = render::MeshRenderer::Create();
    ASSERT_TRUE(r.ok()) << r.error();
    renderer_ = std::move(*r);
    sphere_ = render::MakeIcosphere(3);
    ASSERT_TRUE(mesh_.Upload(Arrays(sphere_)).ok());
  }
  static render::MeshArrays Arrays(const render::PlainMesh& m) {
    return {m.positions.data(), m.positions.size() / 3, m.indices.data(), m.indices.size() / 3};
  }
  size_t n() const { return sphere_.positions.size() / 3; }
  render::Image Render(const render::MeshStyle& style) {
    fb_.Bind();
    fb_.Clear({0.1f, 0.1f, 0.1f, 1.0f});
    renderer_.Draw(mesh_, render::MakeViewParams(FittedCamera(), kSize, kSize), style);
    return fb_.ReadImage();
  }
  static Px Centre(const render::Image& img) {
    const uint8_t* p = &img.rgba[(size_t(img.height / 2) * img.width + img.width / 2) * 4];
    return {p[0], p[1], p[2]};
  }
  // Pixels that are not the clear colour (26, 26, 26).
  static int Covered(const render::Image& img) {
    int c = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4) c += (img.rgba[i] != 26 || img.rgba[i + 1] != 26 || img.rgba[i + 2] != 26);
    return c;
  }

  render::Framebuffer fb_;
  render::MeshRenderer renderer_;
  render::PlainMesh sphere_;
  render::GpuMesh mesh_;
};

TEST_F(MeshRendererTest, UniformColourFollowsBaseColour) {
  render::MeshStyle style;
  style.base_color = {0.1f, 0.8f, 0.1f};
  const Px c = Centre(Render(style));
  EXPECT_GT(c.g, c.r + 60);
  EXPECT_GT(c.g, c.b + 60);
  EXPECT_GT(Covered(Render(style)), kSize * kSize / 4);
}

TEST_F(MeshRendererTest, ScalarModeMapsTheRangeThroughTurbo) {
  std::vector<float> s(n(), 2.5f);
  ASSERT_TRUE(mesh_.SetScalars(s.data(), n()).ok());
  render::MeshStyle style;
  style.color_mode = render::ColorMode::kScalar;
  style.scalar_min = 2.0f;
  style.scalar_max = 4.0f;
  const Px low = Centre(Render(style));
  EXPECT_GT(low.b, low.r + 60) << "a quarter up Turbo is blue";
  EXPECT_GT(low.b, low.g + 20);
  std::fill(s.begin(), s.end(), 9.0f);  // above the range: clamped to the top, dark red
  ASSERT_TRUE(mesh_.SetScalars(s.data(), n()).ok());
  const Px high = Centre(Render(style));
  EXPECT_GT(high.r, high.g + 60);
  EXPECT_GT(high.r, high.b + 60);
  std::fill(s.begin(), s.end(), std::numeric_limits<float>::quiet_NaN());
  ASSERT_TRUE(mesh_.SetScalars(s.data(), n()).ok());
  const Px none = Centre(Render(style));
  EXPECT_LT(std::abs(none.r - none.b), 25) << "NaN is drawn in the neutral no-data grey";
}

TEST_F(MeshRendererTest, TintModeUsesPerVertexColours) {
  std::vector<float> rgb(3 * n());
  for (size_t i = 0; i < n(); ++i) rgb[3 * i] = 0.9f, rgb[3 * i + 1] = 0.1f, rgb[3 * i + 2] = 0.1f;
  render::MeshStyle style;
  style.color_mode = render::ColorMode::kTint;
  const render::Image without = Render(style);
  EXPECT_EQ(without.rgba, Render(render::MeshStyle{}).rgba) << "tint mode without tints draws as uniform";
  ASSERT_TRUE(mesh_.SetTints(rgb.data(), n()).ok());
  const Px c = Centre(Render(style));
  EXPECT_GT(c.r, c.g + 80);
}

TEST_F(MeshRendererTest, HighlightsTheActiveRegionOnly) {
  std::vector<int32_t> region(n(), 7);
  ASSERT_TRUE(mesh_.SetRegions(region.data(), n()).ok());
  render::MeshStyle style;
  style.base_color = {0.5f, 0.5f, 0.5f};
  style.highlight_color = {0.0f, 0.0f, 1.0f};
  const render::Image plain = Render(style);
  style.highlight_region = 3;
  EXPECT_EQ(Render(style).rgba, plain.rgba) << "no vertex in region 3";
  style.highlight_region = 7;
  const Px lit = Centre(Render(style));
  const Px base = Centre(plain);
  EXPECT_GT(lit.b, base.b + 20);
  EXPECT_LT(lit.r, base.r - 20);
}

TEST_F(MeshRendererTest, HighlightsMaskedVerticesWhenAsked) {
  std::vector<uint8_t> mask(n(), 1);
  ASSERT_TRUE(mesh_.SetHighlightMask(mask.data(), n()).ok());
  render::MeshStyle style;
  style.highlight_color = {0.0f, 0.0f, 1.0f};
  const render::Image off = Render(style);
  EXPECT_EQ(off.rgba, Render(render::MeshStyle{}).rgba) << "the mask is ignored unless use_highlight_mask";
  style.use_highlight_mask = true;
  EXPECT_GT(Centre(Render(style)).b, Centre(off).b + 20);
}

// Outline mode (the error view's selected region): the region keeps its colours, a light line
// runs where the highlight ends, the rest is dimmed; all highlighted, nothing changes.
TEST_F(MeshRendererTest, OutlinesTheMaskedPartInsteadOfTintingIt) {
  std::vector<uint8_t> mask(n(), 0);
  for (size_t v = 0; v < n(); ++v) mask[v] = sphere_.positions[3 * v] > 0.3f;  // a cap on +x
  ASSERT_TRUE(mesh_.SetHighlightMask(mask.data(), n()).ok());
  render::MeshStyle style;
  style.base_color = {0.2f, 0.2f, 0.6f};
  style.highlight_color = {1.0f, 0.0f, 0.0f};
  style.use_highlight_mask = true;
  style.highlight_outline = true;
  style.outline_color = {1.0f, 1.0f, 1.0f};
  const render::Image outlined = Render(style);
  style.use_highlight_mask = false;
  const render::Image plain = Render(style);
  int bright = 0, reddened = 0;
  for (size_t i = 0; i < outlined.rgba.size(); i += 4) {
    const int r = outlined.rgba[i], g = outlined.rgba[i + 1], b = outlined.rgba[i + 2];
    bright += r > 200 && g > 200 && b > 200 && plain.rgba[i + 1] < 150;  // white where the plain sphere is not
    reddened += r > plain.rgba[i] + 40 && g < plain.rgba[i + 1] + 10;    // a red tint would show here
  }
  EXPECT_GT(bright, 10) << "a white line at the border of the cap";
  EXPECT_EQ(reddened, 0) << "the highlight colour is not painted on";
  int same = 0, dimmed = 0;
  for (size_t i = 0; i < outlined.rgba.size(); i += 4) {
    same += std::abs(outlined.rgba[i + 2] - plain.rgba[i + 2]) <= 2 && plain.rgba[i + 2] > 60;
    dimmed += outlined.rgba[i + 2] < plain.rgba[i + 2] * 0.7;
  }
  EXPECT_GT(same, 20) << "the region keeps its colours";
  EXPECT_GT(dimmed, 20) << "the rest is dimmed";
  std::vector<uint8_t> all(n(), 1);  // everything highlighted: no border, no line
  ASSERT_TRUE(mesh_.SetHighlightMask(all.data(), n()).ok());
  style.use_highlight_mask = true;
  EXPECT_EQ(Render(style).rgba, plain.rgba);
}

TEST_F(MeshRendererTest, DrawsScalarsThroughTheChosenColormap) {
  std::vector<float> s(n(), 1.0f);  // the top of the range
  ASSERT_TRUE(mesh_.SetScalars(s.data(), n()).ok());
  render::MeshStyle style;
  style.color_mode = render::ColorMode::kScalar;
  style.specular = 0;
  style.colormap = render::Colormap::kTurbo;
  const Px turbo = Centre(Render(style));  // dark red
  style.colormap = render::Colormap::kViridis;
  const Px viridis = Centre(Render(style));  // yellow
  style.colormap = render::Colormap::kCoolWarm;
  const Px warm = Centre(Render(style));  // red
  EXPECT_GT(turbo.r, 2 * turbo.g);
  EXPECT_GT(viridis.g, 2 * viridis.b);
  EXPECT_GT(viridis.r, 2 * viridis.b);
  EXPECT_GT(warm.r, 2 * warm.b);
  EXPECT_GT(viridis.g, turbo.g + 40);
}

// A translucent mesh (the studio's deleted faces) lets the background through, keeps the
// target's alpha (ImGui shows the view texture blended by it) and leaves depth writes on after.
TEST_F(MeshRendererTest, OpacityBlendsOverTheTargetAndKeepsItsAlpha) {
  render::MeshStyle style;
  style.base_color = {0.1f, 0.9f, 0.1f};
  const Px solid = Centre(Render(style));
  style.opacity = 0.5f;
  const render::Image img = Render(style);
  const Px half = Centre(img);
  EXPECT_LT(half.g, solid.g - 30) << "half of the green over the dark clear colour";
  EXPECT_GT(half.g, 26 + 20);
  const size_t centre = (size_t(img.height / 2) * img.width + img.width / 2) * 4;
  EXPECT_EQ(img.rgba[centre + 3], 255) << "the target's alpha is kept";
  GLboolean depth_writes = GL_FALSE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_writes);
  EXPECT_EQ(depth_writes, GL_TRUE);
  EXPECT_FALSE(glIsEnabled(GL_BLEND));
}

TEST_F(MeshRendererTest, UpdatePositionsMovesTheMeshAndItsBounds) {
  const render::Image before = Render(render::MeshStyle{});
  std::vector<float> moved = sphere_.positions;
  for (size_t i = 0; i < moved.size(); i += 3) moved[i] += 10.0f;  // far out of view
  ASSERT_TRUE(mesh_.UpdatePositions(moved.data(), n()).ok());
  EXPECT_NEAR(mesh_.bounds_min().x, 9.0f, 1e-4f);
  EXPECT_EQ(Covered(Render(render::MeshStyle{})), 0);
  ASSERT_TRUE(mesh_.UpdatePositions(sphere_.positions.data(), n()).ok());
  EXPECT_EQ(Render(render::MeshStyle{}).rgba, before.rgba) << "moving back restores the same image";
}

TEST_F(MeshRendererTest, UpdatesRejectWrongCountsAndKeepTheMesh) {
  render::Status wrong = mesh_.UpdatePositions(sphere_.positions.data(), n() - 1);
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().find("Upload"), std::string::npos) << wrong.error();
  EXPECT_FALSE(mesh_.UpdatePositions(nullptr, n()).ok());
  std::vector<float> nan_pos = sphere_.positions;
  nan_pos[7] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(mesh_.UpdatePositions(nan_pos.data(), n()).ok());
  std::vector<float> s(n() + 1);
  EXPECT_FALSE(mesh_.SetScalars(s.data(), s.size()).ok());
  EXPECT_FALSE(mesh_.SetTints(s.data(), n() + 5).ok());
  EXPECT_FALSE(mesh_.SetRegions(nullptr, n()).ok());
  render::GpuMesh never_uploaded;
  EXPECT_FALSE(never_uploaded.SetScalars(s.data(), 0).ok());
  EXPECT_EQ(mesh_.vertex_count(), n());
}

TEST_F(MeshRendererTest, BadUploadKeepsThePreviousMesh) {
  const render::Image before = Render(render::MeshStyle{});
  render::PlainMesh broken = render::MakeIcosphere(1);
  broken.indices[4] = 100000;
  render::Status st = mesh_.Upload(Arrays(broken));
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().find("triangle 1"), std::string::npos) << st.error();
  EXPECT_EQ(mesh_.vertex_count(), n());
  EXPECT_EQ(Render(render::MeshStyle{}).rgba, before.rgba);
}

TEST_F(MeshRendererTest, EmptyMeshDrawsNothing) {
  ASSERT_TRUE(mesh_.Upload({}).ok());
  EXPECT_TRUE(mesh_.empty());
  EXPECT_EQ(Covered(Render(render::MeshStyle{})), 0);
}

TEST_F(MeshRendererTest, GivenNormalsAreUsed) {
  const render::Image computed = Render(render::MeshStyle{});
  std::vector<float> up(3 * n());
  for (size_t i = 0; i < n(); ++i) up[3 * i + 1] = 1.0f;  // every normal straight up: flat-looking disc
  ASSERT_TRUE(mesh_.UpdatePositions(sphere_.positions.data(), n(), up.data()).ok());
  EXPECT_NE(Render(render::MeshStyle{}).rgba, computed.rgba);
  ASSERT_TRUE(mesh_.UpdatePositions(sphere_.positions.data(), n()).ok());
  EXPECT_EQ(Render(render::MeshStyle{}).rgba, computed.rgba) << "null normals: computed again";
}

TEST_F(MeshRendererTest, FlatShadingAndWireframeChangeTheImage) {
  ASSERT_TRUE(mesh_.Upload(Arrays(render::MakeIcosphere(1))).ok());
  const render::Image smooth = Render(render::MeshStyle{});
  render::MeshStyle flat;
  flat.shading = render::Shading::kFlat;
  const render::Image faceted = Render(flat);
  EXPECT_NE(faceted.rgba, smooth.rgba);
  EXPECT_EQ(Covered(faceted), Covered(smooth)) << "same silhouette";
  render::MeshStyle wire;
  wire.wireframe = true;
  wire.wire_color = {0, 0, 0};
  wire.wire_opacity = 1.0f;
  const render::Image lines = Render(wire);
  int darker = 0, lighter = 0;
  for (size_t i = 0; i < lines.rgba.size(); i += 4) {
    const int d = (smooth.rgba[i] + smooth.rgba[i + 1] + smooth.rgba[i + 2]) - (lines.rgba[i] + lines.rgba[i + 1] + lines.rgba[i + 2]);
    darker += d > 60;
    lighter += d < -3;
  }
  EXPECT_GT(darker, 100) << "black edges over the surface";
  EXPECT_EQ(lighter, 0);
}

TEST_F(MeshRendererTest, InsideOfAHoleIsDrawnDarker) {
  render::PlainMesh open = render::MakeIcosphere(3);
  CutHole(open, 0.7f);  // the camera looks in through the hole, at the inside of the far wall
  ASSERT_TRUE(mesh_.Upload(Arrays(open)).ok());
  const Px inside = Centre(Render(render::MeshStyle{}));
  ASSERT_TRUE(mesh_.Upload(Arrays(sphere_)).ok());
  const Px outside = Centre(Render(render::MeshStyle{}));
  EXPECT_GT(inside.r + inside.g + inside.b, 3 * 26 + 10) << "two-sided: the inside is lit, not culled";
  EXPECT_LT(inside.r + inside.g + inside.b, outside.r + outside.g + outside.b - 60);
}

TEST_F(MeshRendererTest, RenderingIsDeterministic) {
  render::MeshStyle style;
  style.wireframe = true;
  const render::Image a = Render(style);
  EXPECT_EQ(Render(style).rgba, a.rgba);
}

}  // namespace
}  // namespace edmc::test
