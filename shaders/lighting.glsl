// Studio lighting fixed to the camera (view space, +y up, viewer at +z), so every orbit angle is
// lit well: a warm key from the upper left, a cool fill from the right, a rim light from behind
// that separates the silhouette from the background, hemispheric ambient, and a gentle
// Blinn-Phong highlight from the key. All in linear light.
#ifndef EDMC_LIGHTING_GLSL
#define EDMC_LIGHTING_GLSL
#include "color.glsl"

const vec3 kKeyDir = normalize(vec3(-0.4, 0.5, 0.6));
const vec3 kKeyColor = vec3(1.00, 0.96, 0.90) * 0.95;
const vec3 kFillDir = normalize(vec3(0.8, 0.08, 0.75));
const vec3 kFillColor = vec3(0.78, 0.86, 1.00) * 0.26;
const vec3 kRimDir = normalize(vec3(0.1, 0.5, -0.866));
const vec3 kRimColor = vec3(0.85, 0.90, 1.00) * 0.45;
const vec3 kSky = vec3(0.30, 0.32, 0.36);
const vec3 kGround = vec3(0.10, 0.095, 0.09);

// n: unit normal facing the viewer's side; v: unit vector to the eye; albedo in linear light.
// specular scales the highlight (0 = matte); shininess is the Blinn-Phong exponent.
vec3 Shade(vec3 albedo, vec3 n, vec3 v, float specular, float shininess) {
  // Half-Lambert-like wrap on the key softens the terminator, as on skin and cloth.
  float key = max((dot(n, kKeyDir) + 0.15) / 1.15, 0.0);
  float fill = max(dot(n, kFillDir), 0.0);
  float ambient_t = 0.5 + 0.5 * n.y;
  vec3 diffuse = kKeyColor * key + kFillColor * fill + mix(kGround, kSky, ambient_t) * 0.45;
  float facing = max(dot(n, v), 0.0);
  float rim = pow(1.0 - facing, 3.0) * max(dot(n, kRimDir) + 0.4, 0.0);
  vec3 h = normalize(kKeyDir + v);
  float spec = pow(max(dot(n, h), 0.0), shininess) * specular * step(0.0, dot(n, kKeyDir));
  return albedo * diffuse + kRimColor * rim * 0.6 + kKeyColor * spec;
}
#endif
