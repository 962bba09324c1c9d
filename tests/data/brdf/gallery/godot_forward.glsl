// pbrcheck BRDF gallery: Godot 4's clustered forward renderer.
//
// Style imitated: Godot 4's scene_forward_lights_inc.glsl / scene_forward_clustered: snake_case
// names, M_PI as a #define, D_GGX(cos_theta_m, alpha) in the rearranged
// k = alpha / (1 - cos^2 + (cos alpha)^2) form, SchlickFresnel(u) as products, F0(metallic,
// specular, albedo) with the dielectric 0.16 specular^2, light_compute()'s clamped cosines
// (cNdotL, cNdotV = max(NdotV, 1e-4), cNdotH, cLdotH), BRDFs premultiplied by NdotL (the "_NL"
// terms), F = f0 + (f90 - f0) cLdotH5, the default diffuse mode DIFFUSE_BURLEY (Burley 2012 with
// the perceptual roughness, its FD90 - 1 computed as one expression), and
// get_omni_attenuation(distance, inv_range, decay) with its squared window and
// pow(max(distance, 0.0001), -decay).
// Learned from: godotengine/godot servers/rendering/renderer_rd/shaders/
// scene_forward_lights_inc.glsl (https://github.com/godotengine/godot); written for pbrcheck in
// its own words, no code copied.
//
// Model claimed: --geometry smith-ggx-height-correlated --diffuse burley --light windowed
//   --light-floor 1e-8 (Godot floors the distance at 1e-4, so d^2 at 1e-8; min roughness
//   0.045, min NoV 1e-4).
// What differs from Godot to make it exact (Godot's own choices are kept in
// godot_forward_approx.glsl): V_GGX is the exact height-correlated visibility instead of
// Hammon's mix(2 NdotL NdotV, NdotL + NdotV, alpha) fit; f90 = 1 instead of
// clamp(dot(f0, 50 * 0.33), metallic, 1). The diffuse lobe is Godot's default, Burley's.
// Forms exercised: D by the k form with alpha passed in; the visibility with
//   sqrt(NdotV * NdotV * (1 - a2) + a2); Schlick as f0 + (f90 - f0) * m^5 by products; Burley's
//   scatters as 1 + (fd90 - 1) m^5 with fd90 - 1 = 2 LdotH^2 r - 0.5, their product as
//   (1 / pi) * view * light; the window by repeated squaring of distance * inv_range; the
//   inverse square as
//   pow(max(d, 1e-4), -2.0); clamps with max/clamp; D_GGX renamed by the glue.
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/godot_forward.json --no-ibl

#define M_PI 3.14159265359

float D_GGX(float cos_theta_m, float alpha) {
  float a = cos_theta_m * alpha;
  float k = alpha / (1.0 - cos_theta_m * cos_theta_m + a * a);
  return k * k * (1.0 / M_PI);
}

// Height-correlated Smith-GGX visibility (Heitz 2014), already over 4 NdotL NdotV.
float V_GGX(float NdotL, float NdotV, float alpha) {
  float alpha2 = alpha * alpha;
  float lambda_v = NdotL * sqrt(NdotV * NdotV * (1.0 - alpha2) + alpha2);
  float lambda_l = NdotV * sqrt(NdotL * NdotL * (1.0 - alpha2) + alpha2);
  return 0.5 / (lambda_v + lambda_l);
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
vec3 specular_schlick_ggx_NL(vec3 f0, float cNdotL, float cNdotV, float cNdotH, float cLdotH,
                             float roughness) {
  float alpha_ggx = roughness * roughness;
  float D = D_GGX(cNdotH, alpha_ggx);
  float G = V_GGX(cNdotL, cNdotV, alpha_ggx);
  float cLdotH5 = SchlickFresnel(cLdotH);
  float f90 = 1.0;
  vec3 F = f0 + (f90 - f0) * cLdotH5;
  return cNdotL * D * F * G;
}

// Burley's diffuse with the perceptual roughness, Godot's default DIFFUSE_BURLEY: rough surfaces
// brighten towards grazing (fd90 > 1), smooth ones darken (fd90 down to 0.5). It takes
// light_compute()'s clamped cosines as the specular lobe does, and returns the BRDF value:
// light_compute() multiplies it by cNdotL into diffuse_brdf_NL, and the albedo is applied when
// the light is composited.
float diffuse_burley(float cNdotL, float cNdotV, float cNdotH, float cLdotH, float roughness) {
  float fd90_minus_1 = 2.0 * cLdotH * cLdotH * roughness - 0.5;
  float light_scatter = 1.0 + fd90_minus_1 * SchlickFresnel(cNdotL);
  float view_scatter = 1.0 + fd90_minus_1 * SchlickFresnel(cNdotV);
  return (1.0 / M_PI) * view_scatter * light_scatter;
}

float get_omni_attenuation(float distance, float inv_range, float decay) {
  float nd = distance * inv_range;
  nd *= nd;
  nd *= nd;  // nd^4
  nd = max(1.0 - nd, 0.0);
  nd *= nd;  // nd^2
  return nd * pow(max(distance, 0.0001), -decay);
}
