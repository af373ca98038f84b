// The GL side of the 3-D viewport (skeleton_renderer.hpp): the renderer's buffers, programs and
// framebuffers, the shadow mask, and the frame's passes (sky, ground, shadow, bones and joints).
// What the passes draw is built without GL in skeleton_instances.cpp.
#include "keyscope/render/skeleton_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "keyscope/render/gl.hpp"
#include "keyscope/render/shaders.hpp"
#include "shader_program.hpp"
#include "skeleton_instances.hpp"

namespace keyscope::render {

namespace {

using detail::Instance;

// Shadows fall along this direction (towards the light), fixed in the world.
const glm::vec3 kShadowLight = glm::normalize(glm::vec3(0.22f, 1.0f, 0.14f));

void set_instance_attributes(GLuint buffer, std::size_t first_instance, bool with_mesh_vertex) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  const std::size_t base = first_instance * sizeof(Instance);
  for (GLuint i = 0; i < 3; ++i) {
    const GLuint location = 1 + i;
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, 4, GL_FLOAT, GL_FALSE, sizeof(Instance),
                          reinterpret_cast<const void*>(base + i * sizeof(glm::vec4)));
    glVertexAttribDivisor(location, 1);
  }
  (void)with_mesh_vertex;
}

// Grows (never shrinks) a GL buffer to hold `bytes`, then uploads them.
void upload(GLuint buffer, std::size_t& capacity, const void* data, std::size_t bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  if (bytes > capacity) {
    capacity = std::max(bytes, capacity * 2);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity), nullptr, GL_DYNAMIC_DRAW);
  }
  if (bytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
}

}  // namespace

struct SkeletonRenderer::Impl {
  RendererOptions options;
  detail::ShaderProgram sky;
  detail::ShaderProgram ground;
  detail::ShaderProgram skeleton;
  detail::ShaderProgram joint;         // the joints' sphere impostors
  detail::ShaderProgram shadow;        // bones into the shadow mask
  detail::ShaderProgram shadow_apply;  // the mask onto the ground

  GLuint empty_vao = 0;  // core profile draws need a VAO even without attributes
  GLuint mesh_vao = 0;
  GLuint mesh_vertices = 0;
  GLuint mesh_indices = 0;
  // One vertex and index buffer holding the fine and the coarse bone tube (indices absolute).
  struct Piece {
    GLsizei index_count = 0;
    std::size_t index_offset = 0;  // bytes
  };
  Piece fine_tube, coarse_tube;
  GLuint joint_vao = 0;  // the joints' impostors: instance attributes only
  GLuint instance_buffer = 0;
  std::size_t instance_capacity = 0;
  GLuint shadow_vao = 0;
  GLuint shadow_buffer = 0;
  std::size_t shadow_capacity = 0;
  GLuint shadow_fbo = 0;
  GLuint shadow_texture = 0;

  // With multisampling the viewport is drawn into msaa_fbo and resolved into the target;
  // without, straight into the target (no extra full-screen copy). render_to_texture's target
  // is color_fbo (color_texture + color_depth).
  int msaa_width = 0;
  int msaa_height = 0;
  GLuint msaa_fbo = 0;
  GLuint msaa_color = 0;
  GLuint msaa_depth = 0;
  int texture_width = 0;
  int texture_height = 0;
  GLuint color_fbo = 0;
  GLuint color_texture = 0;
  GLuint color_depth = 0;

  // Reused every frame: no allocation once the skeletons have been seen. In the instance buffer
  // in the order opaque bones, opaque joints, ghost bones, ghost joints (`all`).
  detail::SkeletonInstances instances;
  std::vector<glm::vec4> shadow_areas;   // footprints on the ground (xz min, xz max) shadow_apply covers
  std::vector<Instance> all;

