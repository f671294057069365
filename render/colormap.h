// Colormaps on the CPU. The mesh shader samples textures built from these same functions, so a
// legend drawn by the app with ColormapRgb matches the rendered colours exactly.
#pragma once

namespace edmc::render {

// An sRGB colour, each channel in [0, 1].
struct Rgb {
  float r = 0, g = 0, b = 0;
};

// The maps the renderer knows. Turbo and Viridis are sequential (an unsigned error: 0 is dark);
// CoolWarm is diverging (a signed value: blue below the middle, grey at it, red above).
enum class Colormap : int { kTurbo = 0, kViridis = 1, kCoolWarm = 2 };
inline constexpr int kColormapCount = 3;
const char* ColormapName(Colormap map);  // "turbo", "viridis", "coolwarm"

// Google's Turbo colormap (Mikhailov 2019): dark blue at 0, green near 0.5, dark red at 1.
// t is clamped to [0, 1]; NaN maps to 0. Piecewise linear over 33 samples of the published
// 256-entry table (largest deviation from it: 1.8/255 per channel).
Rgb ColormapTurbo(float t);
// Matplotlib's viridis (van der Walt and Smith 2015, CC0): perceptually uniform, readable in grey
// and by colour-blind viewers. 33 samples of the 256-entry table, linear between them.
Rgb ColormapViridis(float t);
// Moreland's smooth cool-to-warm diverging map ("Diverging Color Maps for Scientific
// Visualization", ISVC 2009), 33 samples of its Msh interpolation: equal lightness steps away
// from the grey middle, so +x and -x look equally strong.
Rgb ColormapCoolWarm(float t);
// The map `map` at t (clamped; NaN maps to 0).
Rgb ColormapRgb(Colormap map, float t);

}  // namespace edmc::render
