// Tolerant image comparison for golden-image tests: software rasterisers differ by a few levels
// between builds, so images are compared with a per-channel tolerance, not byte for byte.
#pragma once

#include <string>

#include "render/image_io.h"

namespace edmc::render {

struct ImageDiff {
  bool same_size = false;
  int max_channel_diff = 0;      // largest |a - b| over all channels (alpha included)
  double mean_abs_diff = 0.0;    // over all channels
  long long pixels_over = 0;     // pixels whose largest channel difference exceeds the tolerance
  Image visual;                  // greyscale of the difference, amplified, over-tolerance pixels red
};

// Compares two images. With different sizes only same_size (false) is meaningful.
ImageDiff CompareImages(const Image& expected, const Image& actual, int tolerance);

}  // namespace edmc::render
