// Orbit camera (see camera.h).
#include "render/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace edmc::render {
namespace {

constexpr float kRadiansPerPixel = 0.008f;
constexpr float kMaxPitch = glm::radians(89.0f);
constexpr float kDefaultYaw = 0.35f;    // a slight three-quarter view reads shape better
constexpr float kDefaultPitch = 0.15f;
constexpr float kFitMargin = 1.08f;     // a little air around the fitted sphere

bool Finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

Camera::Camera() : yaw_(kDefaultYaw), pitch_(kDefaultPitch), fov_y_(glm::radians(40.0f)) {}

void Camera::SetUpAxis(const glm::vec3& up) {
  if (!Finite(up) || glm::length(up) < 1e-6f) return;
  up_ = glm::normalize(up);
  // Eye at yaw 0 faces the subject: +Z for Y-up scenes, -Y for Z-up ones (their usual "front").
  const glm::vec3 ref = std::abs(up_.y) > 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(0, -1, 0);
  front_ref_ = glm::normalize(ref - glm::dot(ref, up_) * up_);
}

glm::vec3 Camera::Eye() const {
  const glm::vec3 right_ref = glm::cross(up_, front_ref_);
  const glm::vec3 dir = std::cos(pitch_) * (std::sin(yaw_) * right_ref + std::cos(yaw_) * front_ref_) +
                        std::sin(pitch_) * up_;
  return target_ + distance_ * dir;
}

glm::vec3 Camera::Forward() const { return glm::normalize(target_ - Eye()); }

void Camera::Rotate(float dx_px, float dy_px) {
  if (!std::isfinite(dx_px) || !std::isfinite(dy_px)) return;
  yaw_ = std::remainder(yaw_ - dx_px * kRadiansPerPixel, 2.0f * glm::pi<float>());
  pitch_ = std::clamp(pitch_ + dy_px * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void Camera::RotateInView(float dx_px, float dy_px, float viewport_height_px) {
  if (!(viewport_height_px > 1.0f)) return Rotate(dx_px, dy_px);
  const float scale = glm::pi<float>() / viewport_height_px / kRadiansPerPixel;
  Rotate(dx_px * scale, dy_px * scale);
}

void Camera::Pan(float dx_px, float dy_px, float viewport_height_px) {
  if (!(viewport_height_px > 0.0f) || !std::isfinite(dx_px) || !std::isfinite(dy_px)) return;
  const glm::vec3 forward = Forward();
  const glm::vec3 right = glm::normalize(glm::cross(forward, up_));
  const glm::vec3 cam_up = glm::cross(right, forward);
  // World units per pixel at the target's depth, so the target plane follows the cursor.
  const float per_px = 2.0f * distance_ * std::tan(0.5f * fov_y_) / viewport_height_px;
  target_ += (-dx_px * right + dy_px * cam_up) * per_px;
}

void Camera::Zoom(float factor) {
  if (!(factor > 0.0f) || !std::isfinite(factor)) return;
  distance_ = std::clamp(distance_ / factor, 1e-4f * scene_radius_, 1e3f * scene_radius_);
}

void Camera::ZoomToward(float factor, float x_px, float y_px, int width, int height) {
  if (!(factor > 0.0f) || !std::isfinite(factor) || !std::isfinite(x_px) || !std::isfinite(y_px)) return;
  // The cursor's ray meets the plane through the target facing the camera at p; moving the
  // target toward p by the share the distance shrank keeps p under the cursor.
  const Ray ray = PixelRay(x_px, y_px, width, height);
  const glm::vec3 forward = Forward();
  const float denom = glm::dot(ray.direction, forward);
  const float before = distance_;
  Zoom(factor);
  if (!(denom > 1e-6f)) return;
  const glm::vec3 p = ray.origin + ray.direction * (glm::dot(target_ - ray.origin, forward) / denom);
  if (!Finite(p)) return;
  target_ += (p - target_) * (1.0f - distance_ / before);
}

void Camera::LookAt(const glm::vec3& center, const glm::vec3& direction, float distance) {
  if (!Finite(center) || !Finite(direction) || glm::length(direction) < 1e-6f || !(distance > 0.0f) ||
      !std::isfinite(distance))
    return;
  const glm::vec3 d = glm::normalize(direction);
  const glm::vec3 right_ref = glm::cross(up_, front_ref_);
  target_ = center;
  set_orbit(std::atan2(glm::dot(d, right_ref), glm::dot(d, front_ref_)),
            std::asin(std::clamp(glm::dot(d, up_), -1.0f, 1.0f)), distance);
}

glm::vec3 Camera::EyeDirection() const { return -Forward(); }

void Camera::SetSceneBounds(const glm::vec3& box_min, const glm::vec3& box_max) {
  if (!Finite(box_min) || !Finite(box_max) || glm::any(glm::greaterThan(box_min, box_max))) return;
  scene_center_ = 0.5f * (box_min + box_max);
  scene_radius_ = std::max(0.5f * glm::length(box_max - box_min), 1e-6f);
}

void Camera::Fit(const glm::vec3& box_min, const glm::vec3& box_max) {
  if (!Finite(box_min) || !Finite(box_max) || glm::any(glm::greaterThan(box_min, box_max))) return;
  SetSceneBounds(box_min, box_max);
  target_ = scene_center_;
  // The sphere touches the view's top and bottom edges at this distance (the narrower of the
  // two directions for aspect >= 1).
  distance_ = kFitMargin * scene_radius_ / std::sin(0.5f * fov_y_);
  home_target_ = target_;
  home_distance_ = distance_;
}

void Camera::Reset() {
  yaw_ = kDefaultYaw;
  pitch_ = kDefaultPitch;
  target_ = home_target_;
  distance_ = home_distance_;
}

void Camera::set_fov_y(float radians) {
  if (radians > glm::radians(1.0f) && radians < glm::radians(170.0f)) fov_y_ = radians;
}

void Camera::set_orbit(float yaw, float pitch, float distance) {
  if (!std::isfinite(yaw) || !std::isfinite(pitch) || !(distance > 0.0f) || !std::isfinite(distance)) return;
  yaw_ = std::remainder(yaw, 2.0f * glm::pi<float>());
  pitch_ = std::clamp(pitch, -kMaxPitch, kMaxPitch);
  distance_ = distance;
}

glm::mat4 Camera::View() const { return glm::lookAt(Eye(), target_, up_); }

float Camera::FovYFor(float aspect) const {
  // A view narrower than kMinFitAspect (the halves of a split A | B column) sees at least that
  // share of its height across: the figure a Fit framed by height shrinks instead of losing
  // its arms at the sides.
  if (!(aspect > 0.0f) || aspect >= kMinFitAspect) return fov_y_;
  const float t = std::tan(0.5f * fov_y_) * kMinFitAspect / aspect;
  return 2.0f * std::atan(t);
}

glm::mat4 Camera::Projection(float aspect) const {
  if (!(aspect > 0.0f) || !std::isfinite(aspect)) aspect = 1.0f;
  // Clip planes hug the scene sphere (with room for motion) for depth precision; the ratio
  // far/near is capped at 1000 so a close-up still has a usable depth buffer.
  const float d = glm::length(Eye() - scene_center_);
  const float far_plane = d + 2.0f * scene_radius_;
  const float near_plane = std::max(d - 2.0f * scene_radius_, far_plane / 1000.0f);
  return glm::perspective(FovYFor(aspect), aspect, near_plane, far_plane);
}

Ray Camera::PixelRay(float x_px, float y_px, int width, int height) const {
  const float w = static_cast<float>(std::max(width, 1));
  const float h = static_cast<float>(std::max(height, 1));
  const glm::vec2 ndc(2.0f * x_px / w - 1.0f, 1.0f - 2.0f * y_px / h);
  const glm::mat4 inv = glm::inverse(Projection(w / h) * View());
  const glm::vec4 near_h = inv * glm::vec4(ndc, -1.0f, 1.0f);
  const glm::vec4 far_h = inv * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 near_p = glm::vec3(near_h) / near_h.w;
  const glm::vec3 far_p = glm::vec3(far_h) / far_h.w;
  return Ray{near_p, glm::normalize(far_p - near_p)};
}

glm::vec3 Camera::WorldToPixel(const glm::vec3& p, int width, int height) const {
  const float w = static_cast<float>(std::max(width, 1));
  const float h = static_cast<float>(std::max(height, 1));
  const glm::vec4 clip = Projection(w / h) * View() * glm::vec4(p, 1.0f);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return {(ndc.x + 1.0f) * 0.5f * w, (1.0f - ndc.y) * 0.5f * h, ndc.z};
}

}  // namespace edmc::render
