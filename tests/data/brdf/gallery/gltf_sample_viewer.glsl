// pbrcheck BRDF gallery: the Khronos glTF Sample Viewer's style.
//
// Style imitated: the glTF 2.0 metallic-roughness BRDF (spec Appendix B) as the Khronos Sample
// Viewer writes it: alphaRoughness passed to D and V, VdotH for the Fresnel term, a Fresnel-
// weighted Lambert lobe, a MaterialInfo struct filled from the material inputs, clamp() for
// every clamp, and the KHR_lights_punctual range window (not squared) over pow(d, 2).
// Learned from: KhronosGroup/glTF-Sample-Viewer source/Renderer/shaders/brdf.glsl,
// punctual.glsl and material_info.glsl (https://github.com/KhronosGroup/glTF-Sample-Viewer);
// written for pbrcheck in its own words, no code copied.
//
// Model claimed: --geometry smith-ggx-height-correlated --diffuse lambert-fresnel-weighted
//   --light khr-range --light-floor 0 (min roughness 0.045, min NoV 1e-4 by the glue).
// Forms exercised: Schlick as f0 + (f90 - f0) * pow(clamp(1 - VdotH, 0, 1), 5) with f90 = 1;
//   D = a2 / (pi f^2), f = (NdotH * NdotH) * (a2 - 1) + 1, alpha passed in; the height-correlated
//   visibility with sqrt(NdotV * NdotV * (1 - a2) + a2) and a positive-sum guard; the specular as
//   F * Vis * D; d^2 as pow(distance, 2.0); (1 - F) * (c_diff / pi); c_diff as
//   mix(baseColor, black, metallic) and f0 as mix(0.04, baseColor, metallic) from a struct.
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/gltf_sample_viewer.json --no-ibl

const float M_PI = 3.141592653589793;

// What the Sample Viewer collects about a surface before lighting it.
struct MaterialInfo {
  vec3 baseColor;
  float metallic;
  float perceptualRoughness;  // as authored, clamped to [0, 1]
  float alphaRoughness;       // perceptualRoughness squared
  vec3 f0;                    // reflectance at normal incidence
  vec3 f90;                   // reflectance at grazing incidence: white
  vec3 c_diff;                // the Lambert lobe's colour
  float specularWeight;       // KHR_materials_specular; 1 without the extension
};

// The metallic-roughness workflow: dielectrics reflect 4 % at normal incidence, metals their
// base colour, and metals have no diffuse lobe.
MaterialInfo getMetallicRoughnessInfo(vec3 baseColor, float metallic, float perceptualRoughness) {
  MaterialInfo info;
  info.baseColor = baseColor;
  info.metallic = clamp(metallic, 0.0, 1.0);
  info.perceptualRoughness = clamp(perceptualRoughness, 0.0, 1.0);
  info.alphaRoughness = info.perceptualRoughness * info.perceptualRoughness;
  info.f0 = mix(vec3(0.04), baseColor, info.metallic);
  info.f90 = vec3(1.0);
  info.c_diff = mix(baseColor, vec3(0.0), info.metallic);  // black for metals
  info.specularWeight = 1.0;
  return info;
}

// Schlick's Fresnel between f0 and f90.
vec3 F_Schlick(vec3 f0, vec3 f90, float VdotH) {
  return f0 + (f90 - f0) * pow(clamp(1.0 - VdotH, 0.0, 1.0), 5.0);
}

// Height-correlated Smith masking-shadowing for GGX, already divided by 4 NdotL NdotV
// (Heitz 2014): Vis = G / (4 NdotL NdotV).
float V_GGX(float NdotL, float NdotV, float alphaRoughness) {
  float a2 = alphaRoughness * alphaRoughness;
  float viewTerm = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
  float lightTerm = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
  float sum = viewTerm + lightTerm;
  if (sum > 0.0) {
    return 0.5 / sum;
  }
  return 0.0;
}

// Trowbridge-Reitz / GGX distribution of microfacet normals.
float D_GGX(float NdotH, float alphaRoughness) {
  float a2 = alphaRoughness * alphaRoughness;
  float f = (NdotH * NdotH) * (a2 - 1.0) + 1.0;
  return a2 / (M_PI * f * f);
}

// The diffuse lobe, weighted by what the specular layer does not reflect.
vec3 BRDF_lambertian(vec3 f0, vec3 f90, vec3 diffuseColor, float specularWeight, float VdotH) {
  return (1.0 - specularWeight * F_Schlick(f0, f90, VdotH)) * (diffuseColor / M_PI);
}

// The specular lobe F Vis D.
vec3 BRDF_specularGGX(vec3 f0, vec3 f90, float alphaRoughness, float specularWeight, float VdotH,
                      float NdotL, float NdotV, float NdotH) {
  vec3 F = F_Schlick(f0, f90, VdotH);
  float Vis = V_GGX(NdotL, NdotV, alphaRoughness);
  float D = D_GGX(NdotH, alphaRoughness);
  return specularWeight * F * Vis * D;
}

// KHR_lights_punctual: inverse-square falloff windowed to reach zero at the light's range; a
// range of zero or less means no window.
float getRangeAttenuation(float range, float distance) {
  if (range <= 0.0) {
    return 1.0 / pow(distance, 2.0);
  }
  return clamp(1.0 - pow(distance / range, 4.0), 0.0, 1.0) / pow(distance, 2.0);
}
