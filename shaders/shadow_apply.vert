#version 330 core
// The shadow mask laid on the ground over one of its footprints (u_area: xz from, xz to; a
// 4-vertex strip from gl_VertexID): one quad per figure, so the ground between two figures
// side by side is not blended over for nothing.
uniform mat4 u_view_proj;
uniform vec4 u_mask_rect;     // xz of the mask's corner, 1 / its side in metres
uniform vec4 u_area;          // the footprint drawn: xz min, xz max (metres)
uniform float u_ground_height;
out vec2 v_uv;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  vec2 xz = mix(u_area.xy, u_area.zw, corner);
  v_uv = (xz - u_mask_rect.xy) * u_mask_rect.zw;
  gl_Position = u_view_proj * vec4(xz.x, u_ground_height, xz.y, 1.0);
}
