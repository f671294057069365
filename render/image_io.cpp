// PNG read/write. Debian's libstb provides the stb_image(_write) implementations, so this file
// only includes the declarations.
#include "render/image_io.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <system_error>
#include <unistd.h>

namespace edmc::render {
namespace {

constexpr int kMaxSide = 1 << 15;  // larger images are a caller bug, not a screenshot

void AppendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* bytes = static_cast<const uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

Status WriteAtomically(const std::string& path, const std::vector<uint8_t>& bytes) {
  // Unique per process and call, so concurrent writers never share a temporary.
  static std::atomic<unsigned> sequence{0};
  const std::string tmp = path + ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(sequence++);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Error{"cannot create " + tmp + " (writing " + path + ")"};
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      return Error{"cannot write " + tmp + " (writing " + path + ")"};
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    return Error{"cannot rename " + tmp + " to " + path + ": " + ec.message()};
  }
  return Status::Ok();
}

}  // namespace

Status WritePng(const std::string& path, int width, int height, const uint8_t* rgba) {
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide)
    return Error{"WritePng " + path + ": bad size " + std::to_string(width) + "x" + std::to_string(height)};
  if (rgba == nullptr) return Error{"WritePng " + path + ": no pixel data"};
  std::vector<uint8_t> png;
  if (stbi_write_png_to_func(AppendBytes, &png, width, height, 4, rgba, width * 4) == 0 || png.empty())
    return Error{"WritePng " + path + ": PNG encoding failed"};
  return WriteAtomically(path, png);
}

Result<Image> ReadPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"ReadPng: cannot open " + path};
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 8 || bytes.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
    return Error{"ReadPng " + path + ": not a PNG file (" + std::to_string(bytes.size()) + " bytes)"};
  static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!std::equal(kSignature, kSignature + 8, bytes.begin())) return Error{"ReadPng " + path + ": no PNG signature"};
  int w = 0, h = 0, channels = 0;
  uint8_t* pixels = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &channels, 4);
  if (pixels == nullptr) return Error{"ReadPng " + path + ": " + stbi_failure_reason()};
  Image image{w, h, std::vector<uint8_t>(pixels, pixels + static_cast<size_t>(w) * h * 4)};
  stbi_image_free(pixels);
  return image;
}

}  // namespace edmc::render
