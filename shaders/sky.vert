#version 330 core
// The background: a full-viewport quad (4-vertex strip from gl_VertexID). Each corner gets the
// gradient position of its view ray's elevation, unclamped, so the linear interpolation across
// the screen crosses 0 near the horizon line; the fragment shader only clamps and mixes. Cheap
// on purpose: under a software renderer a per-pixel background costs milliseconds.
uniform mat4 u_inverse_view_proj;
uniform vec3 u_eye;
out float v_gradient;  // 0 at the horizon, 1 from 0.55 up (elevation as sin)

void main() {
  vec2 ndc = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  vec4 far_point = u_inverse_view_proj * vec4(ndc, 1.0, 1.0);
  vec3 ray = normalize(far_point.xyz / far_point.w - u_eye);
  v_gradient = ray.y / 0.55;
  gl_Position = vec4(ndc, 1.0, 1.0);  // depth 1: the renderer's depth clear (depth test ALWAYS)
}
