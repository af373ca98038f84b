#version 330 core
// The background over the sky's part of the viewport (a triangle fan of u_corners, NDC; see
// detail::split_sky_ground: the ground pass draws the rest). Each corner gets the gradient
// position of its view ray's elevation, unclamped, so the linear interpolation across the
// screen crosses 0 near the horizon line; the fragment shader only clamps and mixes. Cheap on
// purpose: under a software renderer a per-pixel background costs milliseconds.
uniform vec2 u_corners[5];
uniform mat4 u_inverse_view_proj;
uniform vec3 u_eye;
out float v_gradient;  // 0 at the horizon, 1 from 0.55 up (elevation as sin)

void main() {
  vec2 ndc = u_corners[gl_VertexID];
  vec4 far_point = u_inverse_view_proj * vec4(ndc, 1.0, 1.0);
  vec3 ray = normalize(far_point.xyz / far_point.w - u_eye);
  v_gradient = ray.y / 0.55;
  gl_Position = vec4(ndc, 1.0, 1.0);  // drawn without depth test or write
}