  Impl(const std::filesystem::path& dir, const RendererOptions& opts);
  ~Impl();
  void ensure_msaa(int width, int height);
  void ensure_texture(int width, int height);
  void draw(GLuint target, const Viewport& viewport, const OrbitCamera& camera, const SceneOptions& scene,
            std::span<const SkeletonDraw> skeletons);
  void draw_shadow_mask(const SceneOptions& scene, glm::vec4& rect);
  void draw_instances(std::size_t first, GLsizei index_count, std::size_t index_offset, std::size_t count);
  void draw_group(std::size_t first, const detail::InstanceGroup& group);
};

SkeletonRenderer::Impl::Impl(const std::filesystem::path& dir, const RendererOptions& opts) : options(opts) {
  if (!gl_loaded()) throw std::runtime_error("SkeletonRenderer: no GL context (load_gl first)");
  options.samples = std::clamp(options.samples, 1, 16);
  options.shadow_map_size = std::clamp(options.shadow_map_size, 64, 4096);
  sky = detail::ShaderProgram(dir / "sky.vert", dir / "sky.frag");
  ground = detail::ShaderProgram(dir / "ground.vert", dir / "ground.frag");
  shadow_apply = detail::ShaderProgram(dir / "shadow_apply.vert", dir / "shadow_apply.frag");
  skeleton = detail::ShaderProgram(dir / "skeleton.vert", dir / "skeleton.frag");
  joint = detail::ShaderProgram(dir / "joint.vert", dir / "joint.frag");
  shadow = detail::ShaderProgram(dir / "shadow.vert", dir / "shadow.frag");

  glGenVertexArrays(1, &empty_vao);

  detail::InstanceMesh mesh;
  const auto append = [&mesh](const detail::InstanceMesh& part, Piece& piece) {
    piece.index_count = static_cast<GLsizei>(part.indices.size());
    piece.index_offset = mesh.indices.size() * sizeof(unsigned short);
    const auto base = static_cast<unsigned short>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), part.vertices.begin(), part.vertices.end());
    for (const unsigned short index : part.indices) mesh.indices.push_back(static_cast<unsigned short>(base + index));
  };
  append(detail::bone_tube_mesh(detail::kFineTubeSegments), fine_tube);
  append(detail::bone_tube_mesh(detail::kCoarseTubeSegments), coarse_tube);
  glGenVertexArrays(1, &mesh_vao);
  glBindVertexArray(mesh_vao);
  glGenBuffers(1, &mesh_vertices);
  glBindBuffer(GL_ARRAY_BUFFER, mesh_vertices);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(glm::vec4)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
  glGenBuffers(1, &mesh_indices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(unsigned short)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &instance_buffer);
  instance_capacity = 256 * sizeof(Instance);
  glBindBuffer(GL_ARRAY_BUFFER, instance_buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instance_capacity), nullptr, GL_DYNAMIC_DRAW);
  set_instance_attributes(instance_buffer, 0, true);

  glGenVertexArrays(1, &shadow_vao);
  glBindVertexArray(shadow_vao);
  glGenBuffers(1, &shadow_buffer);
  shadow_capacity = 256 * sizeof(Instance);
  glBindBuffer(GL_ARRAY_BUFFER, shadow_buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(shadow_capacity), nullptr, GL_DYNAMIC_DRAW);
  set_instance_attributes(shadow_buffer, 0, false);
  glGenVertexArrays(1, &joint_vao);
  glBindVertexArray(joint_vao);
  set_instance_attributes(instance_buffer, 0, false);
  glBindVertexArray(0);

  glGenTextures(1, &shadow_texture);
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, options.shadow_map_size, options.shadow_map_size, 0, GL_RED,
               GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  // Outside the mask: the border colour, GL's default (0, 0, 0, 0) = no shadow.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  glGenFramebuffers(1, &shadow_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, shadow_texture, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("SkeletonRenderer: the shadow mask framebuffer is incomplete");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
}

