// A BRDF organised the way glTF viewers organise theirs, written for pbrcheck's tests: cosines
// passed in as NdotH, NdotL, NdotV, VdotH; the GGX distribution and the height-correlated
// visibility taking alpha (the squared perceptual roughness) rather than the roughness; Schlick's
// Fresnel with an explicit grazing reflectance f90; and the range window that KHR_lights_punctual
// recommends, not squared, over the plain inverse square of the distance.
//
// It defines none of pbrcheck's entry points: gltf_style.json maps them onto these functions, and
// the file is validated as it is (docs/BRING_YOUR_OWN_SHADER.md, "Validate a shader as it is
// written"):
//   pbrcheck validate --brdf-map tests/data/brdf/gltf_style.json --no-ibl

const float GLTF_PI = 3.141592653589793;

// Reflectance at normal incidence in the metallic-roughness model: 4% for dielectrics.
vec3 specularColor(vec3 baseColor, float metallic) {
  return mix(vec3(0.04), baseColor, metallic);
}

// Trowbridge-Reitz (GGX) distribution of normals.
float D_GGX(float NdotH, float alphaRoughness) {
  float a2 = alphaRoughness * alphaRoughness;
  float t = NdotH * NdotH * (a2 - 1.0) + 1.0;
  return a2 / (GLTF_PI * t * t);
}

// Smith's height-correlated masking-shadowing with the microfacet BRDF's 1 / (4 NdotL NdotV)
// folded in: the visibility. A vanishing sum (both cosines 0) gives 0.
float V_GGX(float NdotL, float NdotV, float alphaRoughness) {
  float a2 = alphaRoughness * alphaRoughness;
  float viewTerm = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
  float lightTerm = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
  float sum = viewTerm + lightTerm;
  return sum > 0.0 ? 0.5 / sum : 0.0;
}

// Schlick's interpolation from f0 at normal incidence to f90 at grazing incidence.
vec3 F_Schlick(vec3 f0, vec3 f90, float VdotH) {
  float m = clamp(1.0 - VdotH, 0.0, 1.0);
  return f0 + (f90 - f0) * pow(m, 5.0);
}

// A punctual light's falloff: 1 / d^2 inside a window that reaches 0 at `range`; a range of 0
// or less means no range.
float rangeAttenuation(float range, float distance) {
  if (range <= 0.0) return 1.0 / (distance * distance);
  float ratio = distance / range;
  float ratio2 = ratio * ratio;
  float window = clamp(1.0 - ratio2 * ratio2, 0.0, 1.0);
  return window / (distance * distance);
}
