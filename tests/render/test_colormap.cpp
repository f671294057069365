// ColormapTurbo: the CPU colormap that the shader's texture and the app's legend both use.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "render/colormap.h"

namespace edmc::render {
namespace {

TEST(ColormapTurbo, EndsAndMiddleMatchThePublishedTable) {
  // Entries 0, 128 and 255 of the published 256-entry table.
  const Rgb lo = ColormapTurbo(0.0f), mid = ColormapTurbo(128.0f / 255.0f), hi = ColormapTurbo(1.0f);
  EXPECT_NEAR(lo.r, 0.18995f, 2e-3f);
  EXPECT_NEAR(lo.g, 0.07176f, 2e-3f);
  EXPECT_NEAR(lo.b, 0.23217f, 2e-3f);
  EXPECT_NEAR(mid.r, 0.64362f, 8e-3f);
  EXPECT_NEAR(mid.g, 0.98999f, 8e-3f);
  EXPECT_NEAR(mid.b, 0.23356f, 8e-3f);
  EXPECT_NEAR(hi.r, 0.47960f, 2e-3f);
  EXPECT_NEAR(hi.g, 0.01583f, 2e-3f);
  EXPECT_NEAR(hi.b, 0.01055f, 2e-3f);
}

TEST(ColormapTurbo, RunsBlueThenGreenThenRed) {
  const Rgb a = ColormapTurbo(0.15f), b = ColormapTurbo(0.5f), c = ColormapTurbo(0.9f);
  EXPECT_GT(a.b, a.r);
  EXPECT_GT(b.g, b.b);
  EXPECT_GT(c.r, c.g);
  EXPECT_GT(c.r, c.b);
}

TEST(ColormapTurbo, ClampsOutOfRangeAndNaN) {
  const Rgb lo = ColormapTurbo(0.0f), hi = ColormapTurbo(1.0f);
  for (float t : {-5.0f, -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()}) {
    const Rgb c = ColormapTurbo(t);
    EXPECT_EQ(c.r, lo.r);
    EXPECT_EQ(c.g, lo.g);
    EXPECT_EQ(c.b, lo.b);
  }
  for (float t : {1.0001f, 7.0f, std::numeric_limits<float>::infinity()}) {
    const Rgb c = ColormapTurbo(t);
    EXPECT_EQ(c.r, hi.r);
    EXPECT_EQ(c.g, hi.g);
    EXPECT_EQ(c.b, hi.b);
  }
}

TEST(ColormapTurbo, IsContinuousAndInRange) {
  Rgb prev = ColormapTurbo(0.0f);
  for (int i = 1; i <= 1000; ++i) {
    const Rgb c = ColormapTurbo(float(i) / 1000.0f);
    for (float v : {c.r, c.g, c.b}) {
      EXPECT_GE(v, 0.0f);
      EXPECT_LE(v, 1.0f);
    }
    // The steepest stretch of Turbo changes by about 0.11 per 1/32; per 1/1000 that is < 0.01.
    EXPECT_LT(std::fabs(c.r - prev.r) + std::fabs(c.g - prev.g) + std::fabs(c.b - prev.b), 0.02f) << "at " << i;
    prev = c;
  }
}

}  // namespace
}  // namespace edmc::render
