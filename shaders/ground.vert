#version 330 core
// The ground over its part of the viewport (a triangle fan of u_corners, NDC, all below the
// horizon; see detail::split_sky_ground): each corner's view ray meets the ground plane there,
// and what ground.frag needs of that world point (affine in it, so exact at every pixel once
// perspective-correctly interpolated) goes out. Drawn without depth test or write (the
// skeletons are drawn over the ground); z = w keeps every corner inside the far plane.
uniform vec2 u_corners[5];
uniform mat4 u_inverse_view_proj;
uniform mat4 u_view_proj;
uniform vec3 u_eye;
uniform float u_ground_height;
uniform float u_inverse_cell;  // 1 / metres between minor lines
uniform float u_fade_scale;    // per horizontal metre from the eye
out vec4 v_ground;             // grid coordinates, scaled offset from the eye (ground.frag)

void main() {
  vec4 far_point = u_inverse_view_proj * vec4(u_corners[gl_VertexID], 1.0, 1.0);
  vec3 ray = far_point.xyz / far_point.w - u_eye;
  vec3 world = u_eye + ray * ((u_ground_height - u_eye.y) / min(ray.y, -1e-9));
  v_ground = vec4(world.xz * u_inverse_cell, (world.xz - u_eye.xz) * u_fade_scale);
  vec4 clip = u_view_proj * vec4(world, 1.0);
  gl_Position = vec4(clip.xy, clip.w, clip.w);
}
