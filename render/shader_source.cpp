// Lookup and preprocessing of the embedded shaders (see shader_source.h).
#include "render/shader_source.h"

#include <algorithm>

namespace edmc::render {
namespace {

constexpr int kMaxIncludeDepth = 8;

// If `line` is `#include "x"`, returns x; otherwise an empty view.
std::string_view IncludedName(std::string_view line) {
  const size_t first = line.find_first_not_of(" \t");
  if (first == std::string_view::npos || line.substr(first, 8) != "#include") return {};
  const size_t open = line.find('"', first + 8);
  const size_t close = open == std::string_view::npos ? open : line.find('"', open + 1);
  if (close == std::string_view::npos) return {};
  return line.substr(open + 1, close - open - 1);
}

Status ExpandInto(std::string_view name, int depth, std::string& out) {
  const std::string_view text = ShaderSource(name);
  if (text.empty()) return Error{"shader '" + std::string(name) + "' is not embedded (no file shaders/" + std::string(name) + ")"};
  if (depth > kMaxIncludeDepth) return Error{"shader '" + std::string(name) + "': #include nested deeper than 8 (a cycle?)"};
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    const std::string_view inc = IncludedName(line);
    if (inc.empty()) {
      out.append(line).append("\n");
    } else if (ShaderSource(inc).empty()) {
      return Error{"shader '" + std::string(name) + "' includes '" + std::string(inc) + "', which is not in shaders/"};
    } else {
      Status st = ExpandInto(inc, depth + 1, out);
      if (!st) return st;
    }
    pos = end + 1;
  }
  return Status::Ok();
}

}  // namespace

std::string_view ShaderSource(std::string_view name) {
  for (size_t i = 0; i < detail::kEmbeddedShaderCount; ++i)
    if (detail::kEmbeddedShaders[i].name == name) return detail::kEmbeddedShaders[i].text;
  return {};
}

std::vector<std::string_view> ShaderNames() {
  std::vector<std::string_view> names;
  for (size_t i = 0; i < detail::kEmbeddedShaderCount; ++i) names.push_back(detail::kEmbeddedShaders[i].name);
  std::sort(names.begin(), names.end());
  return names;
}

Result<std::string> PreprocessShader(std::string_view name, std::string_view defines) {
  std::string text;
  Status st = ExpandInto(name, 0, text);
  if (!st) return Error{st.error()};
  // The defines must follow #version, which GLSL requires to come first.
  const size_t version = text.find("#version");
  if (version == std::string::npos) return Error{"shader '" + std::string(name) + "' has no #version line"};
  const size_t eol = text.find('\n', version);
  text.insert(eol + 1, defines);
  return text;
}

}  // namespace edmc::render