SkeletonRenderer::Impl::~Impl() {
  const GLuint vaos[] = {empty_vao, mesh_vao, shadow_vao, joint_vao};
  glDeleteVertexArrays(4, vaos);
  const GLuint buffers[] = {mesh_vertices, mesh_indices, instance_buffer, shadow_buffer};
  glDeleteBuffers(4, buffers);
  const GLuint framebuffers[] = {shadow_fbo, msaa_fbo, color_fbo};
  glDeleteFramebuffers(3, framebuffers);
  const GLuint textures[] = {shadow_texture, color_texture};
  glDeleteTextures(2, textures);
  const GLuint renderbuffers[] = {msaa_color, msaa_depth, color_depth};
  glDeleteRenderbuffers(3, renderbuffers);
}

void SkeletonRenderer::Impl::ensure_msaa(int width, int height) {
  if (width == msaa_width && height == msaa_height && msaa_fbo != 0) return;
  msaa_width = width;
  msaa_height = height;
  if (msaa_fbo == 0) {
    glGenFramebuffers(1, &msaa_fbo);
    glGenRenderbuffers(1, &msaa_color);
    glGenRenderbuffers(1, &msaa_depth);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, options.samples, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, options.samples, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("SkeletonRenderer: the multisampled framebuffer is incomplete (" +
                             std::to_string(options.samples) + " samples)");
  }
}

void SkeletonRenderer::Impl::ensure_texture(int width, int height) {
  if (width == texture_width && height == texture_height && color_fbo != 0) return;
  texture_width = width;
  texture_height = height;
  if (color_fbo == 0) {
    glGenFramebuffers(1, &color_fbo);
    glGenTextures(1, &color_texture);
    glGenRenderbuffers(1, &color_depth);
  }
  glBindTexture(GL_TEXTURE_2D, color_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, color_depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, color_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_texture, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, color_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("SkeletonRenderer: the texture framebuffer is incomplete");
  }
}

void SkeletonRenderer::Impl::draw_instances(std::size_t first, GLsizei index_count, std::size_t index_offset,
                                            std::size_t count) {
  if (count == 0) return;
  set_instance_attributes(instance_buffer, first, true);
  glDrawElementsInstanced(GL_TRIANGLES, index_count, GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(index_offset),
                          static_cast<GLsizei>(count));
}

// Joints with joint's impostors, then bones with skeleton's program and the tube meshes; both
// programs' uniforms are set for the frame. Joints first: they write their depth from the
// fragment shader, so nothing drawn before them is hidden early; the bones can be, and their
// ends inside the joint spheres are rejected by the early depth test instead of shaded.
void SkeletonRenderer::Impl::draw_group(std::size_t first, const detail::InstanceGroup& group) {
  if (!group.joints.empty()) {
    joint.use();
    glBindVertexArray(joint_vao);
    set_instance_attributes(instance_buffer, first + group.bones.size(), false);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(group.joints.size()));
  }
  if (!group.bones.empty()) {
    skeleton.use();
    glBindVertexArray(mesh_vao);
    draw_instances(first, fine_tube.index_count, fine_tube.index_offset, group.fine_bones);
    draw_instances(first + group.fine_bones, coarse_tube.index_count, coarse_tube.index_offset,
                   group.bones.size() - group.fine_bones);
  }
}

