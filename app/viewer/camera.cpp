#include "camera.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace keyscope::viewer {

namespace {
constexpr float kDegrees = 3.14159265358979f / 180.0f;
}

Eigen::Vector3f OrbitCamera::eye() const {
  const float yaw = yaw_degrees * kDegrees;
  const float pitch = pitch_degrees * kDegrees;
  const Eigen::Vector3f direction(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                                  std::cos(pitch) * std::cos(yaw));
  return target + distance * direction;
}

void OrbitCamera::orbit(float dx_pixels, float dy_pixels) {
  yaw_degrees = std::fmod(yaw_degrees - 0.3f * dx_pixels, 360.0f);
  pitch_degrees = std::clamp(pitch_degrees + 0.3f * dy_pixels, -85.0f, 85.0f);
}

void OrbitCamera::pan(float dx_pixels, float dy_pixels, float viewport_height_pixels) {
  const Eigen::Vector3f forward = (target - eye()).normalized();
  const Eigen::Vector3f right = forward.cross(Eigen::Vector3f::UnitY()).normalized();
  const Eigen::Vector3f up = right.cross(forward);
  // World units per pixel at the target's depth, so the target follows the mouse.
  const float per_pixel =
      2.0f * distance * std::tan(0.5f * fov_y_degrees * kDegrees) / std::max(viewport_height_pixels, 1.0f);
  target += (-dx_pixels * right + dy_pixels * up) * per_pixel;
}

void OrbitCamera::zoom(float wheel_steps) {
  distance = std::clamp(distance * std::pow(0.9f, wheel_steps), 1e-3f, 1e6f);
}

void OrbitCamera::frame(const Eigen::Vector3f& box_min, const Eigen::Vector3f& box_max) {
  target = 0.5f * (box_min + box_max);
  const float radius = std::max(0.5f * (box_max - box_min).norm(), 1e-3f);
  distance = 1.15f * radius / std::sin(0.5f * fov_y_degrees * kDegrees);
}

}  // namespace keyscope::viewer
