#version 330 core
// Horizon colour at eye level (where the ground fades into it, so there is no seam), darker
// towards the zenith.
in float v_gradient;
uniform vec3 u_zenith;   // sRGB
uniform vec3 u_horizon;  // sRGB
out vec4 frag_color;

void main() { frag_color = vec4(mix(u_horizon, u_zenith, clamp(v_gradient, 0.0, 1.0)), 1.0); }
