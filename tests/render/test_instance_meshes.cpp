// The renderer's instanced meshes (no GL): the joint sphere is closed and faces outwards with
// the triangle count it is meant to have; the bone tube is the cone's side only, facing
// outwards, its two open rims on the circles where it meets the end spheres.
#include <gtest/gtest.h>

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

TEST(JointSphereMesh, HasTheIntendedTriangleCountAndUnitVertices) {
  const detail::InstanceMesh sphere = detail::joint_sphere_mesh();
  ASSERT_EQ(sphere.indices.size() % 3, 0u);
  // 12 segments x 6 bands: a fan of 12 at each pole, 4 bands of 12 quads between.
  EXPECT_EQ(sphere.indices.size() / 3, 120u);
  EXPECT_EQ(sphere.vertices.size(), 2u + 12u * 5u);
  for (const glm::vec4& vertex : sphere.vertices) {
    EXPECT_NEAR(glm::length(detail::unit_position(vertex)), 1.0f, 1e-5f);
    EXPECT_EQ(vertex.w, 0.0f);  // one sphere: the start cap's (start == end for a joint)
  }
  for (const unsigned short index : sphere.indices) EXPECT_LT(index, sphere.vertices.size());
}

TEST(JointSphereMesh, IsClosedWithConsistentWinding) {
  const detail::InstanceMesh sphere = detail::joint_sphere_mesh();
  const auto edges = directed_edges(sphere);
  // Closed and consistently wound: every directed edge once, and its reverse once.
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1) << edge.first << "->" << edge.second;
    const auto reverse = edges.find({edge.second, edge.first});
    EXPECT_TRUE(reverse != edges.end() && reverse->second == 1) << edge.first << "->" << edge.second;
  }
  // A sphere's Euler characteristic: V - E + F = 2.
  const long vertices = static_cast<long>(sphere.vertices.size());
  const long undirected_edges = static_cast<long>(edges.size()) / 2;
  const long faces = static_cast<long>(sphere.indices.size()) / 3;
  EXPECT_EQ(vertices - undirected_edges + faces, 2);
}

TEST(JointSphereMesh, EveryTriangleFacesOutwardsAndIsNotDegenerate) {
  const detail::InstanceMesh sphere = detail::joint_sphere_mesh();
  for (std::size_t t = 0; t + 2 < sphere.indices.size(); t += 3) {
    const glm::vec3 a = detail::unit_position(sphere.vertices[sphere.indices[t]]);
    const glm::vec3 b = detail::unit_position(sphere.vertices[sphere.indices[t + 1]]);
    const glm::vec3 c = detail::unit_position(sphere.vertices[sphere.indices[t + 2]]);
    // Counter-clockwise from outside: the right-hand normal points away from the centre.
    const glm::vec3 normal = glm::cross(b - a, c - a);
    EXPECT_GT(glm::length(normal), 1e-3f) << "triangle " << t / 3;
    EXPECT_GT(glm::dot(normal, (a + b + c) / 3.0f), 0.0f) << "triangle " << t / 3;
  }
}

TEST(BoneTubeMesh, IsTheConesSideFacingOutwards) {
  const detail::InstanceMesh tube = detail::bone_tube_mesh();
  ASSERT_EQ(tube.indices.size() % 3, 0u);
  EXPECT_EQ(tube.indices.size() / 3, 28u);  // 14 sides, two triangles each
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

TEST(BoneTubeMesh, IsOpenOnlyAtItsTwoRims) {
  const detail::InstanceMesh tube = detail::bone_tube_mesh();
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
  EXPECT_EQ(boundary, 2 * 14);
  EXPECT_EQ(rims, (std::set<int>{0, 1}));
}

}  // namespace
}  // namespace keyscope::render
