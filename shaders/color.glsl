// Colour helpers shared by all fragment shaders. Lighting is computed in linear light; inputs and
// the framebuffer are sRGB (approximated by gamma 2.2, close enough for shading).
#ifndef EDMC_COLOR_GLSL
#define EDMC_COLOR_GLSL
vec3 SrgbToLinear(vec3 c) { return pow(max(c, vec3(0.0)), vec3(2.2)); }
vec3 LinearToSrgb(vec3 c) { return pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)); }

// Deterministic +-0.5/255 noise from the pixel position (the same image every run).
float DitherNoise(vec2 frag) {
  float n = fract(52.9829189 * fract(dot(frag, vec2(0.06711056, 0.00583715))));
  return (n - 0.5) / 255.0;
}
#endif
