// Node glyphs: instance updates, the highlighted node, ghosts of hidden nodes.
#include <gtest/gtest.h>

#include <limits>

#include "render/mesh_renderer.h"
#include "render/node_glyphs.h"
#include "tests/render/gl_test_env.h"
#include "tests/render/scenes.h"

namespace edmc::test {
namespace {

constexpr int kSize = 48;

class NodeGlyphsTest : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    auto fb = render::Framebuffer::Create(kSize, kSize);
    ASSERT_TRUE(fb.ok());
    fb_ = std::move(*fb);
    auto g = render::NodeGlyphs::Create();
    ASSERT_TRUE(g.ok()) << g.error();
    glyphs_ = std::move(*g);
  }
  render::ViewParams View() const { return render::MakeViewParams(FittedCamera(), kSize, kSize); }
  void Clear() {
    fb_.Bind();
    fb_.Clear({0.1f, 0.1f, 0.1f, 1.0f});
  }
  static int Covered(const render::Image& img) {
    int c = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4) c += (img.rgba[i] != 26 || img.rgba[i + 1] != 26 || img.rgba[i + 2] != 26);
    return c;
  }

  render::Framebuffer fb_;
  render::NodeGlyphs glyphs_;
};

TEST_F(NodeGlyphsTest, HighlightedNodeIsBiggerAndInItsColour) {
  const float centre[3] = {0, 0, 0};
  ASSERT_TRUE(glyphs_.Update(centre, 1, nullptr, 0.3f).ok());
  EXPECT_EQ(glyphs_.count(), 1u);
  Clear();
  glyphs_.Draw(View(), render::NodeStyle{});
  const render::Image normal = fb_.ReadImage();
  render::NodeStyle hi;
  hi.highlighted = 0;
  hi.highlight_color = {1.0f, 0.0f, 0.0f};
  Clear();
  glyphs_.Draw(View(), hi);
  const render::Image big = fb_.ReadImage();
  EXPECT_GT(Covered(big), Covered(normal) * 2) << "1.6x the radius: about 2.5x the area";
  const uint8_t* p = &big.rgba[(size_t(kSize / 2) * kSize + kSize / 2) * 4];
  EXPECT_GT(p[0], p[2] + 80);
  const uint8_t* q = &normal.rgba[(size_t(kSize / 2) * kSize + kSize / 2) * 4];
  EXPECT_GT(q[2], q[0] + 40) << "the default accent is cyan";
}

TEST_F(NodeGlyphsTest, RadiiAndColoursPerNode) {
  const float centres[6] = {-0.6f, 0, 0, 0.6f, 0, 0};
  const float radii[2] = {0.05f, 0.3f};
  const float rgb[6] = {1, 0, 0, 0, 1, 0};
  ASSERT_TRUE(glyphs_.Update(centres, 2, radii, 0.0f, rgb).ok());
  Clear();
  glyphs_.Draw(View(), render::NodeStyle{});
  const render::Image img = fb_.ReadImage();
  int left = 0, right = 0, green = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const uint8_t* p = &img.rgba[(size_t(y) * kSize + x) * 4];
      if (p[0] == 26 && p[1] == 26 && p[2] == 26) continue;
      (x < kSize / 2 ? left : right) += 1;
      green += p[1] > p[0] + 40;
    }
  EXPECT_GT(right, left * 5);
  EXPECT_GT(green, right / 2);
}

TEST_F(NodeGlyphsTest, HiddenNodesShowAsGhostsOnlyWhenAsked) {
  // A sphere mesh in front of a node hides it.
  auto renderer = render::MeshRenderer::Create();
  ASSERT_TRUE(renderer.ok());
  const render::PlainMesh sphere = render::MakeIcosphere(2);
  render::GpuMesh mesh;
  ASSERT_TRUE(mesh.Upload({sphere.positions.data(), sphere.positions.size() / 3, sphere.indices.data(), sphere.indices.size() / 3}).ok());
  const float behind[3] = {0, 0, 0};  // the centre of the sphere: inside, never visible directly
  ASSERT_TRUE(glyphs_.Update(behind, 1, nullptr, 0.4f).ok());
  auto draw = [&](bool ghosts) {
    Clear();
    renderer->Draw(mesh, View(), render::MeshStyle{});
    render::NodeStyle style;
    style.show_occluded = ghosts;
    glyphs_.Draw(View(), style);
    return fb_.ReadImage();
  };
  Clear();
  renderer->Draw(mesh, View(), render::MeshStyle{});
  const render::Image mesh_only = fb_.ReadImage();
  EXPECT_EQ(draw(false).rgba, mesh_only.rgba);
  EXPECT_NE(draw(true).rgba, mesh_only.rgba);
}

TEST_F(NodeGlyphsTest, UpdateRejectsBadInputAndKeepsTheOldNodes) {
  const float ok[6] = {0, 0, 0, 1, 1, 1};
  ASSERT_TRUE(glyphs_.Update(ok, 2, nullptr, 0.1f).ok());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float bad[6] = {0, 0, 0, nan, 1, 1};
  render::Status st = glyphs_.Update(bad, 2, nullptr, 0.1f);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().find("node 1"), std::string::npos) << st.error();
  const float radii[2] = {0.1f, -1.0f};
  EXPECT_FALSE(glyphs_.Update(ok, 2, radii, 0.1f).ok());
  EXPECT_FALSE(glyphs_.Update(nullptr, 2, nullptr, 0.1f).ok());
  EXPECT_EQ(glyphs_.count(), 2u);
  ASSERT_TRUE(glyphs_.Update(nullptr, 0, nullptr, 0.1f).ok());
  EXPECT_EQ(glyphs_.count(), 0u);
}

}  // namespace
}  // namespace edmc::test
