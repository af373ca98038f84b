#version 330 core
// One quad per bone or joint into the shadow mask: the capsule projected along the light onto
// the ground, seen from above (orthographic over u_mask_rect). Uses the skeleton's instances.
layout(location = 1) in vec4 i_start;   // centre (metres), radius
layout(location = 2) in vec4 i_end;
layout(location = 3) in vec4 i_color;   // .a scales the shadow (ghosts cast lighter ones)
uniform vec3 u_light;         // towards the light, y > 0
uniform float u_ground_height;
uniform vec4 u_mask_rect;     // xz of the drawn part's corner, 1 / its sides (metres)
out vec2 v_ground;            // this fragment's ground point (metres)
flat out vec4 v_start;        // projected start xz, radius, height above ground
flat out vec4 v_end;
flat out float v_strength;

vec2 project(vec3 p) {
  float h = max(p.y - u_ground_height, 0.0);
  return p.xz - u_light.xz * (h / u_light.y);
}

float softness(float height) { return 0.02 + 0.22 * height; }

void main() {
  float ha = max(i_start.y - u_ground_height, 0.0);
  float hb = max(i_end.y - u_ground_height, 0.0);
  vec2 a = project(i_start.xyz);
  vec2 b = project(i_end.xyz);
  v_start = vec4(a, i_start.w, ha);
  v_end = vec4(b, i_end.w, hb);
  v_strength = i_color.a;
  vec2 along = b - a;
  float len = length(along);
  vec2 d = len > 1e-6 ? along / len : vec2(1.0, 0.0);
  vec2 side = vec2(-d.y, d.x);
  // shadow.frag's amount is 0 from radius + softness on: the quad reaches no further.
  float reach = max(i_start.w, i_end.w) + softness(max(ha, hb));
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  v_ground = mix(a - d * reach, b + d * reach, corner.x) + side * reach * (corner.y * 2.0 - 1.0);
  vec2 uv = (v_ground - u_mask_rect.xy) * u_mask_rect.zw;
  gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
