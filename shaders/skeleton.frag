#version 330 core
// Studio lighting: a warm key light and a cool fill that follow the camera, a sky/ground
// hemisphere ambient, a soft specular, a rim light on the silhouette, and contact darkening
// close to the ground. Lighting in linear RGB, written out as sRGB.
in vec3 v_world;
in vec3 v_normal;
in vec4 v_color;
uniform vec3 u_eye;
uniform vec3 u_key_direction;   // towards the light, world space, normalised
uniform vec3 u_fill_direction;
uniform float u_ground_height;
out vec4 frag_color;

void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = normalize(u_eye - v_world);
  vec3 base = v_color.rgb;

  float key = max(dot(n, u_key_direction), 0.0);
  float fill = max(dot(n, u_fill_direction), 0.0);
  float hemisphere = 0.5 + 0.5 * n.y;
  vec3 ambient = mix(vec3(0.06, 0.055, 0.05), vec3(0.16, 0.17, 0.19), hemisphere);
  vec3 half_vector = normalize(u_key_direction + to_eye);
  float specular = pow(max(dot(n, half_vector), 0.0), 48.0) * 0.16 * step(0.0, dot(n, u_key_direction));
  float rim = pow(1.0 - max(dot(n, to_eye), 0.0), 3.0);
  float contact = mix(0.55, 1.0, smoothstep(0.0, 0.25, v_world.y - u_ground_height));

  vec3 color = base * (ambient * contact + key * vec3(1.0, 0.96, 0.90) * 0.85 + fill * vec3(0.45, 0.52, 0.65) * 0.3);
  color += specular * vec3(1.0, 0.97, 0.92) + rim * 0.1 * (base + vec3(0.25, 0.3, 0.36));
  color = color / (1.0 + 0.2 * color);  // gentle roll-off of highlights
  frag_color = vec4(pow(color, vec3(1.0 / 2.2)), v_color.a);
}
