// The bones' instanced mesh (no GL), at both levels of detail the renderer draws: the cone's
// side only, facing outwards, the triangle count it is meant to have, its two open rims on the
// circles where it meets the end spheres. (The joints are impostors: SkeletonRendererTest.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include <glm/glm.hpp>

#include "keyscope/render/skeleton_renderer.hpp"

namespace keyscope::render {
namespace {

using Edge = std::pair<unsigned, unsigned>;

// How often each directed edge occurs in the mesh's triangles.
std::map<Edge, int> directed_edges(const detail::InstanceMesh& mesh) {
  std::map<Edge, int> edges;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      ++edges[{mesh.indices[t + static_cast<std::size_t>(k)], mesh.indices[t + static_cast<std::size_t>((k + 1) % 3)]}];
    }
  }
  return edges;
}

// The tube's vertices for a straight, untapered bone of this length along +z.
glm::vec3 tube_position(const glm::vec4& vertex, float length) {
  return detail::unit_position(vertex) + glm::vec3(0.0f, 0.0f, vertex.w * length);
}

struct TubeDetail {
  int segments;
  std::size_t triangles;
};
const TubeDetail kTubes[] = {{detail::kFineTubeSegments, 28}, {detail::kCoarseTubeSegments, 16}};

TEST(BoneTubeMesh, IsTheConesSideFacingOutwards) {
  for (const TubeDetail& level : kTubes) {
    SCOPED_TRACE(level.segments);
    const detail::InstanceMesh tube = detail::bone_tube_mesh(level.segments);
    ASSERT_EQ(tube.indices.size() % 3, 0u);
    EXPECT_EQ(tube.indices.size() / 3, level.triangles);  // two triangles a side
    int start_rim = 0;
    int end_rim = 0;
    for (const glm::vec4& vertex : tube.vertices) {
      // Latitude 0 on both caps: skeleton.vert moves it to where the cone touches each sphere.
      EXPECT_EQ(vertex.z, 0.0f);
      (vertex.w == 0.0f ? start_rim : end_rim) += 1;
    }
    EXPECT_EQ(start_rim, end_rim);
    constexpr float kLength = 3.0f;
    for (std::size_t t = 0; t + 2 < tube.indices.size(); t += 3) {
      const glm::vec3 a = tube_position(tube.vertices[tube.indices[t]], kLength);
      const glm::vec3 b = tube_position(tube.vertices[tube.indices[t + 1]], kLength);
      const glm::vec3 c = tube_position(tube.vertices[tube.indices[t + 2]], kLength);
      // Each triangle joins the two rims and faces away from the axis.
      EXPECT_GT(std::max({a.z, b.z, c.z}) - std::min({a.z, b.z, c.z}), kLength - 1e-4f) << "triangle " << t / 3;
      const glm::vec3 normal = glm::cross(b - a, c - a);
      const glm::vec3 centre = (a + b + c) / 3.0f;
      EXPECT_GT(glm::length(normal), 1e-3f) << "triangle " << t / 3;
      EXPECT_GT(glm::dot(normal, glm::vec3(centre.x, centre.y, 0.0f)), 0.0f) << "triangle " << t / 3;
    }
  }
}

TEST(BoneTubeMesh, IsOpenOnlyAtItsTwoRims) {
  for (const TubeDetail& level : kTubes) {
    SCOPED_TRACE(level.segments);
    const detail::InstanceMesh tube = detail::bone_tube_mesh(level.segments);
    const auto edges = directed_edges(tube);
    // Edges without a reverse are the boundary: they all run along one rim (same cap).
    std::set<int> rims;
    int boundary = 0;
    for (const auto& [edge, count] : edges) {
      EXPECT_EQ(count, 1);
      if (edges.count({edge.second, edge.first}) != 0) continue;
      ++boundary;
      const glm::vec4& a = tube.vertices[edge.first];
      const glm::vec4& b = tube.vertices[edge.second];
      EXPECT_EQ(a.w, b.w) << edge.first << "->" << edge.second;
      rims.insert(static_cast<int>(a.w));
    }
    EXPECT_EQ(boundary, 2 * level.segments);
    EXPECT_EQ(rims, (std::set<int>{0, 1}));
  }
}

}  // namespace
}  // namespace keyscope::render
