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

TEST(ColormapViridis, EndsAndMiddleMatchThePublishedTable) {
  const Rgb lo = ColormapViridis(0), mid = ColormapViridis(0.5f), hi = ColormapViridis(1);
  EXPECT_NEAR(lo.r, 0.267004f, 1e-3f);  // entries 0, 128 and 255
  EXPECT_NEAR(lo.b, 0.329415f, 1e-3f);
  EXPECT_NEAR(mid.g, 0.566949f, 3e-3f);
  EXPECT_NEAR(hi.r, 0.993248f, 1e-3f);
  EXPECT_NEAR(hi.g, 0.906157f, 1e-3f);
  // Its lightness rises all the way (it reads in grey), unlike Turbo's.
  float last = -1;
  for (int i = 0; i <= 64; ++i) {
    const Rgb c = ColormapViridis(float(i) / 64);
    const float y = 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
    EXPECT_GT(y, last) << i;
    last = y;
  }
}

TEST(ColormapCoolWarm, IsGreyInTheMiddleAndSymmetricInLightness) {
  const Rgb mid = ColormapCoolWarm(0.5f);
  EXPECT_NEAR(mid.r, mid.g, 2e-3f);
  EXPECT_NEAR(mid.g, mid.b, 2e-3f);
  const Rgb lo = ColormapCoolWarm(0), hi = ColormapCoolWarm(1);
  EXPECT_GT(lo.b, lo.r);  // blue below
  EXPECT_GT(hi.r, hi.b);  // red above
  for (float d : {0.1f, 0.25f, 0.4f}) {
    const Rgb a = ColormapCoolWarm(0.5f - d), b = ColormapCoolWarm(0.5f + d);
    const float ya = 0.2126f * a.r + 0.7152f * a.g + 0.0722f * a.b, yb = 0.2126f * b.r + 0.7152f * b.g + 0.0722f * b.b;
    EXPECT_NEAR(ya, yb, 0.08f) << d;  // as strong either way
  }
}

TEST(Colormap, NamesAndDispatch) {
  EXPECT_STREQ(ColormapName(Colormap::kViridis), "viridis");
  const Rgb a = ColormapRgb(Colormap::kCoolWarm, 0.3f), b = ColormapCoolWarm(0.3f);
  EXPECT_EQ(a.r, b.r);
  EXPECT_EQ(ColormapRgb(Colormap::kTurbo, 0.7f).g, ColormapTurbo(0.7f).g);
}

}  // namespace
}  // namespace edmc::render
