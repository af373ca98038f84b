#include "keyscope/render/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace keyscope::render {

namespace {
constexpr float kPitchLimit = 1.5f;
constexpr float kRadiansPerPixel = 0.008f;
constexpr float kMinDistance = 0.05f;
constexpr float kMaxDistance = 500.0f;

glm::vec3 forward_of(float yaw, float pitch) {
  // From the eye towards the target.
  return {-std::sin(yaw) * std::cos(pitch), -std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}
}  // namespace

void OrbitCamera::orbit(float dx_pixels, float dy_pixels) {
  yaw -= dx_pixels * kRadiansPerPixel;
  pitch = std::clamp(pitch + dy_pixels * kRadiansPerPixel, -kPitchLimit, kPitchLimit);
}

void OrbitCamera::pan(float dx_pixels, float dy_pixels, int viewport_height) {
  if (viewport_height <= 0) return;
  // World size of one pixel at the target's depth.
  const float metres_per_pixel = 2.0f * distance * std::tan(fov_y * 0.5f) / static_cast<float>(viewport_height);
  const glm::vec3 forward = forward_of(yaw, pitch);
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
  const glm::vec3 up = glm::cross(right, forward);
  target += (-dx_pixels * right + dy_pixels * up) * metres_per_pixel;
}

void OrbitCamera::zoom(float steps) {
  distance = std::clamp(distance * std::pow(0.88f, steps), kMinDistance, kMaxDistance);
}

void OrbitCamera::frame(const Bounds& box, float aspect) {
  if (box.empty()) return;
  target = box.center();
  const float radius = std::max(glm::length(box.size()) * 0.5f, 0.05f);
  // The bounding sphere fits the narrower of the two fields of view, with a small margin.
  const float half_fov_y = fov_y * 0.5f;
  const float half_fov_x = std::atan(std::tan(half_fov_y) * std::max(aspect, 1e-3f));
  const float half_fov = std::min(half_fov_x, half_fov_y);
  distance = std::clamp(radius * 1.08f / std::sin(half_fov), kMinDistance, kMaxDistance);
}

void OrbitCamera::follow(const glm::vec3& point) {
  target.x = point.x;
  target.z = point.z;
}

glm::vec3 OrbitCamera::eye() const { return target - forward_of(yaw, pitch) * distance; }

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye(), target, glm::vec3(0, 1, 0)); }

glm::mat4 OrbitCamera::projection(float aspect) const {
  // Near and far follow the distance so depth precision stays good at every zoom.
  const float near_plane = std::max(distance * 0.01f, 0.005f);
  const float far_plane = distance * 20.0f + 50.0f;
  return glm::perspective(fov_y, std::max(aspect, 1e-3f), near_plane, far_plane);
}

}  // namespace keyscope::render
