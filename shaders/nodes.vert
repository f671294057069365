#version 330 core
// Instanced node glyphs: one unit sphere, moved and scaled per instance. The highlighted
// instance is drawn bigger and brighter.
layout(location = 0) in vec3 a_position;  // unit sphere: also its normal
layout(location = 1) in vec3 i_center;
layout(location = 2) in float i_radius;
layout(location = 3) in vec3 i_color;     // sRGB

uniform mat4 u_view;
uniform mat4 u_projection;
uniform float u_radius_scale;
uniform int u_highlight;          // instance index, -1: none
uniform float u_highlight_scale;
uniform vec3 u_highlight_color;   // sRGB

out NodeData {
  vec3 view_pos;
  vec3 normal;
  vec3 color;
  float highlight;
} vout;

void main() {
  bool hi = gl_InstanceID == u_highlight;
  float r = i_radius * u_radius_scale * (hi ? u_highlight_scale : 1.0);
  vec4 p = u_view * vec4(i_center + r * a_position, 1.0);
  vout.view_pos = p.xyz;
  vout.normal = mat3(u_view) * a_position;  // the view matrix is a rotation plus translation
  vout.color = hi ? u_highlight_color : i_color;
  vout.highlight = hi ? 1.0 : 0.0;
  gl_Position = u_projection * p;
}
