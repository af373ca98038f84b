#version 330 core
// Background by view direction: the horizon colour at eye level (where the ground fades into
// it, so there is no seam), darkening towards the zenith, as in a photo studio.
in vec2 v_ndc;
uniform mat4 u_inverse_view_proj;
uniform vec3 u_eye;
uniform vec3 u_zenith;   // sRGB
uniform vec3 u_horizon;  // sRGB
out vec4 frag_color;

void main() {
  vec4 far_point = u_inverse_view_proj * vec4(v_ndc, 1.0, 1.0);
  vec3 ray = normalize(far_point.xyz / far_point.w - u_eye);
  float elevation = clamp(ray.y, 0.0, 1.0);
  frag_color = vec4(mix(u_horizon, u_zenith, smoothstep(0.0, 0.55, elevation)), 1.0);
}
