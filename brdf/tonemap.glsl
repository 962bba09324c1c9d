// From linear radiance to the display: exposure, tone mapping, then the display's transfer
// function. Twin of reference/tonemap.h.

#ifndef PBRCHECK_TONEMAP_GLSL
#define PBRCHECK_TONEMAP_GLSL

const int TONE_MAPPING_NONE = 0;
const int TONE_MAPPING_REINHARD = 1;
const int TONE_MAPPING_ACES = 2;
const int TONE_MAPPING_PBR_NEUTRAL = 3;
const int GAMMA_NONE = 0;
const int GAMMA_SRGB = 1;
const int GAMMA_22 = 2;

// Reinhard et al. 2002, eq. 3, per channel.
vec3 toneMapReinhard(vec3 c) {
  return c / (vec3(1.0) + c);
}

// Narkowicz 2015, "ACES Filmic Tone Mapping Curve": a fit of the ACES RRT + ODT.
vec3 toneMapAces(vec3 x) {
  const float a = 2.51;
  const float b = 0.03;
  const float c = 2.43;
  const float d = 0.59;
  const float e = 0.14;
  return clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0, 1.0);
}

// Khronos PBR Neutral (Khronos 3D Commerce, 2024): hue-preserving, exact below 0.76.
vec3 toneMapPbrNeutral(vec3 color) {
  const float startCompression = 0.8 - 0.04;
  const float desaturation = 0.15;
  float x = min(color.r, min(color.g, color.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  color -= offset;
  float peak = max(color.r, max(color.g, color.b));
  if (peak < startCompression) return color;
  const float d = 1.0 - startCompression;
  float newPeak = 1.0 - d * d / (peak + d - startCompression);
  color *= newPeak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return mix(color, vec3(newPeak), g);
}

// IEC 61966-2-1 sRGB encoding of a linear value in [0, 1].
float encodeSrgb(float c) {
  c = clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}

vec3 encodeDisplay(vec3 c, int gamma) {
  if (gamma == GAMMA_SRGB) return vec3(encodeSrgb(c.r), encodeSrgb(c.g), encodeSrgb(c.b));
  if (gamma == GAMMA_22) return pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2));
  return clamp(c, 0.0, 1.0);
}

vec3 toneMap(vec3 c, int mapping) {
  if (mapping == TONE_MAPPING_REINHARD) return toneMapReinhard(c);
  if (mapping == TONE_MAPPING_ACES) return toneMapAces(c);
  if (mapping == TONE_MAPPING_PBR_NEUTRAL) return toneMapPbrNeutral(c);
  return c;
}

vec3 displayColor(vec3 linearColor, float exposure, int mapping, int gamma) {
  return encodeDisplay(toneMap(max(linearColor, vec3(0.0)) * exposure, mapping), gamma);
}

#endif  // PBRCHECK_TONEMAP_GLSL
