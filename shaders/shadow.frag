#version 330 core
// The shadow amount at a ground point: full inside the projected capsule, falling off over a
// width that grows with its height above the ground, weaker the higher it is. Max-blended, so
// overlapping bones do not darken twice.
in vec2 v_ground;
flat in vec4 v_start;
flat in vec4 v_end;
flat in float v_strength;
out vec4 frag_shadow;

float softness(float height) { return 0.02 + 0.22 * height; }

void main() {
  vec2 along = v_end.xy - v_start.xy;
  float len2 = dot(along, along);
  float t = len2 > 1e-12 ? clamp(dot(v_ground - v_start.xy, along) / len2, 0.0, 1.0) : 0.0;
  float radius = mix(v_start.z, v_end.z, t);
  float height = mix(v_start.w, v_end.w, t);
  float soft = softness(height);
  float distance_to_axis = length(v_ground - mix(v_start.xy, v_end.xy, t));
  float amount = 1.0 - smoothstep(radius - soft * 0.5, radius + soft, distance_to_axis);
  float strength = v_strength / (1.0 + 1.3 * height);
  frag_shadow = vec4(amount * strength, 0.0, 0.0, 1.0);
}
