// The embedded shaders: present, current with shaders/, and preprocessed (includes, defines).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/shader_source.h"

namespace edmc::render {
namespace {

std::filesystem::path ShaderDir() { return std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "shaders"; }

TEST(ShaderSource, EmbedsEveryFileOfShadersDirVerbatim) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(ShaderDir())) {
    if (!entry.is_regular_file()) continue;
    ++files;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(ShaderSource(entry.path().filename().string()), text.str())
        << entry.path() << " differs from its embedded copy (the embedding step did not re-run?)";
  }
  EXPECT_EQ(static_cast<int>(ShaderNames().size()), files);
}

TEST(ShaderSource, HasTheStagesTheRendererUses) {
  for (const char* name : {"mesh.vert", "mesh.geom", "mesh.frag", "nodes.vert", "nodes.frag", "background.vert",
                           "background.frag"}) {
    const std::string_view text = ShaderSource(name);
    EXPECT_EQ(text.substr(0, 17), "#version 330 core") << name;
  }
  EXPECT_TRUE(ShaderSource("no_such.frag").empty());
  EXPECT_TRUE(ShaderSource("").empty());
}

TEST(PreprocessShader, ExpandsIncludesAndPlacesDefinesAfterVersion) {
  Result<std::string> text = PreprocessShader("mesh.frag", "#define WIREFRAME 1\n");
  ASSERT_TRUE(text.ok()) << text.error();
  EXPECT_EQ(text->find("#include"), std::string::npos);
  EXPECT_NE(text->find("vec3 Shade("), std::string::npos) << "lighting.glsl was inlined";
  EXPECT_NE(text->find("vec3 SrgbToLinear("), std::string::npos) << "color.glsl, included by lighting.glsl";
  EXPECT_EQ(text->rfind("#version 330 core\n#define WIREFRAME 1\n", 0), 0u);
}

TEST(PreprocessShader, FailsOnAMissingFileNamingIt) {
  Result<std::string> text = PreprocessShader("nope.vert");
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().find("nope.vert"), std::string::npos);
}

}  // namespace
}  // namespace edmc::render
