#version 330 core
// A full-viewport triangle from gl_VertexID alone (no vertex buffer).
out vec2 v_ndc;

void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  v_ndc = corner * 2.0 - 1.0;
  gl_Position = vec4(v_ndc, 1.0, 1.0);
}
