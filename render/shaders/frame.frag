#version 450 core
// Entities: the material from its factors and maps, the normal map, then the lab's per-pixel model
// (getPixelColor in ibl/pixel_color.glsl). Compiled with PBRCHECK_RECORD it also stores its inputs and intermediate values per pixel
// for the pixel check (check/frame_check.h); the shading is the same code either way.
#ifdef PBRCHECK_RECORD
layout(early_fragment_tests) in;  // with the depth pre-pass: only the front-most fragment runs
#endif

#include "brdf/material_maps.glsl"
#include "brdf/normal_mapping.glsl"
#include "ibl/pixel_color.glsl"

in vec3 v_worldPos;
in vec3 v_normal;
in vec2 v_uv;
in vec4 v_tangent;

layout(location = 0) out vec4 o_color;

// Map bits, in scene::MapKind order.
const int MAP_ALBEDO = 1, MAP_NORMAL = 2, MAP_ROUGHNESS = 4, MAP_METALNESS = 8, MAP_AO = 16,
          MAP_EMISSIVE = 32, MAP_OPACITY = 64;

uniform int u_maps;
uniform ivec4 u_channels;  // channel of roughness, metalness, ao, opacity in their textures
uniform MaterialFactors u_factors;
layout(binding = 0) uniform sampler2D u_albedoMap;
layout(binding = 1) uniform sampler2D u_normalMap;
layout(binding = 2) uniform sampler2D u_roughnessMap;
layout(binding = 3) uniform sampler2D u_metalnessMap;
layout(binding = 5) uniform sampler2D u_aoMap;
layout(binding = 6) uniform sampler2D u_emissiveMap;
layout(binding = 8) uniform sampler2D u_opacityMap;

uniform vec3 u_cameraPosition;
uniform bool u_orthographic;
uniform vec3 u_viewDirection;  // orthographic: the direction the camera looks
uniform bool u_lightEnabled;
uniform PointLight u_light;
uniform IblEnvironment u_ibl;
uniform float u_envIntensity;

#ifdef PBRCHECK_RECORD
struct PixelRecord {
  vec4 position;    // xyz the shading position, w the draw index + 1
  vec4 normal;      // xyz the interpolated (unit) vertex normal, w front facing
  vec4 uv;          // uv, duv/dx
  vec4 duvdy;       // duv/dy, gl_FragCoord.z
  vec4 dpdx;
  vec4 dpdy;
  vec4 tangent;
  vec4 albedo;      // map texels: albedo rgb, roughness
  vec4 normalMap;   // normal map rgb, metalness
  vec4 emissiveMap; // emissive rgb, ao
  vec4 opacityMap;  // opacity
  vec4 shadingNormal;
  vec4 matColor;    // MatProps: color rgb, roughness
  vec4 matScalars;  // metalness, ao, opacity
  vec4 matEmissive;
  vec4 direct;
  vec4 ibl;
  vec4 color;       // the fragment's output (pre-blend)
};
layout(std430, binding = 2) writeonly buffer Records { PixelRecord records[]; };
uniform ivec4 u_recordRect;  // x0, y0, width, height of the pixels recorded
uniform int u_drawIndex;
#endif

float channel(vec4 texel, int c) { return c == 1 ? texel.g : c == 2 ? texel.b : c == 3 ? texel.a : texel.r; }

void main() {
  MapTexels t;
  t.albedo = (u_maps & MAP_ALBEDO) != 0 ? texture(u_albedoMap, v_uv).rgb : vec3(1.0);
  t.normal = (u_maps & MAP_NORMAL) != 0 ? texture(u_normalMap, v_uv).rgb : vec3(0.5, 0.5, 1.0);
  t.roughness = (u_maps & MAP_ROUGHNESS) != 0 ? channel(texture(u_roughnessMap, v_uv), u_channels.x) : 1.0;
  t.metalness = (u_maps & MAP_METALNESS) != 0 ? channel(texture(u_metalnessMap, v_uv), u_channels.y) : 1.0;
  t.ao = (u_maps & MAP_AO) != 0 ? channel(texture(u_aoMap, v_uv), u_channels.z) : 1.0;
  t.emissive = (u_maps & MAP_EMISSIVE) != 0 ? texture(u_emissiveMap, v_uv).rgb : vec3(1.0);
  t.opacity = (u_maps & MAP_OPACITY) != 0 ? channel(texture(u_opacityMap, v_uv), u_channels.w) : 1.0;
  MatProps mat = setupMaterial(u_factors, t);

  vec3 N = normalize(v_normal);
  if (!gl_FrontFacing) N = -N;
  SurfaceDerivatives d;
  d.dpdx = dFdx(v_worldPos);
  d.dpdy = dFdy(v_worldPos);
  d.duvdx = dFdx(v_uv);
  d.duvdy = dFdy(v_uv);
  vec3 Ns = (u_maps & MAP_NORMAL) != 0 ? perturbNormal(N, v_tangent, d, t.normal, u_factors.normal_scale) : N;

  vec3 V = u_orthographic ? -u_viewDirection : normalize(u_cameraPosition - v_worldPos);
  PixelLighting lit = getPixelColor(v_worldPos, Ns, V, mat, u_lightEnabled, u_light, u_ibl, u_envIntensity);
  o_color = lit.color;

#ifdef PBRCHECK_RECORD
  ivec2 p = ivec2(gl_FragCoord.xy) - u_recordRect.xy;
  if (p.x >= 0 && p.y >= 0 && p.x < u_recordRect.z && p.y < u_recordRect.w) {
    PixelRecord r;
    r.position = vec4(v_worldPos, float(u_drawIndex + 1));
    r.normal = vec4(N, gl_FrontFacing ? 1.0 : 0.0);
    r.uv = vec4(v_uv, d.duvdx);
    r.duvdy = vec4(d.duvdy, gl_FragCoord.z, 0.0);
    r.dpdx = vec4(d.dpdx, 0.0);
    r.dpdy = vec4(d.dpdy, 0.0);
    r.tangent = v_tangent;
    r.albedo = vec4(t.albedo, t.roughness);
    r.normalMap = vec4(t.normal, t.metalness);
    r.emissiveMap = vec4(t.emissive, t.ao);
    r.opacityMap = vec4(t.opacity, 0.0, 0.0, 0.0);
    r.shadingNormal = vec4(Ns, 0.0);
    r.matColor = vec4(mat.color, mat.roughness);
    r.matScalars = vec4(mat.metalness, mat.ambient_occlusion, mat.opacity, 0.0);
    r.matEmissive = vec4(mat.emissive, 0.0);
    r.direct = vec4(lit.direct, 0.0);
    r.ibl = vec4(lit.ibl, 0.0);
    r.color = o_color;
    records[p.y * u_recordRect.z + p.x] = r;
  }
#endif
}