void SkeletonRenderer::Impl::draw_shadow_mask(const SceneOptions& scene, glm::vec4& rect) {
  // Each skeleton's footprint: the union of its bones' quads in the mask (shadow.vert: the
  // projected bone, reaching radius + softness further, past which shadow.frag's amount is 0),
  // and a texel more for the filtering. The mask covers them all.
  shadow_areas.clear();
  Bounds all_footprints;
  std::size_t begin = 0;
  const std::vector<Instance>& casters = instances.casters;
  for (const std::size_t end : instances.caster_ends) {
    Bounds footprint;
    for (std::size_t i = begin; i < end; ++i) {
      const Instance& bone = casters[i];
      const float start_height = std::max(bone.start.y - scene.ground_height, 0.0f);
      const float end_height = std::max(bone.end.y - scene.ground_height, 0.0f);
      const float reach = std::max(bone.start.w, bone.end.w) + 0.02f + 0.22f * std::max(start_height, end_height) + 0.03f;
      for (const auto& [point, height] : {std::pair{bone.start, start_height}, std::pair{bone.end, end_height}}) {
        const glm::vec2 on_ground =
            glm::vec2(point.x, point.z) - glm::vec2(kShadowLight.x, kShadowLight.z) * (height / kShadowLight.y);
        footprint.add(glm::vec3(on_ground.x - reach, 0.0f, on_ground.y - reach));
        footprint.add(glm::vec3(on_ground.x + reach, 0.0f, on_ground.y + reach));
      }
    }
    begin = end;
    glm::vec4 area(footprint.min.x, footprint.min.z, footprint.max.x, footprint.max.z);
    all_footprints.add(glm::vec3(area.x, 0.0f, area.y));
    all_footprints.add(glm::vec3(area.z, 0.0f, area.w));
    // Overlapping footprints (an overlay) become one: the mask must be blended once per pixel.
    for (bool merged = true; merged;) {
      merged = false;
      for (auto it = shadow_areas.begin(); it != shadow_areas.end(); ++it) {
        if (it->x <= area.z && area.x <= it->z && it->y <= area.w && area.y <= it->w) {
          area = glm::vec4(glm::min(glm::vec2(area.x, area.y), glm::vec2(it->x, it->y)),
                           glm::max(glm::vec2(area.z, area.w), glm::vec2(it->z, it->w)));
          shadow_areas.erase(it);
          merged = true;
          break;
        }
      }
    }
    shadow_areas.push_back(area);
  }
  // Square texels over the footprints' rectangle, its longer side across the whole mask: two
  // figures side by side are wide and shallow, and drawing only the part of the mask they need
  // (a viewport of mask_width x mask_height texels) keeps the mask pass's cost down. The rest
  // of the mask is cleared, so filtering across the part's edge meets no shadow, as past the
  // texture's border.
  const int mask_size = options.shadow_map_size;
  const glm::vec3 size = all_footprints.size();
  const float texel = std::max({size.x, size.z, 1e-3f}) / static_cast<float>(mask_size);
  const int mask_width = std::clamp(static_cast<int>(std::ceil(size.x / texel)), 1, mask_size);
  const int mask_height = std::clamp(static_cast<int>(std::ceil(size.z / texel)), 1, mask_size);
  // shadow.vert maps the drawn part to its viewport; shadow_apply samples it within the texture.
  const glm::vec4 drawn(all_footprints.min.x, all_footprints.min.z, 1.0f / (texel * static_cast<float>(mask_width)),
                        1.0f / (texel * static_cast<float>(mask_height)));
  rect = glm::vec4(drawn.x, drawn.y, 1.0f / (texel * static_cast<float>(mask_size)),
                   1.0f / (texel * static_cast<float>(mask_size)));

  upload(shadow_buffer, shadow_capacity, casters.data(), casters.size() * sizeof(Instance));
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glViewport(0, 0, mask_width, mask_height);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_MAX);
  glBlendFunc(GL_ONE, GL_ONE);
  shadow.use();
  glUniform3fv(shadow.uniform("u_light"), 1, glm::value_ptr(kShadowLight));
  glUniform1f(shadow.uniform("u_ground_height"), scene.ground_height);
  glUniform4fv(shadow.uniform("u_mask_rect"), 1, glm::value_ptr(drawn));
  glBindVertexArray(shadow_vao);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(casters.size()));
  glBlendEquation(GL_FUNC_ADD);
  glDisable(GL_BLEND);
}

