#pragma once
// The viewport's orbit camera: yaw and pitch around a target at a distance. Pure maths (no GL);
// the renderer takes the eye, target and field of view it yields.

#include <Eigen/Core>

namespace keyscope::viewer {

struct OrbitCamera {
  Eigen::Vector3f target{0.0f, 0.0f, 0.0f};
  float yaw_degrees = 30.0f;     // around +Y (BVH's up axis)
  float pitch_degrees = 15.0f;   // above the horizon
  float distance = 300.0f;       // in the clip's units
  float fov_y_degrees = 40.0f;

  Eigen::Vector3f eye() const;
  void orbit(float dx_pixels, float dy_pixels);
  void pan(float dx_pixels, float dy_pixels, float viewport_height_pixels);
  void zoom(float wheel_steps);  // positive: closer
  // Puts the whole box in view, keeping the direction of view.
  void frame(const Eigen::Vector3f& box_min, const Eigen::Vector3f& box_max);
};

}  // namespace keyscope::viewer
