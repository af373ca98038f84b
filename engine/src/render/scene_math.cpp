// The renderer's helpers that need no GL (keyscope_render_scene): bounds of a skeleton, the
// side-by-side offset, the error colour ramp, the split of the viewport between sky and ground.
#include <algorithm>
#include <cmath>

#include "keyscope/render/skeleton_renderer.hpp"

namespace keyscope::render {

Bounds skeleton_bounds(const SkeletonDraw& skeleton, float metres_per_unit) {
  Bounds box;
  for (const glm::vec3& joint : skeleton.joints) box.add((joint + skeleton.offset) * metres_per_unit);
  return box;
}

glm::vec3 side_by_side_offset(const Bounds& first, float metres_per_unit) {
  if (first.empty() || metres_per_unit <= 0.0f) return glm::vec3(0.0f);
  const glm::vec3 size = first.size();
  const float gap = std::max({size.x, size.z, size.y * 0.45f}) + size.y * 0.15f;
  return glm::vec3(gap / metres_per_unit, 0.0f, 0.0f);
}

glm::vec3 error_color(float normalised_error) {
  const float t = std::clamp(std::isfinite(normalised_error) ? normalised_error : 1.0f, 0.0f, 1.0f);
  const glm::vec3 green(0.30f, 0.78f, 0.42f);
  const glm::vec3 yellow(0.98f, 0.82f, 0.25f);
  const glm::vec3 red(0.90f, 0.22f, 0.20f);
  return t < 0.5f ? glm::mix(green, yellow, t * 2.0f) : glm::mix(yellow, red, (t - 0.5f) * 2.0f);
}

namespace detail {

namespace {
constexpr std::array<glm::vec2, 4> kSquare{glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)};
}  // namespace

float ScreenPolygon::area() const {
  float twice = 0.0f;
  for (int i = 0; i < count; ++i) {
    const glm::vec2 a = corners[static_cast<std::size_t>(i)];
    const glm::vec2 b = corners[static_cast<std::size_t>((i + 1) % count)];
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5f * twice;
}

// Sutherland-Hodgman against one line: a convex square cut by a line keeps at most 5 corners.
ScreenPolygon clip_square(const std::array<float, 4>& values_at_corners) {
  ScreenPolygon polygon;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t next = (i + 1) % 4;
    const float here = values_at_corners[i];
    const float there = values_at_corners[next];
    if (!(std::isfinite(here) && std::isfinite(there))) return {};
    if (here <= 0.0f) polygon.corners[static_cast<std::size_t>(polygon.count++)] = kSquare[i];
    if ((here < 0.0f && there > 0.0f) || (here > 0.0f && there < 0.0f)) {
      const float t = here / (here - there);
      polygon.corners[static_cast<std::size_t>(polygon.count++)] = glm::mix(kSquare[i], kSquare[next], t);
    }
  }
  if (polygon.count < 3 || polygon.area() <= 1e-7f) return {};
  return polygon;
}

SkyGroundSplit split_sky_ground(const glm::mat4& inverse_view_proj, const glm::vec3& eye, const glm::vec3& forward,
                                float ground_height, float split_depth, float sky_overlap_ndc) {
  SkyGroundSplit split;
  const float height = eye.y - ground_height;
  if (!(height > 0.0f)) {
    split.sky = clip_square({-1.0f, -1.0f, -1.0f, -1.0f});
    return split;
  }
  // A corner's ray r (eye to the far plane) meets the ground at depth height * dot(r, f) / -r.y;
  // that is at most split_depth where split_depth * r.y + height * dot(r, f) <= 0. Under a
  // perspective projection r is affine in the screen point, so this is too: exact at the corners.
  std::array<float, 4> ground_side{};
  for (std::size_t i = 0; i < 4; ++i) {
    const glm::vec4 far_point = inverse_view_proj * glm::vec4(kSquare[i], 1.0f, 1.0f);
    const glm::vec3 ray = glm::vec3(far_point) / far_point.w - eye;
    ground_side[i] = split_depth * ray.y + height * glm::dot(ray, forward);
  }
  // In NDC units (distance to the line), so the overlap is a distance on screen.
  const float gx = 0.5f * (ground_side[1] - ground_side[0]);
  const float gy = 0.5f * (ground_side[3] - ground_side[0]);
  const float gradient = std::sqrt(gx * gx + gy * gy);
  const float scale = gradient > 1e-20f ? 1.0f / gradient : 1.0f;
  std::array<float, 4> sky_side{};
  for (std::size_t i = 0; i < 4; ++i) {
    ground_side[i] *= scale;
    sky_side[i] = -ground_side[i] - sky_overlap_ndc;
  }
  split.ground = clip_square(ground_side);
  split.sky = clip_square(sky_side);
  return split;
}

glm::ivec4 screen_rect_of_box(const glm::mat4& view_proj, const Bounds& box, int width, int height, int margin) {
  const glm::ivec4 whole(0, 0, std::max(width, 0), std::max(height, 0));
  if (box.empty()) return glm::ivec4(0);
  glm::vec2 low(INFINITY);
  glm::vec2 high(-INFINITY);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 point((corner & 1) != 0 ? box.max.x : box.min.x, (corner & 2) != 0 ? box.max.y : box.min.y,
                          (corner & 4) != 0 ? box.max.z : box.min.z);
    const glm::vec4 clip = view_proj * glm::vec4(point, 1.0f);
    // Behind or too close to the eye the projection is unbounded: draw-anywhere.
    if (!(clip.w > 1e-4f) || !std::isfinite(clip.x) || !std::isfinite(clip.y)) return whole;
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    low = glm::min(low, ndc);
    high = glm::max(high, ndc);
  }
  const glm::vec2 size(static_cast<float>(width), static_cast<float>(height));
  const glm::vec2 from = glm::clamp((low * 0.5f + 0.5f) * size - static_cast<float>(margin), glm::vec2(0.0f), size);
  const glm::vec2 to = glm::clamp((high * 0.5f + 0.5f) * size + static_cast<float>(margin), glm::vec2(0.0f), size);
  return glm::ivec4(static_cast<int>(std::floor(from.x)), static_cast<int>(std::floor(from.y)),
                    static_cast<int>(std::ceil(to.x)), static_cast<int>(std::ceil(to.y)));
}

}  // namespace detail

}  // namespace keyscope::render