void SkeletonRenderer::Impl::draw(GLuint target, const Viewport& viewport, const OrbitCamera& camera,
                                  const SceneOptions& scene, std::span<const SkeletonDraw> skeletons) {
  const int width = viewport.width;
  const int height = viewport.height;
  instances.clear();
  const float metres_per_unit = scene.metres_per_unit > 0.0f ? scene.metres_per_unit : 1.0f;
  for (const SkeletonDraw& draw : skeletons) instances.add_skeleton(draw, metres_per_unit);

  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const glm::mat4 projection = camera.projection(aspect);
  const glm::mat4 view = camera.view();
  const glm::mat4 view_proj = projection * view;
  const glm::vec3 eye = camera.eye();
  // A radius r at depth d covers r * projection[1][1] * height / 2 / d pixels.
  instances.split_by_size(view, projection[1][1] * 0.5f * static_cast<float>(height));
  all.clear();
  for (const detail::InstanceGroup* group : {&instances.opaque, &instances.ghosts}) {
    all.insert(all.end(), group->bones.begin(), group->bones.end());
    all.insert(all.end(), group->joints.begin(), group->joints.end());
  }

  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

  glm::vec4 shadow_rect(0.0f);
  const bool shadows = scene.shadows && !instances.caster_ends.empty();
  if (shadows) draw_shadow_mask(scene, shadow_rect);

  upload(instance_buffer, instance_capacity, all.data(), all.size() * sizeof(Instance));

  // Where to draw: the target's viewport itself, or the multisampled buffer's origin.
  const bool multisampled = options.samples > 1;
  if (multisampled) ensure_msaa(width, height);
  const int x = multisampled ? 0 : viewport.x;
  const int y = multisampled ? 0 : viewport.y;
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled ? msaa_fbo : target);
  glViewport(x, y, width, height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, width, height);


  // Background, ground with grid, shadow: no depth test (the skeletons are drawn over them).
  // The sky and the ground each cover only their own part of the viewport (split_sky_ground),
  // so every pixel is shaded once; past split_depth the ground has faded into the horizon
  // colour, which the sky shows there.
  const float fade_start = std::max(5.0f, camera.distance * 1.6f);
  const float fade_end = std::max(14.0f, camera.distance * 4.5f);
  const float eye_height = eye.y - scene.ground_height;
  const float split_depth = 1.01f * std::sqrt(fade_end * fade_end + eye_height * eye_height) + 0.01f;
  const glm::mat4 inverse_view_proj = glm::inverse(view_proj);
  const glm::vec3 forward = glm::normalize(camera.target - eye);
  const float two_pixels = 4.0f / static_cast<float>(std::max(1, std::min(width, height)));
  const detail::SkyGroundSplit split =
      detail::split_sky_ground(inverse_view_proj, eye, forward, scene.ground_height, split_depth, two_pixels);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(empty_vao);
  if (split.sky.count > 0) {
    sky.use();
    glUniform2fv(sky.uniform("u_corners"), split.sky.count, glm::value_ptr(split.sky.corners[0]));
    glUniformMatrix4fv(sky.uniform("u_inverse_view_proj"), 1, GL_FALSE, glm::value_ptr(inverse_view_proj));
    glUniform3fv(sky.uniform("u_eye"), 1, glm::value_ptr(eye));
    glUniform3fv(sky.uniform("u_zenith"), 1, glm::value_ptr(scene.sky_zenith));
    glUniform3fv(sky.uniform("u_horizon"), 1, glm::value_ptr(scene.sky_horizon));
    glDrawArrays(GL_TRIANGLE_FAN, 0, split.sky.count);
  }
  if (split.ground.count > 0) {
    ground.use();
    glUniform2fv(ground.uniform("u_corners"), split.ground.count, glm::value_ptr(split.ground.corners[0]));
    glUniformMatrix4fv(ground.uniform("u_inverse_view_proj"), 1, GL_FALSE, glm::value_ptr(inverse_view_proj));
    glUniformMatrix4fv(ground.uniform("u_view_proj"), 1, GL_FALSE, glm::value_ptr(view_proj));
    glUniform1f(ground.uniform("u_ground_height"), scene.ground_height);
    glUniform3fv(ground.uniform("u_eye"), 1, glm::value_ptr(eye));
    glUniform3fv(ground.uniform("u_ground_color"), 1, glm::value_ptr(scene.ground_color));
    glUniform3fv(ground.uniform("u_horizon"), 1, glm::value_ptr(scene.sky_horizon));
    glUniform1f(ground.uniform("u_inverse_cell"), 1.0f / (scene.grid_cell > 0.0f ? scene.grid_cell : 0.5f));
    // The lines' tints and the axes' strength (ground.frag), all 0 without the grid.
    const float grid = scene.grid ? 1.0f : 0.0f;
    const glm::vec3 minor_tint = grid * (scene.ground_color * 0.25f + 0.02f);
    const glm::vec3 major_tint = grid * (scene.ground_color * 0.45f + 0.04f);
    glUniform3fv(ground.uniform("u_minor_tint"), 1, glm::value_ptr(minor_tint));
    glUniform3fv(ground.uniform("u_major_tint"), 1, glm::value_ptr(major_tint));
    glUniform1f(ground.uniform("u_axis_strength"), 0.6f * grid);
    // fade = horizontal metres from the eye * scale + bias, 0 at fade_start, 1 at fade_end.
    glUniform1f(ground.uniform("u_fade_scale"), 1.0f / (fade_end - fade_start));
    glUniform1f(ground.uniform("u_fade_bias"), -fade_start / (fade_end - fade_start));
    glDrawArrays(GL_TRIANGLE_FAN, 0, split.ground.count);
  }

  // The shadow over its footprint on the ground.
  if (shadows && split.ground.count > 0) {
    shadow_apply.use();
    glUniformMatrix4fv(shadow_apply.uniform("u_view_proj"), 1, GL_FALSE, glm::value_ptr(view_proj));
    glUniform4fv(shadow_apply.uniform("u_mask_rect"), 1, glm::value_ptr(shadow_rect));
    glUniform1f(shadow_apply.uniform("u_ground_height"), scene.ground_height);
    glUniform1i(shadow_apply.uniform("u_shadow_mask"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, shadow_texture);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    const GLint area_location = shadow_apply.uniform("u_area");
    for (const glm::vec4& area : shadow_areas) {
      glUniform4fv(area_location, 1, glm::value_ptr(area));
      glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    glDisable(GL_BLEND);
    glBindTexture(GL_TEXTURE_2D, 0);
  }

  // Bones and joints, lit by lights that follow the camera. Their depth is cleared only where
  // they can draw (the screen rectangle of each figure's bounds: two side by side leave the
  // ground between and above them alone): under llvmpipe a depth buffer written over the
  // whole viewport costs about as much as shading it.
  if (!all.empty()) {
    glDepthMask(GL_TRUE);
    glClearDepth(1.0);
    for (const Bounds& bounds : instances.figure_bounds) {
      const glm::ivec4 rect = detail::screen_rect_of_box(view_proj, bounds, width, height, 2);
      if (rect.x >= rect.z || rect.y >= rect.w) continue;
      glScissor(x + rect.x, y + rect.y, rect.z - rect.x, rect.w - rect.y);
      glClear(GL_DEPTH_BUFFER_BIT);
    }
    glScissor(x, y, width, height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    const glm::vec3 key = glm::normalize(-0.55f * right + glm::vec3(0.0f, 0.95f, 0.0f) - 0.65f * forward);
    const glm::vec3 fill = glm::normalize(0.85f * right + glm::vec3(0.0f, 0.15f, 0.0f) - 0.35f * forward);
    for (detail::ShaderProgram* program : {&skeleton, &joint}) {
      program->use();
      glUniformMatrix4fv(program->uniform("u_view_proj"), 1, GL_FALSE, glm::value_ptr(view_proj));
      glUniform3fv(program->uniform("u_eye"), 1, glm::value_ptr(eye));
      glUniform3fv(program->uniform("u_key_direction"), 1, glm::value_ptr(key));
      glUniform3fv(program->uniform("u_fill_direction"), 1, glm::value_ptr(fill));
      glUniform1f(program->uniform("u_ground_height"), scene.ground_height);
    }
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    const detail::InstanceGroup& opaque = instances.opaque;
    const detail::InstanceGroup& ghosts = instances.ghosts;
    draw_group(0, opaque);
    if (!ghosts.empty()) {
      // See-through ghosts: a depth-only pass first, so each ghost shows its nearest surface
      // once instead of its overlapping bones adding up.
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      draw_group(opaque.size(), ghosts);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glDepthFunc(GL_LEQUAL);
      glDepthMask(GL_FALSE);
      glEnable(GL_BLEND);
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      draw_group(opaque.size(), ghosts);
      glDisable(GL_BLEND);
      glDepthMask(GL_TRUE);
      glDepthFunc(GL_LESS);
    }
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
  }
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
  glUseProgram(0);

  if (multisampled) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    glBlitFramebuffer(0, 0, width, height, viewport.x, viewport.y, viewport.x + width, viewport.y + height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
}

SkeletonRenderer::SkeletonRenderer(const std::filesystem::path& shader_dir, const RendererOptions& options)
    : impl_(std::make_unique<Impl>(shader_dir, options)) {}

SkeletonRenderer::SkeletonRenderer() : SkeletonRenderer(find_shader_dir()) {}

SkeletonRenderer::~SkeletonRenderer() = default;

namespace {
// The GL state the renderer changes and gives back.
struct SavedState {
  GLint draw_framebuffer = 0;
  GLint read_framebuffer = 0;
  GLint viewport[4] = {0, 0, 0, 0};
  GLint scissor_box[4] = {0, 0, 0, 0};
  GLboolean scissor = GL_FALSE;
  GLboolean blend = GL_FALSE;
  GLboolean depth = GL_FALSE;
  GLboolean cull = GL_FALSE;
  GLint program = 0;

  SavedState() {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_framebuffer);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_framebuffer);
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_SCISSOR_BOX, scissor_box);
    scissor = glIsEnabled(GL_SCISSOR_TEST);
    blend = glIsEnabled(GL_BLEND);
    depth = glIsEnabled(GL_DEPTH_TEST);
    cull = glIsEnabled(GL_CULL_FACE);
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  }
  void restore() const {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_framebuffer));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_framebuffer));
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    glScissor(scissor_box[0], scissor_box[1], scissor_box[2], scissor_box[3]);
    const auto set = [](GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); };
    set(GL_SCISSOR_TEST, scissor);
    set(GL_BLEND, blend);
    set(GL_DEPTH_TEST, depth);
    set(GL_CULL_FACE, cull);
    glUseProgram(static_cast<GLuint>(program));
  }
};
}  // namespace

void SkeletonRenderer::render(const Viewport& viewport, const OrbitCamera& camera, const SceneOptions& scene,
                              std::span<const SkeletonDraw> skeletons) {
  if (viewport.width <= 0 || viewport.height <= 0) return;
  const SavedState saved;
  impl_->draw(static_cast<GLuint>(saved.draw_framebuffer), viewport, camera, scene, skeletons);
  saved.restore();
}

unsigned SkeletonRenderer::render_to_texture(int width, int height, const OrbitCamera& camera,
                                             const SceneOptions& scene, std::span<const SkeletonDraw> skeletons) {
  if (width <= 0 || height <= 0) return impl_->color_texture;
  const SavedState saved;
  impl_->ensure_texture(width, height);
  impl_->draw(impl_->color_fbo, Viewport{0, 0, width, height}, camera, scene, skeletons);
  saved.restore();
  return impl_->color_texture;
}

}  // namespace keyscope::render
