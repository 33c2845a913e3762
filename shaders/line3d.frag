#version 330 core
in vec4 v_color;
in float v_across;

uniform float u_half_width;  // framebuffer pixels

out vec4 frag_color;

void main() {
  float coverage = clamp(u_half_width - abs(v_across) + 0.5, 0.0, 1.0);
  if (coverage <= 0.0) discard;
  frag_color = vec4(v_color.rgb, v_color.a * coverage);
}
