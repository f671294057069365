// A discrete palette for control regions: neighbouring nodes (close indices from farthest-point
// sampling are not neighbours, so any fixed scramble works) get clearly different colours.
#pragma once

namespace edmc::studio {

struct RegionColor {
  float r, g, b;  // sRGB in [0, 1]
};

// Colour of node `node` (>= 0); negative: neutral grey. Deterministic.
RegionColor RegionColorOf(int node);
inline constexpr int kRegionPaletteSize = 12;

}  // namespace edmc::studio
