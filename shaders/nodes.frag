#version 330 core
// Node glyph shading: glossy, slightly self-lit so the accent colour stays vivid in shadow.
#include "lighting.glsl"

in NodeData {
  vec3 view_pos;
  vec3 normal;
  vec3 color;
  float highlight;
} fin;

uniform float u_alpha;  // < 1 for the ghost pass that shows nodes hidden behind the surface
out vec4 frag_color;

void main() {
  vec3 n = normalize(fin.normal);
  vec3 v = normalize(-fin.view_pos);
  vec3 albedo = SrgbToLinear(fin.color);
  vec3 c = Shade(albedo, n, v, 0.55, 60.0) + albedo * (0.18 + 0.35 * fin.highlight);
  frag_color = vec4(LinearToSrgb(c) + DitherNoise(gl_FragCoord.xy), u_alpha);
}
