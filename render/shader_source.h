// The GLSL sources of shaders/, embedded into the binary at build time (render/embed_shaders.cmake),
// so nothing depends on the working directory.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "render/result.h"

namespace edmc::render {

// The text of shaders/<name> (e.g. "mesh.vert"); empty if there is no such file.
std::string_view ShaderSource(std::string_view name);

// The names of all embedded shader files, sorted.
std::vector<std::string_view> ShaderNames();

// The text of shaders/<name>, made ready to compile:
// - each line `#include "other.glsl"` is replaced by that file's text (nested up to 8 deep), since
//   GLSL has no include of its own and the mesh and node shaders share their lighting;
// - `defines` (e.g. "#define WIREFRAME 1\n") is inserted right after the `#version` line.
// Fails with a message naming the file and the missing include.
Result<std::string> PreprocessShader(std::string_view name, std::string_view defines = {});

namespace detail {
struct EmbeddedShader {
  std::string_view name;
  std::string_view text;
};
// Defined in the generated embedded_shaders.cpp.
extern const EmbeddedShader kEmbeddedShaders[];
extern const std::size_t kEmbeddedShaderCount;
}  // namespace detail

}  // namespace edmc::render
