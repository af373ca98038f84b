#version 330 core
// An anti-aliased grid (minor lines, every second one major, the world axes tinted) that fades
// into the horizon colour with distance from the eye. The ground covers most of the viewport
// and under llvmpipe every instruction costs per pixel (both sides of a branch run), so this is
// short and branch-free: one reciprocal of the derivative for all three line widths, the lines'
// tints and the grid switch folded into uniforms, the fade's scale applied per vertex.
in vec4 v_ground;              // xy: grid coordinates (world xz / cell), zw: (xz - eye xz) * fade scale
uniform vec3 u_ground_color;   // sRGB
uniform vec3 u_minor_tint;     // added per unit of minor line: ground * 0.25 + 0.02 (0 without grid)
uniform vec3 u_major_tint;     // ground * 0.45 + 0.04 (0 without grid)
uniform vec3 u_horizon;        // sRGB
uniform float u_axis_strength; // 0.6, 0 without grid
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
  float visible = 1.0 - smoothstep(0.12, 0.35, max(derivative.x, derivative.y));
  float minor = (1.0 - clamp(min(minor_px.x, minor_px.y), 0.0, 1.0)) * visible;
  float major = (1.0 - clamp(min(major_px.x, major_px.y) - 0.3, 0.0, 1.0)) * visible;
  vec3 color = u_ground_color + minor * u_minor_tint + major * u_major_tint;
  vec2 axis = (1.0 - clamp(axis_px - 0.25, 0.0, 1.0)) * u_axis_strength;
  color = mix(color, vec3(0.62, 0.30, 0.28), axis.y);  // X axis
  color = mix(color, vec3(0.28, 0.40, 0.66), axis.x);  // Z axis
  float fade = clamp(length(v_ground.zw) + u_fade_bias, 0.0, 1.0);
  frag_color = vec4(mix(color, u_horizon, fade * fade * (3.0 - 2.0 * fade)), 1.0);
}
