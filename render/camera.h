// Orbit camera: the eye moves on a sphere (yaw, pitch, distance) around a target point.
// Pure math on glm, no GL: the app feeds it mouse deltas and gets View()/Projection().
#pragma once

#include <glm/glm.hpp>

#include "render/ray.h"

namespace edmc::render {

class Camera {
 public:
  Camera();

  // World "up" (default +Y; captures in Z-up coordinates pass +Z). Normalised; a zero vector is
  // ignored. Keeps yaw/pitch/distance, so the view turns with the new basis.
  void SetUpAxis(const glm::vec3& up);

  // Mouse drag in pixels: dx > 0 turns the scene to the right, dy > 0 (down) raises the eye.
  // Pitch stays within +-89 degrees so the view never flips.
  void Rotate(float dx_px, float dy_px);
  // The same at a speed that follows the view: a drag across the whole height of a view of
  // `viewport_height_px` turns the camera half a turn, so big and small windows feel alike.
  void RotateInView(float dx_px, float dy_px, float viewport_height_px);
  // Moves the target so the point under the cursor follows the mouse (needs the view's height).
  void Pan(float dx_px, float dy_px, float viewport_height_px);
  // factor > 1 moves closer, < 1 farther; non-positive or non-finite factors are ignored.
  void Zoom(float factor);
  // Zooms toward (or away from) what is under pixel (x, y) of a width x height view: the point
  // of the target's depth plane under the cursor stays under the cursor.
  void ZoomToward(float factor, float x_px, float y_px, int width, int height);
  // Looks at `center` from `direction` (from the centre toward the eye; normalised here) at
  // `distance`; the pitch is clamped as Rotate clamps it. Non-finite input is ignored.
  void LookAt(const glm::vec3& center, const glm::vec3& direction, float distance);
  // The unit direction from the target to the eye.
  glm::vec3 EyeDirection() const;
  // Centres the box and sets the distance so its bounding sphere fills the view, keeping the
  // current direction. The result becomes the home that Reset() returns to. An empty or
  // non-finite box is ignored.
  void Fit(const glm::vec3& box_min, const glm::vec3& box_max);
  // Sets the scene extent used for the near/far planes without moving the camera (e.g. when
  // playback moves the mesh beyond the box last fitted).
  void SetSceneBounds(const glm::vec3& box_min, const glm::vec3& box_max);
  // Back to the default direction and the last Fit (or the constructor's defaults).
  void Reset();

  glm::mat4 View() const;
  // OpenGL clip conventions (depth -1..1). Near/far enclose the scene bounds.
  glm::mat4 Projection(float aspect) const;
  // The vertical field of view Projection uses: fov_y(), widened for views narrower than
  // kMinFitAspect so they show as much across as a view of that aspect would.
  float FovYFor(float aspect) const;
  static constexpr float kMinFitAspect = 0.5f;
  glm::vec3 Eye() const;

  // The ray through pixel (x, y) of a width x height view, origin at the top-left corner
  // (as ImGui reports mouse positions); x = 0.5 is the centre of the first pixel column.
  Ray PixelRay(float x_px, float y_px, int width, int height) const;
  // Where a world point lands in the view, in the same pixel convention; z is the NDC depth
  // (-1 near .. 1 far; outside that range the point is clipped).
  glm::vec3 WorldToPixel(const glm::vec3& p, int width, int height) const;

  glm::vec3 target() const { return target_; }
  glm::vec3 up() const { return up_; }
  float distance() const { return distance_; }
  float yaw() const { return yaw_; }
  float pitch() const { return pitch_; }
  float fov_y() const { return fov_y_; }
  void set_fov_y(float radians);
  void set_orbit(float yaw, float pitch, float distance);

 private:
  glm::vec3 Forward() const;  // unit vector from eye to target

  glm::vec3 up_{0.0f, 1.0f, 0.0f};
  glm::vec3 front_ref_{0.0f, 0.0f, 1.0f};  // direction of the eye at yaw 0, pitch 0
  glm::vec3 target_{0.0f};
  float yaw_ = 0.0f;
  float pitch_ = 0.0f;
  float distance_ = 3.0f;
  float fov_y_ = 0.0f;
  glm::vec3 scene_center_{0.0f};
  float scene_radius_ = 1.0f;
  glm::vec3 home_target_{0.0f};
  float home_distance_ = 3.0f;
};

}  // namespace edmc::render
