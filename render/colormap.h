// Colormaps on the CPU. The mesh shader samples a texture built from these same functions, so a
// legend drawn by the app with ColormapTurbo matches the rendered colours exactly.
#pragma once

namespace edmc::render {

// An sRGB colour, each channel in [0, 1].
struct Rgb {
  float r = 0, g = 0, b = 0;
};

// Google's Turbo colormap (Mikhailov 2019): dark blue at 0, green near 0.5, dark red at 1.
// t is clamped to [0, 1]; NaN maps to 0. Piecewise linear over 33 samples of the published
// 256-entry table (largest deviation from it: 1.8/255 per channel).
Rgb ColormapTurbo(float t);

}  // namespace edmc::render
