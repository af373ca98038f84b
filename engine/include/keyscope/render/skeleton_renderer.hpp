#pragma once
// The 3-D viewport: a skeleton (or two, side by side or overlaid) as shaded, tapered bones
// with joint spheres, on a ground grid with a soft shadow, under simple studio lighting.
//
// Input is plain data (joint world positions + parent indices + optional per-bone colours), so
// the renderer needs no motion model. Needs a current GL 3.3 core context with the GL table
// loaded (OffscreenContext or WindowContext). All buffers are made once and grown only when a
// skeleton gets bigger; shaders compile once, in the constructor.
#include <array>
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "keyscope/render/camera.hpp"

namespace keyscope::render {

struct SkeletonDraw {
  std::span<const glm::vec3> joints;       // world positions, in the clip's units
  std::span<const int> parents;            // parent of each joint, -1 for a root (same size)
  // The colour (sRGB, 0..1) of the bone that ends at each joint, indexed like joints; a root's
  // entry is unused. Empty: every bone gets bone_color. The reconstruction colours by error.
  std::span<const glm::vec3> bone_colors;
  glm::vec3 bone_color{0.78f, 0.80f, 0.84f};
  glm::vec3 joint_color{0.30f, 0.45f, 0.72f};
  // Joint spheres take the colour of the bone ending there instead of joint_color
  // (the reconstruction's error colouring reads better that way).
  bool joints_follow_bone_colors = false;
  glm::vec3 offset{0.0f};  // added to every joint, in the clip's units (side by side)
  float opacity = 1.0f;    // below 1: a see-through ghost drawn over the opaque ones (overlay)
  float thickness = 1.0f;  // scales bone and joint radii
  bool cast_shadow = true;
};

struct SceneOptions {
  float metres_per_unit = 1.0f;  // the clip's scale (the units guess), e.g. 0.0254 for inches
  float ground_height = 0.0f;    // metres, in the scaled world
  bool grid = true;
  bool shadows = true;
  float grid_cell = 0.5f;        // metres between minor lines; every 2nd line is major
  glm::vec3 sky_zenith{0.13f, 0.145f, 0.17f};  // background, straight up (sRGB)
  glm::vec3 sky_horizon{0.32f, 0.34f, 0.38f};  // background at eye level; the ground fades into it
  glm::vec3 ground_color{0.225f, 0.235f, 0.255f};
};

// Where to draw in the current draw framebuffer, in GL pixels (origin at the bottom left).
struct Viewport {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  float aspect() const { return height > 0 ? static_cast<float>(width) / static_cast<float>(height) : 1.0f; }
};

// Bounds of a skeleton in metres (offset and scale applied): what OrbitCamera::frame takes.
Bounds skeleton_bounds(const SkeletonDraw& skeleton, float metres_per_unit);

// The offset (in the clip's units) that puts a second skeleton beside one with these bounds
// (metres), along +X with a gap: side-by-side view of the original and the reconstruction.
glm::vec3 side_by_side_offset(const Bounds& first, float metres_per_unit);

// A colour for a normalised error in [0, 1]: green (none) through yellow to red (1 and up).
glm::vec3 error_color(float normalised_error);

struct RendererOptions {
  // Multisampling of the viewport (1: none). Each sample count above 1 draws into a buffer of
  // the renderer's own and resolves it: under llvmpipe that about doubles the frame's cost.
  int samples = 1;
  int shadow_map_size = 128;  // the soft shadow's mask (texels per side); it is blurred anyway
};

class SkeletonRenderer {
 public:
  // Compiles the shaders of shader_dir (see find_shader_dir) and makes the meshes. Throws
  // std::runtime_error with the file and GL's log when a shader does not compile.
  explicit SkeletonRenderer(const std::filesystem::path& shader_dir, const RendererOptions& options = {});
  SkeletonRenderer();  // find_shader_dir()
  ~SkeletonRenderer();
  SkeletonRenderer(const SkeletonRenderer&) = delete;
  SkeletonRenderer& operator=(const SkeletonRenderer&) = delete;

