#version 330 core
// An anti-aliased grid (minor lines, every second one major, the world axes tinted) that fades
// into the horizon colour with distance from the eye. Under llvmpipe both sides of a branch run
// and every instruction costs per pixel (the ground covers most of the viewport), so this is
// short and branch-free: one reciprocal of the derivative for all three line widths, the fade's
// scale applied in the vertex shader.
in vec4 v_ground;              // xy: grid coordinates (world xz / cell), zw: (xz - eye xz) * fade scale
uniform vec3 u_ground_color;   // sRGB
uniform vec3 u_horizon;        // sRGB
uniform float u_grid;          // 0: plain ground, 1: grid
uniform float u_fade_bias;     // fade = |zw| + bias, 0..1
out vec4 frag_color;

void main() {
  vec2 coord = v_ground.xy;
  vec2 derivative = max(fwidth(coord), vec2(1e-5));
  vec2 per_px = 1.0 / derivative;  // pixels per grid unit
  vec2 minor_px = abs(fract(coord - 0.5) - 0.5) * per_px;
  vec2 major_px = abs(fract(coord * 0.5 - 0.5) - 0.5) * (2.0 * per_px);
  vec2 axis_px = abs(coord) * per_px;
  // Lines closer than a few pixels fade out (no moire towards the horizon).
  float visible = u_grid * (1.0 - smoothstep(0.12, 0.35, max(derivative.x, derivative.y)));
  float minor = (1.0 - clamp(min(minor_px.x, minor_px.y), 0.0, 1.0)) * visible;
  float major = (1.0 - clamp(min(major_px.x, major_px.y) - 0.3, 0.0, 1.0)) * visible;
  vec3 color = u_ground_color * (1.0 + 0.25 * minor + 0.45 * major) + (0.02 * minor + 0.04 * major);
  vec2 axis = (1.0 - clamp(axis_px - 0.25, 0.0, 1.0)) * (0.6 * u_grid);
  color = mix(color, vec3(0.62, 0.30, 0.28), axis.y);  // X axis
  color = mix(color, vec3(0.28, 0.40, 0.66), axis.x);  // Z axis
  float fade = clamp(length(v_ground.zw) + u_fade_bias, 0.0, 1.0);
  frag_color = vec4(mix(color, u_horizon, fade * fade * (3.0 - 2.0 * fade)), 1.0);
}
