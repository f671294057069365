// Orbit camera and pixel rays: pure math, no GL.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "render/camera.h"

namespace edmc::render {
namespace {

constexpr int kW = 640, kH = 480;

float DistanceToRay(const Ray& r, const glm::vec3& p) {
  const glm::vec3 d = p - r.origin;
  return glm::length(d - glm::dot(d, r.direction) * r.direction);
}

Camera FittedCamera() {
  Camera cam;
  cam.Fit({-1, 0, -0.5f}, {1, 2, 0.5f});
  return cam;
}

TEST(Camera, FitKeepsEveryBoxCornerInView) {
  Camera cam = FittedCamera();
  EXPECT_NEAR(cam.target().y, 1.0f, 1e-6f);
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner((i & 1) ? 1.0f : -1.0f, (i & 2) ? 2.0f : 0.0f, (i & 4) ? 0.5f : -0.5f);
    const glm::vec3 px = cam.WorldToPixel(corner, kW, kH);
    EXPECT_GT(px.x, 0.0f) << i;
    EXPECT_LT(px.x, float(kW)) << i;
    EXPECT_GT(px.y, 0.0f) << i;
    EXPECT_LT(px.y, float(kH)) << i;
    EXPECT_GT(px.z, -1.0f) << "corner " << i << " in front of the near plane";
    EXPECT_LT(px.z, 1.0f) << "corner " << i << " beyond the far plane";
  }
}

TEST(Camera, FitFillsTheView) {
  // The fitted sphere's top reaches close to the view's top edge: not lost in the middle.
  Camera cam = FittedCamera();
  const float radius = 0.5f * glm::length(glm::vec3(2, 2, 1));
  const glm::mat4 view = cam.View();
  const glm::vec3 cam_up(view[0][1], view[1][1], view[2][1]);  // second row: the camera's up in world
  const glm::vec3 top = cam.WorldToPixel(cam.target() + radius * cam_up, kW, kH);
  EXPECT_GT(top.y, 0.0f);
  EXPECT_LT(top.y, 0.15f * kH);
}

TEST(Camera, CentrePixelRayPassesThroughTarget) {
  Camera cam = FittedCamera();
  cam.Rotate(40, -25);
  const Ray r = cam.PixelRay(kW / 2.0f, kH / 2.0f, kW, kH);
  EXPECT_NEAR(glm::length(r.direction), 1.0f, 1e-5f);
  EXPECT_LT(DistanceToRay(r, cam.target()), 1e-4f);
  EXPECT_GT(glm::dot(cam.target() - r.origin, r.direction), 0.0f);
}

TEST(Camera, PixelRayAndWorldToPixelAgree) {
  Camera cam = FittedCamera();
  for (const glm::vec2 px : {glm::vec2(0.5f, 0.5f), glm::vec2(600, 30), glm::vec2(100, 470)}) {
    const Ray r = cam.PixelRay(px.x, px.y, kW, kH);
    const glm::vec3 back = cam.WorldToPixel(r.origin + 3.0f * r.direction, kW, kH);
    EXPECT_NEAR(back.x, px.x, 1e-2f);
    EXPECT_NEAR(back.y, px.y, 1e-2f);
  }
  // Top-left origin: a pixel near the top has a ray that leans upwards of the centre ray.
  const Ray top = cam.PixelRay(kW / 2.0f, 1.0f, kW, kH);
  const Ray centre = cam.PixelRay(kW / 2.0f, kH / 2.0f, kW, kH);
  EXPECT_GT(top.direction.y, centre.direction.y);
}

TEST(Camera, RotateOrbitsAtConstantDistanceAndClampsPitch) {
  Camera cam = FittedCamera();
  const glm::vec3 eye0 = cam.Eye();
  cam.Rotate(50, 0);
  EXPECT_NEAR(glm::length(cam.Eye() - cam.target()), cam.distance(), 1e-4f);
  EXPECT_LT(cam.Eye().x, eye0.x) << "dragging right turns the scene right, so the eye moves left";
  cam.Rotate(0, 1e6f);
  EXPECT_NEAR(cam.pitch(), glm::radians(89.0f), 1e-5f);
  cam.Rotate(0, -1e6f);
  EXPECT_NEAR(cam.pitch(), -glm::radians(89.0f), 1e-5f);
  const glm::vec3 before = cam.Eye();
  cam.Rotate(std::numeric_limits<float>::quiet_NaN(), 3);
  EXPECT_EQ(cam.Eye(), before);
}

TEST(Camera, PanMakesTheTargetFollowTheCursor) {
  Camera cam = FittedCamera();
  const glm::vec3 old_target = cam.target();
  cam.Pan(30, -20, float(kH));
  const glm::vec3 px = cam.WorldToPixel(old_target, kW, kH);
  EXPECT_NEAR(px.x, kW / 2.0f + 30, 0.05f);
  EXPECT_NEAR(px.y, kH / 2.0f - 20, 0.05f);
}

TEST(Camera, ZoomScalesDistanceAndIgnoresBadFactors) {
  Camera cam = FittedCamera();
  const float d = cam.distance();
  cam.Zoom(2.0f);
  EXPECT_NEAR(cam.distance(), d / 2.0f, 1e-5f);
  for (float bad : {0.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    cam.Zoom(bad);
    EXPECT_NEAR(cam.distance(), d / 2.0f, 1e-5f) << bad;
  }
}

TEST(Camera, ResetReturnsToTheFittedHome) {
  Camera cam = FittedCamera();
  const glm::vec3 eye = cam.Eye(), target = cam.target();
  cam.Rotate(120, 40);
  cam.Pan(50, 50, float(kH));
  cam.Zoom(3.0f);
  cam.Reset();
  EXPECT_LT(glm::length(cam.Eye() - eye), 1e-4f);
  EXPECT_LT(glm::length(cam.target() - target), 1e-5f);
}

TEST(Camera, FitIgnoresEmptyAndNonFiniteBoxes) {
  Camera cam = FittedCamera();
  const glm::vec3 eye = cam.Eye();
  cam.Fit({1, 1, 1}, {0, 0, 0});
  cam.Fit({0, 0, 0}, {std::numeric_limits<float>::quiet_NaN(), 1, 1});
  EXPECT_EQ(cam.Eye(), eye);
}

TEST(Camera, UpAxisZKeepsZUpOnScreen) {
  Camera cam;
  cam.SetUpAxis({0, 0, 1});
  cam.Fit({-1, -1, 0}, {1, 1, 2});
  const glm::vec4 up_in_view = cam.View() * glm::vec4(0, 0, 1, 0);
  EXPECT_GT(up_in_view.y, 0.9f);
  // The default (yaw 0) view looks at a Z-up subject from its front, -Y.
  cam.set_orbit(0.0f, 0.0f, 5.0f);
  EXPECT_LT(cam.Eye().y, -4.9f);
}

// The wheel zooms toward the cursor: the point of the target's plane under it stays under it,
// and the camera gets closer.
TEST(Camera, ZoomTowardKeepsThePointUnderTheCursor) {
  Camera cam = FittedCamera();
  const float x = 480, y = 120;
  const Ray before = cam.PixelRay(x, y, kW, kH);
  const glm::vec3 forward = glm::normalize(cam.target() - cam.Eye());
  const glm::vec3 p = before.origin + before.direction * (glm::dot(cam.target() - before.origin, forward) /
                                                          glm::dot(before.direction, forward));
  const float d0 = cam.distance();
  cam.ZoomToward(1.5f, x, y, kW, kH);
  EXPECT_NEAR(cam.distance(), d0 / 1.5f, 1e-4f);
  const glm::vec3 px = cam.WorldToPixel(p, kW, kH);
  EXPECT_NEAR(px.x, x, 0.05f);
  EXPECT_NEAR(px.y, y, 0.05f);
  // At the centre it is a plain zoom.
  Camera c2 = FittedCamera();
  c2.ZoomToward(2.0f, 0.5f * kW, 0.5f * kH, kW, kH);
  EXPECT_NEAR(glm::length(c2.target() - FittedCamera().target()), 0.0f, 1e-5f);
  // Bad input changes nothing.
  Camera c3 = FittedCamera();
  c3.ZoomToward(std::numeric_limits<float>::quiet_NaN(), x, y, kW, kH);
  EXPECT_EQ(c3.distance(), FittedCamera().distance());
}

// A drag across the whole height of a view turns half a turn, whatever the view's size.
TEST(Camera, OrbitSpeedFollowsTheViewSize) {
  for (float h : {240.0f, 491.0f, 1000.0f}) {
    Camera cam;
    const float yaw = cam.yaw();
    cam.RotateInView(0.25f * h, 0, h);  // a quarter of the height sideways: a quarter of half a turn
    EXPECT_NEAR(std::remainder(yaw - cam.yaw(), 2 * std::numbers::pi_v<float>), 0.25f * std::numbers::pi_v<float>, 1e-4f) << h;
  }
}

TEST(Camera, LookAtPutsTheEyeOnTheGivenSide) {
  Camera cam = FittedCamera();
  for (const glm::vec3 dir : {glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0.3f, 0.5f, 0.8f)}) {
    cam.LookAt({0.2f, 1.0f, 0.1f}, dir, 2.5f);
    EXPECT_NEAR(glm::length(cam.target() - glm::vec3(0.2f, 1.0f, 0.1f)), 0.0f, 1e-6f);
    EXPECT_NEAR(cam.distance(), 2.5f, 1e-6f);
    EXPECT_NEAR(glm::dot(cam.EyeDirection(), glm::normalize(dir)), 1.0f, 1e-5f);
  }
  cam.LookAt({0, 1, 0}, {0, 1, 0}, 2);  // straight down: clamped to 89 degrees, not flipped
  EXPECT_GT(glm::dot(cam.EyeDirection(), glm::vec3(0, 1, 0)), 0.99f);
  const float d = cam.distance();
  cam.LookAt({0, 1, 0}, {0, 0, 0}, 2);  // no direction: ignored
  EXPECT_EQ(cam.distance(), d);
}

// A view narrower than 1:2 (a split A | B column) widens its field of view so it sees as much
// across as a 1:2 view: a figure fitted by height keeps its arms. Wider views are unchanged.
TEST(Camera, NarrowViewsWidenTheirFieldOfView) {
  Camera cam;
  EXPECT_FLOAT_EQ(cam.FovYFor(1.6f), cam.fov_y());
  EXPECT_FLOAT_EQ(cam.FovYFor(Camera::kMinFitAspect), cam.fov_y());
  const float aspect = 0.35f;
  const float across = aspect * std::tan(0.5f * cam.FovYFor(aspect));  // half the width seen at distance 1
  EXPECT_NEAR(across, Camera::kMinFitAspect * std::tan(0.5f * cam.fov_y()), 1e-6);
  cam.Fit({-1, -1, -1}, {1, 1, 1});
  // The box's side edge is inside the narrow view (it would be outside at the nominal fov).
  const glm::vec3 edge = cam.WorldToPixel(cam.target() + 0.9f * glm::normalize(glm::cross(cam.up(), cam.EyeDirection())), 35, 100);
  EXPECT_GT(edge.x, 0.0f);
  EXPECT_LT(edge.x, 35.0f);
}

}  // namespace
}  // namespace edmc::render
