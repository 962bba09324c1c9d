// pbrcheck BRDF gallery: Godot 4's clustered forward renderer, with Godot's own terms.
//
// The same file as godot_forward.glsl (style, source, forms: see there), but with what Godot's
// light_compute() uses by default:
//   - V_GGX = 0.5 / mix(2 NdotL NdotV, NdotL + NdotV, alpha): Hammon 2017's fit of the
//     height-correlated visibility, not the visibility itself;
//   - Burley's diffuse (DIFFUSE_BURLEY, the default diffuse mode), FD90 - 1 =
//     2 cLdotH^2 roughness - 0.5;
//   - f90 = clamp(dot(f0, vec3(50.0 * 0.33)), metallic, 1.0) for the specular Fresnel.
// Its mapping claims --diffuse burley and declares V (Hammon's fit, 0.29 relative) and the
// specular lobe (the fit and the metallic-floored f90, 0.33 relative) approximations of the
// model; every other row is checked exactly around them. Without the declaration it fails in
// G_Smith and every composed row.
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/godot_forward_approx.json --no-ibl

#define M_PI 3.14159265359

float D_GGX(float cos_theta_m, float alpha) {
  float a = cos_theta_m * alpha;
  float k = alpha / (1.0 - cos_theta_m * cos_theta_m + a * a);
  return k * k * (1.0 / M_PI);
}

// Hammon 2017, "PBR Diffuse Lighting for GGX+Smith Microsurfaces": a cheap fit of the
// height-correlated visibility.
float V_GGX(float NdotL, float NdotV, float alpha) {
  return 0.5 / mix(2.0 * NdotL * NdotV, NdotL + NdotV, alpha);
}

float SchlickFresnel(float u) {
  float m = 1.0 - u;
  float m2 = m * m;
  return m2 * m2 * m;  // pow(m, 5)
}

// Reflectance at normal incidence: dielectrics 0.16 specular^2 (0.04 at the default 0.5).
vec3 F0(float metallic, float specular, vec3 albedo) {
  float dielectric = 0.16 * specular * specular;
  return mix(vec3(dielectric), albedo, vec3(metallic));
}

// The specular BRDF, premultiplied by cNdotL as light_compute() accumulates it.
vec3 specular_schlick_ggx_NL(vec3 f0, float metallic, float cNdotL, float cNdotV, float cNdotH,
                             float cLdotH, float roughness) {
  float alpha_ggx = roughness * roughness;
  float D = D_GGX(cNdotH, alpha_ggx);
  float G = V_GGX(cNdotL, cNdotV, alpha_ggx);
  float cLdotH5 = SchlickFresnel(cLdotH);
  float f90 = clamp(dot(f0, vec3(50.0 * 0.33)), metallic, 1.0);
  vec3 F = f0 + (f90 - f0) * cLdotH5;
  return cNdotL * D * F * G;
}

// The same lobe without the cosine, as a BRDF value.
vec3 specular_schlick_ggx(vec3 f0, float metallic, float cNdotL, float cNdotV, float cNdotH,
                          float cLdotH, float roughness) {
  float alpha_ggx = roughness * roughness;
  float D = D_GGX(cNdotH, alpha_ggx);
  float G = V_GGX(cNdotL, cNdotV, alpha_ggx);
  float cLdotH5 = SchlickFresnel(cLdotH);
  float f90 = clamp(dot(f0, vec3(50.0 * 0.33)), metallic, 1.0);
  vec3 F = f0 + (f90 - f0) * cLdotH5;
  return D * F * G;
}

// Burley's diffuse, premultiplied by cNdotL; the albedo is applied when the light is composited.
float diffuse_burley_NL(float cNdotL, float cNdotV, float cLdotH, float roughness) {
  float FD90_minus_1 = 2.0 * cLdotH * cLdotH * roughness - 0.5;
  float FdV = 1.0 + FD90_minus_1 * SchlickFresnel(cNdotV);
  float FdL = 1.0 + FD90_minus_1 * SchlickFresnel(cNdotL);
  return (1.0 / M_PI) * FdV * FdL * cNdotL;
}

// The same lobe without the cosine, as a BRDF value.
float diffuse_burley(float cNdotL, float cNdotV, float cLdotH, float roughness) {
  float FD90_minus_1 = 2.0 * cLdotH * cLdotH * roughness - 0.5;
  float FdV = 1.0 + FD90_minus_1 * SchlickFresnel(cNdotV);
  float FdL = 1.0 + FD90_minus_1 * SchlickFresnel(cNdotL);
  return (1.0 / M_PI) * FdV * FdL;
}

float get_omni_attenuation(float distance, float inv_range, float decay) {
  float nd = distance * inv_range;
  nd *= nd;
  nd *= nd;  // nd^4
  nd = max(1.0 - nd, 0.0);
  nd *= nd;  // nd^2
  return nd * pow(max(distance, 0.0001), -decay);
}
