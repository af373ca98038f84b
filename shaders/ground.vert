#version 330 core
// The ground over its part of the viewport (a triangle fan of u_corners, NDC, all below the
// horizon; see detail::split_sky_ground): each corner's view ray meets the ground plane there,
// and the world point, perspective-correctly interpolated, is exact at every pixel. Depth 1:
// with the sky's, the renderer's depth clear (the skeletons are drawn over the ground).
uniform vec2 u_corners[5];
uniform mat4 u_inverse_view_proj;
uniform mat4 u_view_proj;
uniform vec3 u_eye;
uniform float u_ground_height;
out vec3 v_world;

void main() {
  vec4 far_point = u_inverse_view_proj * vec4(u_corners[gl_VertexID], 1.0, 1.0);
  vec3 ray = far_point.xyz / far_point.w - u_eye;
  v_world = u_eye + ray * ((u_ground_height - u_eye.y) / min(ray.y, -1e-9));
  vec4 clip = u_view_proj * vec4(v_world, 1.0);
  gl_Position = vec4(clip.xy, clip.w, clip.w);
}
