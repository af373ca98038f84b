#version 330 core
// The ground: a square on the plane y = u_center.y around u_center, reaching as far as the
// fade into the horizon, from gl_VertexID (a 4-vertex triangle strip).
uniform mat4 u_view_proj;
uniform vec3 u_center;    // metres; y is the ground height
uniform float u_radius;   // half the square's side
out vec3 v_world;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  v_world = vec3(u_center.x + corner.x * u_radius, u_center.y, u_center.z + corner.y * u_radius);
  gl_Position = u_view_proj * vec4(v_world, 1.0);
}
