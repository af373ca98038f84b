// The bones' instanced mesh (skeleton_renderer.hpp, detail::bone_tube_mesh): no GL.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "keyscope/render/skeleton_renderer.hpp"

namespace keyscope::render::detail {

// In skeleton.vert's vertex format. Triangles are counter-clockwise seen from outside in the
// vertex shader's right-handed frame (u, v, w): culling GL_BACK drops the far half.
InstanceMesh bone_tube_mesh(int segments) {
  InstanceMesh mesh;
  const int sides = std::clamp(segments, 3, 64);
  for (const float cap : {0.0f, 1.0f}) {
    for (int segment = 0; segment < sides; ++segment) {
      const float azimuth = 2.0f * std::numbers::pi_v<float> * static_cast<float>(segment) / static_cast<float>(sides);
      mesh.vertices.emplace_back(std::cos(azimuth), std::sin(azimuth), 0.0f, cap);
    }
  }
  for (int segment = 0; segment < sides; ++segment) {
    const auto a = static_cast<unsigned short>(segment);  // start rim
    const auto b = static_cast<unsigned short>((segment + 1) % sides);
    const auto c = static_cast<unsigned short>(a + sides);  // end rim
    const auto d = static_cast<unsigned short>(b + sides);
    mesh.indices.insert(mesh.indices.end(), {a, b, c, b, d, c});
  }
  return mesh;
}

glm::vec3 unit_position(const glm::vec4& vertex) {
  const float radial = std::sqrt(std::max(0.0f, 1.0f - vertex.z * vertex.z));
  return {vertex.x * radial, vertex.y * radial, vertex.z};
}

}  // namespace keyscope::render::detail
