#version 330 core
// Darkens the ground by the shadow amount (blended: dst * (1 - a)). Drawn only over the mask's
// square, so it costs the shadow's area on screen, not the viewport's.
in vec2 v_uv;
uniform sampler2D u_shadow_mask;
out vec4 frag_color;

void main() { frag_color = vec4(0.0, 0.0, 0.0, 0.7 * texture(u_shadow_mask, v_uv).r); }
