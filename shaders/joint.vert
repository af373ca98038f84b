#version 330 core
// A joint sphere as an impostor: a camera-facing square around the centre (a 4-vertex strip
// from gl_VertexID, one instance per joint) that covers the sphere's outline on screen;
// joint.frag intersects each pixel's view ray with the sphere, shades the hit and writes its
// depth. Two triangles a joint instead of a mesh's hundred (llvmpipe pays per triangle), and the
// outline is an exact circle at any size.
layout(location = 1) in vec4 i_start;  // centre (metres), radius
layout(location = 3) in vec4 i_color;  // linear RGB, opacity
uniform mat4 u_view_proj;
uniform vec3 u_eye;
out vec3 v_square;         // this point of the square, in the plane through the centre
flat out vec4 v_sphere;    // centre, radius
flat out vec4 v_color;

void main() {
  vec3 to_centre = i_start.xyz - u_eye;
  float d = length(to_centre);
  vec3 forward = to_centre / max(d, 1e-6);
  vec3 helper = abs(forward.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 right = normalize(cross(forward, helper));
  vec3 up = cross(right, forward);
  float r = i_start.w;
  // The cone of rays touching the sphere cuts the plane through its centre (facing the eye) in
  // a circle of radius r d / sqrt(d^2 - r^2): the square around that circle holds the outline.
  float half_side = r * d * inversesqrt(max(d * d - r * r, 1e-8));
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  v_square = i_start.xyz + (right * corner.x + up * corner.y) * half_side;
  v_sphere = i_start;
  v_color = i_color;
  gl_Position = u_view_proj * vec4(v_square, 1.0);
}
