// PNG files for screenshots and golden-image tests (stb_image_write / stb_image).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/result.h"

namespace edmc::render {

// An RGBA8 image, rows top-down, width * height * 4 bytes.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;
};

// Writes an RGBA8 PNG (rows top-down, width * height * 4 bytes at rgba). Atomic: the bytes go to
// a temporary file beside `path` that is then renamed, so a reader never sees half a file.
// Fails (naming the path) on bad sizes, a null buffer, or an I/O error.
Status WritePng(const std::string& path, int width, int height, const uint8_t* rgba);
inline Status WritePng(const std::string& path, const Image& image) {
  return WritePng(path, image.width, image.height, image.rgba.data());
}

// Reads any PNG as RGBA8 (grey and RGB are expanded, alpha 255). Fails, naming the path, if the
// file is missing or not a decodable PNG. Safe on untrusted files as far as stb_image is.
Result<Image> ReadPng(const std::string& path);

}  // namespace edmc::render
