#include "app/studio/region_colors.h"

namespace edmc::studio {

namespace {

// Twelve muted hues of similar lightness, so shading still reads. None is amber or cyan: those
// are the selection highlight and the key nodes, which must stand out against every region.
constexpr RegionColor kPalette[kRegionPaletteSize] = {
    {0.85f, 0.50f, 0.55f}, {0.55f, 0.72f, 0.48f}, {0.55f, 0.60f, 0.86f}, {0.72f, 0.55f, 0.82f},
    {0.62f, 0.68f, 0.40f}, {0.78f, 0.42f, 0.38f}, {0.40f, 0.68f, 0.58f}, {0.66f, 0.48f, 0.62f},
    {0.45f, 0.52f, 0.75f}, {0.88f, 0.62f, 0.76f}, {0.62f, 0.82f, 0.66f}, {0.72f, 0.70f, 0.66f},
};

}  // namespace

RegionColor RegionColorOf(int node) {
  if (node < 0) return {0.55f, 0.55f, 0.57f};
  // Multiplying by 5 (coprime with 12) spreads consecutive indices over the palette.
  return kPalette[(node * 5) % kRegionPaletteSize];
}

}  // namespace edmc::studio
