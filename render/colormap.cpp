// Colormaps, each resampled at 33 evenly spaced points of its published table:
// Turbo (Anton Mikhailov, "Turbo, An Improved Rainbow Colormap for Visualization", Google AI
// blog, 2019), viridis (Stefan van der Walt and Nathaniel Smith, matplotlib 2015, CC0) and
// Moreland's cool-warm (ISVC 2009, computed with his Msh interpolation).
#include "render/colormap.h"

#include <algorithm>

namespace edmc::render {
namespace {

constexpr int kSegments = 32;
constexpr Rgb kTurbo[kSegments + 1] = {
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

constexpr Rgb kViridis[kSegments + 1] = {
    {0.2670f, 0.0049f, 0.3294f}, {0.2770f, 0.0503f, 0.3757f}, {0.2823f, 0.0950f, 0.4173f},
    {0.2829f, 0.1359f, 0.4534f}, {0.2788f, 0.1755f, 0.4834f}, {0.2706f, 0.2141f, 0.5071f},
    {0.2590f, 0.2515f, 0.5247f}, {0.2450f, 0.2877f, 0.5373f}, {0.2297f, 0.3224f, 0.5457f},
    {0.2143f, 0.3556f, 0.5512f}, {0.1994f, 0.3876f, 0.5546f}, {0.1856f, 0.4186f, 0.5568f},
    {0.1727f, 0.4488f, 0.5579f}, {0.1607f, 0.4785f, 0.5581f}, {0.1490f, 0.5081f, 0.5573f},
    {0.1378f, 0.5375f, 0.5549f}, {0.1276f, 0.5669f, 0.5506f}, {0.1211f, 0.5927f, 0.5446f},
    {0.1201f, 0.6222f, 0.5349f}, {0.1301f, 0.6514f, 0.5216f}, {0.1539f, 0.6802f, 0.5042f},
    {0.1911f, 0.7084f, 0.4823f}, {0.2394f, 0.7356f, 0.4557f}, {0.2965f, 0.7616f, 0.4242f},
    {0.3607f, 0.7860f, 0.3878f}, {0.4310f, 0.8085f, 0.3465f}, {0.5063f, 0.8288f, 0.3004f},
    {0.5857f, 0.8467f, 0.2499f}, {0.6681f, 0.8620f, 0.1963f}, {0.7519f, 0.8750f, 0.1432f},
    {0.8353f, 0.8860f, 0.1026f}, {0.9162f, 0.8961f, 0.1007f}, {0.9932f, 0.9062f, 0.1439f},
};

constexpr Rgb kCoolWarm[kSegments + 1] = {
    {0.2300f, 0.2990f, 0.7540f}, {0.2665f, 0.3534f, 0.8017f}, {0.3042f, 0.4068f, 0.8452f},
    {0.3432f, 0.4590f, 0.8839f}, {0.3834f, 0.5096f, 0.9176f}, {0.4247f, 0.5583f, 0.9457f},
    {0.4670f, 0.6047f, 0.9682f}, {0.5100f, 0.6484f, 0.9849f}, {0.5533f, 0.6891f, 0.9954f},
    {0.5966f, 0.7263f, 0.9998f}, {0.6395f, 0.7597f, 0.9981f}, {0.6815f, 0.7890f, 0.9903f},
    {0.7224f, 0.8140f, 0.9765f}, {0.7616f, 0.8343f, 0.9569f}, {0.7988f, 0.8498f, 0.9316f},
    {0.8335f, 0.8602f, 0.9010f}, {0.8654f, 0.8654f, 0.8653f}, {0.8978f, 0.8490f, 0.8209f},
    {0.9242f, 0.8274f, 0.7745f}, {0.9446f, 0.8010f, 0.7268f}, {0.9590f, 0.7699f, 0.6781f},
    {0.9675f, 0.7342f, 0.6289f}, {0.9702f, 0.6944f, 0.5795f}, {0.9671f, 0.6506f, 0.5304f},
    {0.9583f, 0.6030f, 0.4819f}, {0.9439f, 0.5519f, 0.4343f}, {0.9242f, 0.4975f, 0.3880f},
    {0.8994f, 0.4398f, 0.3433f}, {0.8695f, 0.3785f, 0.3003f}, {0.8349f, 0.3131f, 0.2592f},
    {0.7960f, 0.2415f, 0.2204f}, {0.7529f, 0.1575f, 0.1839f}, {0.7060f, 0.0161f, 0.1500f},
};

Rgb Sample(const Rgb* table, float t) {
  if (!(t > 0.0f)) t = 0.0f;  // also catches NaN
  t = std::min(t, 1.0f);
  const float x = t * kSegments;
  const int i = std::min(static_cast<int>(x), kSegments - 1);
  const float a = x - static_cast<float>(i);
  const Rgb& lo = table[i];
  const Rgb& hi = table[i + 1];
  return {lo.r + (hi.r - lo.r) * a, lo.g + (hi.g - lo.g) * a, lo.b + (hi.b - lo.b) * a};
}

}  // namespace

Rgb ColormapTurbo(float t) { return Sample(kTurbo, t); }
Rgb ColormapViridis(float t) { return Sample(kViridis, t); }
Rgb ColormapCoolWarm(float t) { return Sample(kCoolWarm, t); }

Rgb ColormapRgb(Colormap map, float t) {
  switch (map) {
    case Colormap::kViridis: return ColormapViridis(t);
    case Colormap::kCoolWarm: return ColormapCoolWarm(t);
    case Colormap::kTurbo: break;
  }
  return ColormapTurbo(t);
}

const char* ColormapName(Colormap map) {
  switch (map) {
    case Colormap::kViridis: return "viridis";
    case Colormap::kCoolWarm: return "coolwarm";
    case Colormap::kTurbo: break;
  }
  return "turbo";
}

}  // namespace edmc::render
