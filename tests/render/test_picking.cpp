// Ray-sphere picking of key nodes from plain arrays.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "render/camera.h"
#include "render/picking.h"

namespace edmc::render {
namespace {

const Ray kAlongZ{{0, 0, 10}, {0, 0, -1}};

TEST(PickSphere, ReturnsTheNearestHitAndItsEntryDistance) {
  // Three spheres on the ray (z = -2, 3, 0) and one beside it.
  const std::vector<float> c = {0, 0, -2, 0, 0, 3, 5, 0, 0, 0, 0.1f, 0};
  const SphereHit hit = PickSphere(kAlongZ, c.data(), 4, nullptr, 0.5f);
  EXPECT_EQ(hit.index, 1);
  EXPECT_NEAR(hit.distance, 10.0f - 3.0f - 0.5f, 1e-5f);
}

TEST(PickSphere, UsesPerNodeRadii) {
  const std::vector<float> c = {0, 0, 0, 0, 0, 3};
  const std::vector<float> r = {4.0f, 0.5f};  // the far sphere is big enough to be entered first
  const SphereHit hit = PickSphere(kAlongZ, c.data(), 2, r.data(), 0.0f);
  EXPECT_EQ(hit.index, 0);
  EXPECT_NEAR(hit.distance, 6.0f, 1e-5f);
}

TEST(PickSphere, MissesSpheresBesideOrBehindTheRay) {
  const std::vector<float> c = {2, 0, 0, 0, 0, 12};  // beside; behind the origin
  EXPECT_EQ(PickSphere(kAlongZ, c.data(), 2, nullptr, 0.5f).index, -1);
  EXPECT_EQ(PickSphere(kAlongZ, nullptr, 5, nullptr, 0.5f).index, -1);
  EXPECT_EQ(PickSphere(kAlongZ, c.data(), 0, nullptr, 0.5f).index, -1);
}

TEST(PickSphere, OriginInsideASphereHitsItAtDistanceZero) {
  const std::vector<float> c = {0, 0, 9.8f, 0, 0, 5};
  const SphereHit hit = PickSphere(kAlongZ, c.data(), 2, nullptr, 0.5f);
  EXPECT_EQ(hit.index, 0);
  EXPECT_EQ(hit.distance, 0.0f);
}

TEST(PickSphere, SkipsNonFiniteAndBreaksTiesByLowerIndex) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> c = {nan, 0, 0, 0, 0, 1, 0, 0, 1};
  EXPECT_EQ(PickSphere(kAlongZ, c.data(), 3, nullptr, 0.5f).index, 1);
  const std::vector<float> r = {1.0f, nan, 1.0f};
  EXPECT_EQ(PickSphere(kAlongZ, c.data(), 3, r.data(), 0.0f).index, 2);
}

TEST(PickSphere, PicksTheNodeUnderItsProjectedPixel) {
  Camera cam;
  cam.Fit({-1, -1, -1}, {1, 1, 1});
  const std::vector<float> c = {-0.6f, 0.5f, 0, 0.7f, -0.4f, 0.2f, 0, 0, -0.8f};
  for (int i = 0; i < 3; ++i) {
    const glm::vec3 px = cam.WorldToPixel({c[3 * i], c[3 * i + 1], c[3 * i + 2]}, 300, 200);
    EXPECT_EQ(PickSphere(cam.PixelRay(px.x, px.y, 300, 200), c.data(), 3, nullptr, 0.05f).index, i);
  }
}

}  // namespace
}  // namespace edmc::render
