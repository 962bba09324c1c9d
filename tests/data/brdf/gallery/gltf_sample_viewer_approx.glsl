// pbrcheck BRDF gallery: the glTF Sample Viewer's BRDF lit by a directional light.
//
// The same file as gltf_sample_viewer.glsl (style, source, forms: see there), but its light
// intensity follows KHR_lights_punctual's light types as the Sample Viewer's getLighIntensity()
// does, and the mapping evaluates it for a directional light: no range window and no distance
// falloff, the attenuation is 1 at every distance.
// Its mapping claims --light directional, a model pbrcheck has: it passes. With --light
// khr-range it fails in pointLightAttenuation and shadePointLight; every BRDF row passes.
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/gltf_sample_viewer_approx.json --no-ibl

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

const int LightType_Directional = 0;
const int LightType_Point = 1;
const int LightType_Spot = 2;

// KHR_lights_punctual: inverse-square falloff windowed to reach zero at the light's range; a
// range of zero or less means no window.
float getRangeAttenuation(float range, float distance) {
  if (range <= 0.0) {
    return 1.0 / pow(distance, 2.0);
  }
  return clamp(1.0 - pow(distance / range, 4.0), 0.0, 1.0) / pow(distance, 2.0);
}

// The distance part of getLighIntensity(): directional lights have none; spot lights' cone
// attenuation is left out here.
float getLightAttenuation(int lightType, float range, float distance) {
  float rangeAttenuation = 1.0;
  if (lightType != LightType_Directional) {
    rangeAttenuation = getRangeAttenuation(range, distance);
  }
  return rangeAttenuation;
}
