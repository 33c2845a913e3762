#version 330 core
// Modes (src/render/tessellate.h Mode2D): 0 solid, 1 anti-aliased line (uvw = signed distance
// across, half width, coverage scale), 2 anti-aliased disc (uv = offset from centre, w = radius),
// 3 text (uv into the coverage atlas), 4 image (uv into the image).
in vec4 v_color;
in vec3 v_uvw;
flat in int v_mode;

uniform sampler2D u_atlas;
uniform sampler2D u_image;
uniform float u_aa_px;  // width of the analytic coverage ramp in output pixels (1 / supersampling)

out vec4 frag_color;

void main() {
  vec4 color = v_color;
  float coverage = 1.0;
  if (v_mode == 1) {
    coverage = clamp((v_uvw.y - abs(v_uvw.x)) / u_aa_px + 0.5, 0.0, 1.0) * v_uvw.z;
  } else if (v_mode == 2) {
    coverage = clamp((v_uvw.z - length(v_uvw.xy)) / u_aa_px + 0.5, 0.0, 1.0);
  } else if (v_mode == 3) {
    coverage = texture(u_atlas, v_uvw.xy).r;
  } else if (v_mode == 4) {
    color = vec4(texture(u_image, v_uvw.xy).rgb, color.a);
  }
  color.a *= coverage;
  if (color.a <= 0.0) discard;
  frag_color = color;
}