  // Draws the scene into the viewport of the currently bound draw framebuffer (its pixels
  // outside the viewport stay). With samples == 1 it draws there directly and needs that
  // framebuffer to have a depth buffer (WindowContext's and OffscreenContext's have one); the
  // depth inside the viewport is cleared. Leaves GL state as ImGui's backend expects: no depth test,
  // blending off, the previous framebuffer and viewport bound again.
  void render(const Viewport& viewport, const OrbitCamera& camera, const SceneOptions& scene,
              std::span<const SkeletonDraw> skeletons);

  // Draws the same into a texture of the renderer's own (width x height) and returns its GL
  // name, e.g. for ImGui::Image((ImTextureID)(intptr_t)id, size, {0, 1}, {1, 0}).
  unsigned render_to_texture(int width, int height, const OrbitCamera& camera, const SceneOptions& scene,
                             std::span<const SkeletonDraw> skeletons);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

namespace detail {
// The bones' instanced mesh, exposed for its tests (the joints are sphere impostors, drawn by
// shaders/joint.*: two triangles each). Vertex format of skeleton.vert: (cos azimuth,
// sin azimuth, latitude in [-1, 1], cap: 0 start sphere, 1 end sphere); the vertex shader puts
// a vertex at unit_position() on its cap's sphere, the latitude remapped to where the tapered
// cone touches that sphere.
struct InstanceMesh {
  std::vector<glm::vec4> vertices;
  std::vector<unsigned short> indices;  // triangles, counter-clockwise seen from outside
};
// A bone: the open side of the tapered cone between its two end spheres, `segments` sides.
// Its ends lie inside the joint spheres (at least 1.3 times the bone's radius there), which
// close it.
InstanceMesh bone_tube_mesh(int segments);
// The renderer's two levels of detail: 14 sides (28 triangles) for bones of 5 px radius or
// more on screen, 8 (16 triangles) for thinner ones.
inline constexpr int kFineTubeSegments = 14;
inline constexpr int kCoarseTubeSegments = 8;
// Where skeleton.vert puts a vertex on a unit sphere (cap and taper aside).
glm::vec3 unit_position(const glm::vec4& vertex);

// A convex polygon in normalised device coordinates, counter-clockwise: the part of the
// viewport square the sky or the ground pass draws (a triangle fan of `count` corners).
struct ScreenPolygon {
  std::array<glm::vec2, 5> corners{};
  int count = 0;  // 0 (nothing to draw) or 3..5
  float area() const;
};
// The viewport square [-1, 1]^2 where an affine function of the screen is <= 0, given by its
// values at the corners (-1, -1), (1, -1), (1, 1), (-1, 1).
ScreenPolygon clip_square(const std::array<float, 4>& values_at_corners);
// The sky and the ground each draw only their own part of the viewport (under llvmpipe every
// pixel a pass covers costs, and the two passes used to overlap over the whole ground). The
// line between them is the image of the ground points at view depth `split_depth` along
// `forward`: below it the pixel's ray meets the ground nearer than that, above it the ray
// meets the ground farther (where it has faded into the horizon colour, as the sky is there)
// or not at all. The sky reaches `sky_overlap_ndc` below the line so that no pixel on it is
// left to neither pass by rounding (both give the horizon colour there). Eye at or below the
// ground: sky only.
struct SkyGroundSplit {
  ScreenPolygon sky;
  ScreenPolygon ground;
};
// The pixels (x0, y0, x1, y1: from, to exclusive; origin at the viewport's bottom left) that a
// world box can cover in a width x height viewport, grown by `margin` pixels and clipped to
// the viewport: where the skeletons can draw, so where their depth needs clearing. The whole
// viewport when the box reaches behind the eye (or is not finite); empty (x0 >= x1) when it
// is empty.
glm::ivec4 screen_rect_of_box(const glm::mat4& view_proj, const Bounds& box, int width, int height, int margin);
SkyGroundSplit split_sky_ground(const glm::mat4& inverse_view_proj, const glm::vec3& eye, const glm::vec3& forward,
                                float ground_height, float split_depth, float sky_overlap_ndc);
}  // namespace detail

}  // namespace keyscope::render
