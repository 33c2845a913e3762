#version 330 core
// 2D canvas: positions in output pixels (top-left origin) -> clip space.
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec4 a_color;
layout(location = 2) in vec3 a_uvw;
layout(location = 3) in float a_mode;

uniform vec2 u_canvas_size;  // output pixels

out vec4 v_color;
out vec3 v_uvw;
flat out int v_mode;

void main() {
  vec2 ndc = vec2(a_position.x / u_canvas_size.x * 2.0 - 1.0, 1.0 - a_position.y / u_canvas_size.y * 2.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
  v_color = a_color;
  v_uvw = a_uvw;
  v_mode = int(a_mode + 0.5);
}
