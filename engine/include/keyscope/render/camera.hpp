#pragma once
// The viewport's camera: orbits a target point, pans in the view plane, zooms by distance.
// Everything is in metres in a Y-up world (the renderer scales the data by metres_per_unit).
#include <glm/glm.hpp>

namespace keyscope::render {

// An axis-aligned box; empty while min > max.
struct Bounds {
  glm::vec3 min{1e30f};
  glm::vec3 max{-1e30f};
  bool empty() const { return min.x > max.x; }
  void add(const glm::vec3& point) {
    min = glm::min(min, point);
    max = glm::max(max, point);
  }
  void add(const Bounds& other) {
    if (!other.empty()) {
      add(other.min);
      add(other.max);
    }
  }
  glm::vec3 center() const { return (min + max) * 0.5f; }
  glm::vec3 size() const { return max - min; }
};

class OrbitCamera {
 public:
  glm::vec3 target{0.0f, 1.0f, 0.0f};
  float distance = 4.0f;       // from the eye to the target
  float yaw = 0.6f;            // radians about +Y; 0 looks along -Z (the eye is on +Z)
  float pitch = 0.25f;         // radians above the horizon, clamped to (-1.5, 1.5)
  float fov_y = 0.6981317f;    // 40 degrees

  // Mouse drags in pixels: orbit turns about the target, pan slides the target in the view
  // plane so the ground under the cursor follows it (viewport_height: the viewport's pixels).
  void orbit(float dx_pixels, float dy_pixels);
  void pan(float dx_pixels, float dy_pixels, int viewport_height);
  // Wheel steps: positive moves closer (each step 12% of the distance).
  void zoom(float steps);

  // Frame-the-skeleton: looks at the box's centre from the current direction, from a distance
  // at which the whole box fits the view with a margin.
  void frame(const Bounds& box, float aspect);
  // Follow-the-root: moves the target over the point horizontally, keeping height and direction.
  void follow(const glm::vec3& point);

  glm::vec3 eye() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
};

}  // namespace keyscope::render
