// Turbo colormap (Anton Mikhailov, "Turbo, An Improved Rainbow Colormap for Visualization",
// Google AI blog, 2019), resampled at 33 evenly spaced points of its 256-entry table.
#include "render/colormap.h"

#include <algorithm>

namespace edmc::render {
namespace {

constexpr int kTurboSegments = 32;
constexpr Rgb kTurbo[kTurboSegments + 1] = {
    {0.1900f, 0.0718f, 0.2322f}, {0.2249f, 0.1632f, 0.4502f}, {0.2509f, 0.2517f, 0.6324f},
    {0.2680f, 0.3373f, 0.7790f}, {0.2762f, 0.4199f, 0.8897f}, {0.2755f, 0.4996f, 0.9648f},
    {0.2594f, 0.5777f, 0.9986f}, {0.2153f, 0.6567f, 0.9806f}, {0.1602f, 0.7332f, 0.9252f},
    {0.1130f, 0.8034f, 0.8482f}, {0.0927f, 0.8634f, 0.7655f}, {0.1179f, 0.9101f, 0.6900f},
    {0.1922f, 0.9474f, 0.5993f}, {0.2992f, 0.9758f, 0.4953f}, {0.4210f, 0.9935f, 0.3912f},
    {0.5400f, 0.9991f, 0.3005f}, {0.6384f, 0.9910f, 0.2365f}, {0.7205f, 0.9669f, 0.2073f},
    {0.7994f, 0.9277f, 0.2042f}, {0.8704f, 0.8768f, 0.2146f}, {0.9290f, 0.8173f, 0.2261f},
    {0.9707f, 0.7523f, 0.2262f}, {0.9921f, 0.6810f, 0.2059f}, {0.9963f, 0.5952f, 0.1724f},
    {0.9853f, 0.5018f, 0.1324f}, {0.9610f, 0.4084f, 0.0921f}, {0.9253f, 0.3229f, 0.0577f},
    {0.8797f, 0.2521f, 0.0349f}, {0.8230f, 0.1909f, 0.0195f}, {0.7547f, 0.1367f, 0.0093f},
    {0.6747f, 0.0895f, 0.0045f}, {0.5830f, 0.0492f, 0.0049f}, {0.4796f, 0.0158f, 0.0106f},
};

}  // namespace

Rgb ColormapTurbo(float t) {
  if (!(t > 0.0f)) t = 0.0f;  // also catches NaN
  t = std::min(t, 1.0f);
  const float x = t * kTurboSegments;
  const int i = std::min(static_cast<int>(x), kTurboSegments - 1);
  const float a = x - static_cast<float>(i);
  const Rgb& lo = kTurbo[i];
  const Rgb& hi = kTurbo[i + 1];
  return {lo.r + (hi.r - lo.r) * a, lo.g + (hi.g - lo.g) * a, lo.b + (hi.b - lo.b) * a};
}

}  // namespace edmc::render
