#version 330 core
// The shadow mask laid on the ground over its square (u_mask_rect), from gl_VertexID.
uniform mat4 u_view_proj;
uniform vec4 u_mask_rect;     // xz of the mask's corner, 1 / its side in metres
uniform float u_ground_height;
out vec2 v_uv;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  v_uv = corner;
  vec2 xz = u_mask_rect.xy + corner / u_mask_rect.zw;
  gl_Position = u_view_proj * vec4(xz.x, u_ground_height, xz.y, 1.0);
}
