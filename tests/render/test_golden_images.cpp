// Headless golden images of small scenes: the look of the renderer is pinned here. Regenerate
// after an intended change with EDMC_UPDATE_GOLDEN=1 and look at tests/golden/*.png.
#include <gtest/gtest.h>

#include "render/background.h"
#include "render/framebuffer.h"
#include "render/mesh_renderer.h"
#include "render/node_glyphs.h"
#include "tests/render/gl_test_env.h"
#include "tests/render/scenes.h"

namespace edmc::test {
namespace {

constexpr int kSize = 128;

class GoldenTest : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    auto fb = render::Framebuffer::Create(kSize, kSize, 4);
    ASSERT_TRUE(fb.ok()) << fb.error();
    fb_ = std::move(*fb);
    auto bg = render::Background::Create();
    ASSERT_TRUE(bg.ok()) << bg.error();
    bg_ = std::move(*bg);
    auto mr = render::MeshRenderer::Create();
    ASSERT_TRUE(mr.ok()) << mr.error();
    renderer_ = std::move(*mr);
    fb_.Bind();
    fb_.Clear({0, 0, 0, 1});
    bg_.Draw();
  }
  void Upload(const render::PlainMesh& m) {
    ASSERT_TRUE(mesh_.Upload({m.positions.data(), m.positions.size() / 3, m.indices.data(), m.indices.size() / 3}).ok());
  }
  render::ViewParams View() const { return render::MakeViewParams(FittedCamera(), kSize, kSize); }

  render::Framebuffer fb_;
  render::Background bg_;
  render::MeshRenderer renderer_;
  render::GpuMesh mesh_;
};

TEST_F(GoldenTest, BlobWithTurboColormap) {
  const render::PlainMesh blob = MakeBlob(4);
  Upload(blob);
  const std::vector<float> s = BlobScalars(blob);
  ASSERT_TRUE(mesh_.SetScalars(s.data(), s.size()).ok());
  render::MeshStyle style;
  style.color_mode = render::ColorMode::kScalar;
  style.scalar_min = 0.82f;
  style.scalar_max = 1.18f;
  renderer_.Draw(mesh_, View(), style);
  ExpectMatchesGolden(fb_.ReadImage(), "blob_colormap");
}

TEST_F(GoldenTest, FlatShadedWireframe) {
  Upload(MakeBlob(2));
  render::MeshStyle style;
  style.shading = render::Shading::kFlat;
  style.wireframe = true;
  renderer_.Draw(mesh_, View(), style);
  ExpectMatchesGolden(fb_.ReadImage(), "blob_flat_wireframe");
}

TEST_F(GoldenTest, NodeGlyphsOnMesh) {
  const render::PlainMesh blob = MakeBlob(4);
  Upload(blob);
  renderer_.Draw(mesh_, View(), render::MeshStyle{});
  // The 12 icosahedron corners (the first 12 vertices): some in front, some hidden behind.
  auto glyphs = render::NodeGlyphs::Create();
  ASSERT_TRUE(glyphs.ok()) << glyphs.error();
  ASSERT_TRUE(glyphs->Update(blob.positions.data(), 12, nullptr, 0.09f).ok());
  render::NodeStyle ns;
  ns.highlighted = 5;
  glyphs->Draw(View(), ns);
  ExpectMatchesGolden(fb_.ReadImage(), "blob_nodes");
}

TEST_F(GoldenTest, TintHoleAndHighlightedRegion) {
  render::PlainMesh blob = MakeBlob(4);
  CutHole(blob, 0.88f);
  Upload(blob);
  const size_t n = blob.positions.size() / 3;
  std::vector<float> tint(3 * n);
  std::vector<int32_t> region(n);
  for (size_t i = 0; i < n; ++i) {
    const float x = blob.positions[3 * i], y = blob.positions[3 * i + 1];
    // A soft two-tone tint left to right; region 1 is a band across the top.
    tint[3 * i] = 0.55f + 0.2f * x;
    tint[3 * i + 1] = 0.62f;
    tint[3 * i + 2] = 0.75f - 0.2f * x;
    region[i] = y > 0.55f ? 1 : 0;
  }
  ASSERT_TRUE(mesh_.SetTints(tint.data(), n).ok());
  ASSERT_TRUE(mesh_.SetRegions(region.data(), n).ok());
  render::MeshStyle style;
  style.color_mode = render::ColorMode::kTint;
  style.highlight_region = 1;
  renderer_.Draw(mesh_, View(), style);
  ExpectMatchesGolden(fb_.ReadImage(), "blob_tint_hole_region");
}

}  // namespace
}  // namespace edmc::test
