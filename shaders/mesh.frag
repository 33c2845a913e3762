#version 330 core
// Lambert + ambient + Blinn-Phong specular with a directional light and the viewer at infinity
// (a flat uniformly coloured surface gets one colour), and optional iso-lines of v_scalar drawn
// with a constant width in pixels.
in vec3 v_normal;
in vec3 v_color;
in float v_scalar;

uniform vec3 u_light_dir;  // towards the light, unit
uniform vec3 u_view_dir;   // towards the viewer, unit
uniform float u_ambient;
uniform float u_diffuse;
uniform float u_specular;
uniform float u_shininess;

uniform float u_contour_interval;  // 0 = no contours
uniform float u_contour_offset;
uniform float u_contour_width;        // framebuffer pixels
uniform float u_contour_major_width;  // framebuffer pixels
uniform int u_contour_major_every;    // 0 = no major lines
uniform vec4 u_contour_color;
uniform float u_opacity;  // 1 = opaque

out vec4 frag_color;

void main() {
  vec3 n = normalize(v_normal);
  if (dot(n, u_view_dir) < 0.0) n = -n;  // two-sided
  float lambert = max(dot(n, u_light_dir), 0.0);
  vec3 h = normalize(u_light_dir + u_view_dir);
  float spec = lambert > 0.0 ? pow(max(dot(n, h), 0.0), u_shininess) : 0.0;
  vec3 color = v_color * (u_ambient + u_diffuse * lambert) + vec3(u_specular * spec);

  if (u_contour_interval > 0.0) {
    float t = (v_scalar - u_contour_offset) / u_contour_interval;
    float fw = max(fwidth(t), 1e-6);
    float dist = abs(fract(t + 0.5) - 0.5) / fw;  // framebuffer pixels to the nearest line
    float width = u_contour_width;
    if (u_contour_major_every > 0) {
      int k = int(floor(t + 0.5));
      if (k - (k / u_contour_major_every) * u_contour_major_every == 0) width = u_contour_major_width;
    }
    float a = clamp(0.5 * width + 0.5 - dist, 0.0, 1.0) * u_contour_color.a;
    color = mix(color, u_contour_color.rgb, a);
  }
  frag_color = vec4(clamp(color, 0.0, 1.0), u_opacity);
}
