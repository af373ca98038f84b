#version 330 core
// The instanced bones: the side of the tapered cone from i_start (radius i_start.w) to i_end
// (radius i_end.w) where it touches the two spheres (the tube mesh; its open ends lie inside
// the joint spheres, which joint.vert draws). Each vertex is placed on its cap's unit sphere
// with the latitude remapped so the tube meets each sphere on the circle where the cone
// touches it, which makes the normals exact for any taper. The mesh is counter-clockwise from
// outside in the right-handed frame (u, v, w).
layout(location = 0) in vec4 a_vertex;   // cos(azimuth), sin(azimuth), latitude in [-1, 1], cap (0 start, 1 end)
layout(location = 1) in vec4 i_start;    // centre (metres), radius
layout(location = 2) in vec4 i_end;
layout(location = 3) in vec4 i_color;    // linear RGB, opacity
uniform mat4 u_view_proj;
out vec3 v_world;
out vec3 v_normal;
out vec4 v_color;

void main() {
  vec3 axis = i_end.xyz - i_start.xyz;
  float len = length(axis);
  bool segment = len > 1e-6;
  vec3 w = segment ? axis / len : vec3(0.0, 1.0, 0.0);
  vec3 helper = abs(w.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 u = normalize(cross(helper, w));
  vec3 v = cross(w, u);
  // sin of the cone's half-angle: where along w the tangent circle sits on each sphere.
  float s = segment ? clamp((i_start.w - i_end.w) / len, -0.9, 0.9) : 0.0;
  bool start_cap = a_vertex.w < 0.5;
  float z = start_cap ? -1.0 + (a_vertex.z + 1.0) * (1.0 + s) : s + a_vertex.z * (1.0 - s);
  float radial = sqrt(max(0.0, 1.0 - z * z));
  vec3 normal = u * (a_vertex.x * radial) + v * (a_vertex.y * radial) + w * z;
  vec3 centre = start_cap ? i_start.xyz : i_end.xyz;
  float radius = start_cap ? i_start.w : i_end.w;
  v_world = centre + radius * normal;
  v_normal = normal;
  v_color = i_color;
  gl_Position = u_view_proj * vec4(v_world, 1.0);
}
