#version 330 core
// Screen-space thick lines through 3D points with mitred joins: each point is emitted twice
// (a_side = -1, +1) and pushed sideways in screen space by the half extent.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_prev;
layout(location = 2) in vec3 a_next;
layout(location = 3) in float a_side;
layout(location = 4) in vec4 a_color;

uniform mat4 u_view_projection;
uniform vec2 u_viewport;    // framebuffer pixels
uniform float u_extent;     // half width + anti-aliasing fringe, framebuffer pixels

out vec4 v_color;
out float v_across;

vec2 to_screen(vec4 clip) { return clip.xy / clip.w * 0.5 * u_viewport; }

void main() {
  vec4 clip = u_view_projection * vec4(a_position, 1.0);
  vec2 s = to_screen(clip);
  vec2 sp = to_screen(u_view_projection * vec4(a_prev, 1.0));
  vec2 sn = to_screen(u_view_projection * vec4(a_next, 1.0));
  vec2 dir;
  float miter = 1.0;
  if (a_position == a_prev) {
    dir = normalize(sn - s);
  } else if (a_position == a_next) {
    dir = normalize(s - sp);
  } else {
    vec2 d1 = normalize(s - sp);
    vec2 d2 = normalize(sn - s);
    vec2 sum = d1 + d2;
    dir = length(sum) > 1e-4 ? normalize(sum) : d1;
    miter = min(1.0 / max(dot(dir, d1), 1e-3), 4.0);
  }
  vec2 normal = vec2(-dir.y, dir.x);
  vec2 offset = normal * a_side * u_extent * miter;
  gl_Position = clip + vec4(offset / (0.5 * u_viewport) * clip.w, 0.0, 0.0);
  v_color = a_color;
  v_across = a_side * u_extent;
}
