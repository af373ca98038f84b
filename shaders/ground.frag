#version 330 core
// The ground: an anti-aliased grid (minor and major lines, the world axes tinted), the soft
// shadow of the skeletons from the shadow mask, and a fade into the background far away.
in vec3 v_world;
uniform vec3 u_center;
uniform vec3 u_eye;
uniform vec2 u_fade;             // distances from the eye where the fade starts and ends
uniform float u_cell;            // metres between minor lines
uniform int u_grid;              // 0: plain ground
uniform vec3 u_ground_color;     // sRGB
uniform vec3 u_horizon_color;    // sRGB, what the ground fades into
uniform sampler2D u_shadow_mask;  // red: shadow amount 0..1
uniform vec4 u_shadow_rect;      // xz of the mask's corner, 1 / its side in metres
uniform int u_shadows;
out vec4 frag_color;

// Coverage of lines every `cell` metres, about `width` pixels wide, fading out where the lines
// would be closer than a few pixels (no moire towards the horizon).
float grid_lines(vec2 p, float cell, float width) {
  vec2 coord = p / cell;
  vec2 derivative = max(fwidth(coord), vec2(1e-6));
  vec2 distance_px = abs(fract(coord - 0.5) - 0.5) / derivative;
  float line = 1.0 - clamp(min(distance_px.x, distance_px.y) - 0.5 * width + 0.5, 0.0, 1.0);
  float density = max(derivative.x, derivative.y);
  return line * (1.0 - smoothstep(0.12, 0.35, density));
}

float axis_line(float coordinate, float width) {
  float derivative = max(fwidth(coordinate), 1e-6);
  return 1.0 - clamp(abs(coordinate) / derivative - 0.5 * width + 0.5, 0.0, 1.0);
}

void main() {
  vec2 p = v_world.xz;
  vec3 color = u_ground_color;
  if (u_grid != 0) {
    float minor = grid_lines(p, u_cell, 1.0);
    float major = grid_lines(p, u_cell * 2.0, 1.6);
    color = mix(color, color * 1.25 + 0.02, minor * 0.45);
    color = mix(color, color * 1.45 + 0.04, major * 0.6);
    color = mix(color, vec3(0.62, 0.30, 0.28), axis_line(p.y, 1.5) * 0.6);  // the X axis (z = 0)
    color = mix(color, vec3(0.28, 0.40, 0.66), axis_line(p.x, 1.5) * 0.6);  // the Z axis (x = 0)
  }
  if (u_shadows != 0) {
    vec2 uv = (p - u_shadow_rect.xy) * u_shadow_rect.zw;
    if (all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)))) {
      float shadow = texture(u_shadow_mask, uv).r;
      color *= 1.0 - 0.7 * shadow;
    }
  }
  float fade = smoothstep(u_fade.x, u_fade.y, length(p - u_eye.xz));
  frag_color = vec4(mix(color, u_horizon_color, fade), 1.0);
}
