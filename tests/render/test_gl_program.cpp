// Compiling and linking: errors come back as values carrying the driver's log.
#include <gtest/gtest.h>

#include "render/background.h"
#include "render/gl_program.h"
#include "render/mesh_renderer.h"
#include "render/node_glyphs.h"
#include "tests/render/gl_test_env.h"

namespace edmc::test {
namespace {

using render::GlProgram;
using render::ShaderStage;

const char* kVert = "#version 330 core\nlayout(location = 0) in vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n";
const char* kFrag = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";

using GlProgramTest = GlTest;

TEST_F(GlProgramTest, BuildsAValidProgram) {
  auto p = GlProgram::Build({{ShaderStage::kVertex, "v", kVert}, {ShaderStage::kFragment, "f", kFrag}});
  ASSERT_TRUE(p.ok()) << p.error();
  EXPECT_NE(p->id(), 0u);
}

TEST_F(GlProgramTest, CompileErrorCarriesLabelAndLog) {
  const char* broken = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(undeclared_thing); }\n";
  auto p = GlProgram::Build({{ShaderStage::kVertex, "v", kVert}, {ShaderStage::kFragment, "broken.frag", broken}});
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().find("fragment shader broken.frag failed to compile"), std::string::npos) << p.error();
  EXPECT_NE(p.error().find("undeclared_thing"), std::string::npos) << "the driver's log is included: " << p.error();
}

TEST_F(GlProgramTest, LinkErrorCarriesTheLog) {
  // Compiles on its own, but the function it calls is defined by no stage.
  const char* unresolved = "#version 330 core\nvec4 missing_helper();\nvoid main() { gl_Position = missing_helper(); }\n";
  auto p = GlProgram::Build({{ShaderStage::kVertex, "v", unresolved}, {ShaderStage::kFragment, "f", kFrag}});
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().find("program v+f failed to link"), std::string::npos) << p.error();
  EXPECT_NE(p.error().find("missing_helper"), std::string::npos) << p.error();
}

TEST_F(GlProgramTest, FromShadersRejectsUnknownNamesAndExtensions) {
  auto missing = GlProgram::FromShaders({"missing.vert", "mesh.frag"});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("missing.vert"), std::string::npos);
  auto ext = GlProgram::FromShaders({"lighting.glsl"});
  ASSERT_FALSE(ext.ok());
  EXPECT_NE(ext.error().find("extension"), std::string::npos);
}

TEST_F(GlProgramTest, AllRendererProgramsBuild) {
  auto mesh = render::MeshRenderer::Create();
  EXPECT_TRUE(mesh.ok()) << mesh.error();
  auto nodes = render::NodeGlyphs::Create();
  EXPECT_TRUE(nodes.ok()) << nodes.error();
  auto bg = render::Background::Create();
  EXPECT_TRUE(bg.ok()) << bg.error();
}

}  // namespace
}  // namespace edmc::test
