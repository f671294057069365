#version 330 core
// Mesh fragment stage: colour (uniform, colormapped scalar, or per-vertex tint), highlight,
// smooth or flat normals, two-sided lighting, optional wireframe (WIREFRAME, with mesh.geom).
#include "lighting.glsl"

in VertexData {
  vec3 view_pos;
  vec3 normal;
  vec3 tint;
  float scalar;
  float highlight;
} fin;
#ifdef WIREFRAME
noperspective in vec3 g_edge_dist;
flat in float g_wire_fade;
uniform vec3 u_wire_color;    // sRGB
uniform float u_wire_opacity;
uniform float u_wire_width;   // pixels
#endif

uniform int u_color_mode;     // 0 uniform, 1 scalar through the colormap, 2 per-vertex tint
uniform vec3 u_base_color;    // sRGB
uniform vec2 u_scalar_range;  // (min, 1 / (max - min))
uniform sampler2D u_colormap; // 256 x 1, sRGB
uniform vec3 u_no_data_color; // sRGB, for NaN scalars
uniform int u_flat;
uniform vec3 u_highlight_color;  // sRGB
uniform int u_highlight_outline; // 1: outline the highlighted part instead of tinting it
uniform vec3 u_outline_color;    // sRGB
uniform float u_specular;
uniform float u_opacity;         // < 1: blended (MeshStyle::opacity)

out vec4 frag_color;

vec3 Albedo() {
  if (u_color_mode == 1) {
    if (isnan(fin.scalar)) return u_no_data_color;
    float t = clamp((fin.scalar - u_scalar_range.x) * u_scalar_range.y, 0.0, 1.0);
    return texture(u_colormap, vec2((t * 255.0 + 0.5) / 256.0, 0.5)).rgb;
  }
  if (u_color_mode == 2) return fin.tint;
  return u_base_color;
}

void main() {
  vec3 v = normalize(-fin.view_pos);
  vec3 n;
  if (u_flat != 0) {
    // The face normal from screen-space derivatives of the position; it always faces the eye.
    n = normalize(cross(dFdx(fin.view_pos), dFdy(fin.view_pos)));
  } else {
    n = fin.normal;
    n = dot(n, n) > 1e-20 ? normalize(n) : v;
    // Two-sided: captures have holes, so the inside shows; light it with the flipped normal.
    if (!gl_FrontFacing) n = -n;
  }
  vec3 albedo = SrgbToLinear(Albedo());
  float fill = u_highlight_outline != 0 ? 0.0 : fin.highlight;
  albedo = mix(albedo, SrgbToLinear(u_highlight_color), 0.7 * fill);
  float specular = u_specular;
  if (!gl_FrontFacing) {
    // The inside of a hole reads darker, greyer and matte, so it is not mistaken for outer surface.
    albedo = mix(albedo, vec3(dot(albedo, vec3(0.2126, 0.7152, 0.0722))), 0.5) * 0.5;
    specular *= 0.2;
  }
  vec3 c = Shade(albedo, n, v, specular, 40.0) + SrgbToLinear(u_highlight_color) * 0.12 * fill;
  vec3 srgb = LinearToSrgb(c);
  if (u_highlight_outline != 0) {
    // The highlight is 1 on the region's vertices and 0 elsewhere, interpolated: its 0.5 level
    // runs through the triangles on the region's border. fwidth turns the distance to that
    // level into pixels, so the line is as wide on a far region as on a near one.
    float w = fwidth(fin.highlight);
    float px = w > 1e-6 ? abs(fin.highlight - 0.5) / w : 1e6;
    float core = 1.0 - smoothstep(0.8, 1.6, px);
    float halo = 1.0 - smoothstep(1.6, 2.6, px);
    // The rest is dimmed: a region that is a part of its own (no triangle crosses its border,
    // so no line) still stands out, and its colours are the ones left at full strength.
    srgb *= 1.0 - 0.5 * (1.0 - fin.highlight);
    srgb = mix(srgb, vec3(0.05), 0.7 * halo);
    srgb = mix(srgb, u_outline_color, core);
  }
#ifdef WIREFRAME
  float d = min(g_edge_dist.x, min(g_edge_dist.y, g_edge_dist.z));
  float line = 1.0 - smoothstep(0.5 * u_wire_width - 0.5, 0.5 * u_wire_width + 0.75, d);
  srgb = mix(srgb, u_wire_color, u_wire_opacity * g_wire_fade * line);
#endif
  frag_color = vec4(srgb + DitherNoise(gl_FragCoord.xy), u_opacity);
}
