#version 330 core
// Mesh vertex stage. Streams the app did not supply are constant attributes set by the renderer
// (scalar 0, tint white, mask 0, region -1).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_scalar;
layout(location = 3) in vec3 a_tint;
layout(location = 4) in float a_mask;    // 0 or 1 (normalised unsigned byte)
layout(location = 5) in int a_region;

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;
uniform int u_use_mask;        // 1: vertices with mask 1 are highlighted
uniform int u_active_region;   // vertices whose region equals this are highlighted; -1: none

out VertexData {
  vec3 view_pos;
  vec3 normal;
  vec3 tint;
  float scalar;
  float highlight;
} vout;

void main() {
  vec4 p = u_model_view * vec4(a_position, 1.0);
  vout.view_pos = p.xyz;
  vout.normal = u_normal_matrix * a_normal;
  vout.tint = a_tint;
  vout.scalar = a_scalar;
  bool in_region = u_active_region >= 0 && a_region == u_active_region;
  bool in_mask = u_use_mask != 0 && a_mask > 0.5;
  vout.highlight = (in_region || in_mask) ? 1.0 : 0.0;
  gl_Position = u_projection * p;
}
