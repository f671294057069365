// Per-pixel comparison with a tolerance and a visual diff (see image_diff.h).
#include "render/image_diff.h"

#include <algorithm>
#include <cstdlib>

namespace edmc::render {

ImageDiff CompareImages(const Image& expected, const Image& actual, int tolerance) {
  ImageDiff d;
  d.same_size = expected.width == actual.width && expected.height == actual.height &&
                expected.rgba.size() == actual.rgba.size() &&
                expected.rgba.size() == static_cast<size_t>(expected.width) * expected.height * 4;
  if (!d.same_size) return d;
  d.visual = {expected.width, expected.height, std::vector<uint8_t>(expected.rgba.size())};
  long long total = 0;
  for (size_t p = 0; p < expected.rgba.size(); p += 4) {
    int worst = 0;
    for (size_t c = 0; c < 4; ++c) {
      const int diff = std::abs(int(expected.rgba[p + c]) - int(actual.rgba[p + c]));
      worst = std::max(worst, diff);
      total += diff;
    }
    d.max_channel_diff = std::max(d.max_channel_diff, worst);
    const bool over = worst > tolerance;
    d.pixels_over += over ? 1 : 0;
    const auto grey = static_cast<uint8_t>(std::min(255, worst * 8));
    d.visual.rgba[p] = over ? 255 : grey;
    d.visual.rgba[p + 1] = over ? 0 : grey;
    d.visual.rgba[p + 2] = over ? 0 : grey;
    d.visual.rgba[p + 3] = 255;
  }
  d.mean_abs_diff = expected.rgba.empty() ? 0.0 : double(total) / double(expected.rgba.size());
  return d;
}

}  // namespace edmc::render
