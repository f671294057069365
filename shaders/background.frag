#version 330 core
// Vertical gradient with a faint vignette; a little ordered noise hides 8-bit banding. Mixed
// directly in sRGB: no per-pixel pow(), since this pass covers every pixel of every view.
#include "color.glsl"

in vec2 v_uv;
uniform vec3 u_top;     // sRGB
uniform vec3 u_bottom;  // sRGB
out vec4 frag_color;

void main() {
  float t = smoothstep(0.0, 1.0, v_uv.y);
  vec2 d = v_uv - vec2(0.5, 0.55);
  vec3 c = mix(u_bottom, u_top, t) * (1.0 - 0.25 * dot(d, d));
  frag_color = vec4(c + DitherNoise(gl_FragCoord.xy), 1.0);
}
