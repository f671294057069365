#version 330 core
// Wireframe overlay in a single pass (Baerentzen et al., "Single-pass Wireframe Rendering",
// SIGGRAPH 2006 sketch): each fragment gets its screen-space distances, in pixels, to the three
// edges of its triangle, and the fragment shader darkens it near the nearest edge. Antialiased
// and of a steady width, unlike GL_LINE polygon mode, whose wide lines core profile may refuse.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in VertexData {
  vec3 view_pos;
  vec3 normal;
  vec3 tint;
  float scalar;
  float highlight;
} gin[];

out VertexData {
  vec3 view_pos;
  vec3 normal;
  vec3 tint;
  float scalar;
  float highlight;
} gout;
noperspective out vec3 g_edge_dist;
// Where triangles are only a few pixels tall the lines would bury the surface (a 20k-vertex
// capture seen whole): fade them there, so the density still shows but the shape does too.
flat out float g_wire_fade;

uniform vec2 u_viewport;  // pixels

void main() {
  vec2 s[3];
  bool behind = false;
  for (int i = 0; i < 3; ++i) {
    vec4 c = gl_in[i].gl_Position;
    behind = behind || c.w <= 0.0;
    s[i] = 0.5 * u_viewport * c.xy / max(c.w, 1e-6);
  }
  // Height of each vertex over its opposite edge = 2 * area / edge length.
  float area2 = abs((s[1].x - s[0].x) * (s[2].y - s[0].y) - (s[2].x - s[0].x) * (s[1].y - s[0].y));
  vec3 h = vec3(area2 / max(length(s[2] - s[1]), 1e-6),
                area2 / max(length(s[2] - s[0]), 1e-6),
                area2 / max(length(s[1] - s[0]), 1e-6));
  // A triangle crossing the eye plane has no meaningful screen edges: draw it without wire.
  if (behind) h = vec3(1e6);
  float fade = mix(0.3, 1.0, smoothstep(2.0, 8.0, min(h.x, min(h.y, h.z))));
  for (int i = 0; i < 3; ++i) {
    gout.view_pos = gin[i].view_pos;
    gout.normal = gin[i].normal;
    gout.tint = gin[i].tint;
    gout.scalar = gin[i].scalar;
    gout.highlight = gin[i].highlight;
    g_edge_dist = vec3(0.0);
    g_edge_dist[i] = h[i];
    g_wire_fade = fade;
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
}
