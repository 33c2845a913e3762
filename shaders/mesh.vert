#version 330 core
// Lit triangle meshes (terrain, tubes, spheres) in world units relative to the camera origin.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_color;
layout(location = 3) in float a_scalar;

uniform mat4 u_view_projection;

out vec3 v_normal;
out vec3 v_color;
out float v_scalar;

void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  v_normal = a_normal;
  v_color = a_color;
  v_scalar = a_scalar;
}
