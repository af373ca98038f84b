#version 330 core
// The joint sphere's pixels (see joint.vert): the view ray meets the sphere or the pixel is
// discarded; the hit's exact normal and depth. Lit exactly as skeleton.frag lights the bones
// (the same lines from `to_eye` on: keep the two in step).
in vec3 v_square;
flat in vec4 v_sphere;
flat in vec4 v_color;
uniform mat4 u_view_proj;
uniform vec3 u_eye;
uniform vec3 u_key_direction;   // towards the light, world space, normalised
uniform vec3 u_fill_direction;
uniform float u_ground_height;
out vec4 frag_color;

void main() {
  vec3 ray = normalize(v_square - u_eye);
  vec3 from_centre = u_eye - v_sphere.xyz;
  float b = dot(from_centre, ray);
  float c = dot(from_centre, from_centre) - v_sphere.w * v_sphere.w;
  float discriminant = b * b - c;
  if (discriminant < 0.0) discard;
  vec3 world = u_eye + (-b - sqrt(discriminant)) * ray;
  vec3 n = (world - v_sphere.xyz) / v_sphere.w;
  vec4 clip = u_view_proj * vec4(world, 1.0);
  gl_FragDepth = 0.5 + 0.5 * clip.z / clip.w;  // glDepthRange(0, 1), GL's default
  vec3 base = v_color.rgb;

  vec3 to_eye = normalize(u_eye - world);

  float key = max(dot(n, u_key_direction), 0.0);
  float fill = max(dot(n, u_fill_direction), 0.0);
  float hemisphere = 0.5 + 0.5 * n.y;
  vec3 ambient = mix(vec3(0.06, 0.055, 0.05), vec3(0.16, 0.17, 0.19), hemisphere);
  vec3 half_vector = normalize(u_key_direction + to_eye);
  // x^32 by squaring: pow() is costly per pixel under llvmpipe.
  float s1 = max(dot(n, half_vector), 0.0);
  float s2 = s1 * s1;
  float s4 = s2 * s2;
  float s8 = s4 * s4;
  float s16 = s8 * s8;
  float specular = s16 * s16 * 0.16 * step(0.0, dot(n, u_key_direction));
  float facing = 1.0 - max(dot(n, to_eye), 0.0);
  float rim = facing * facing * facing;
  float contact = mix(0.55, 1.0, smoothstep(0.0, 0.25, world.y - u_ground_height));

  vec3 color = base * (ambient * contact + key * vec3(1.0, 0.96, 0.90) * 0.85 + fill * vec3(0.45, 0.52, 0.65) * 0.3);
  color += specular * vec3(1.0, 0.97, 0.92) + rim * 0.1 * (base + vec3(0.25, 0.3, 0.36));
  color = color / (1.0 + 0.2 * color);  // gentle roll-off of highlights
  frag_color = vec4(sqrt(color), v_color.a);  // gamma 2 (sqrt is cheap, pow is not)
}
