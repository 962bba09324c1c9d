// pbrcheck BRDF gallery: Unreal Engine's BRDF.ush, in GLSL.
//
// Style imitated: Unreal Engine 4/5's shading library (Engine/Shaders/Private/BRDF.ush and
// ShadingModels.ush): HLSL idioms carried over as macros (saturate, rcp), Square()/Pow4()/Pow5()
// helpers, a2 = Pow4(Roughness) passed to D_GGX(a2, NoH) in the two-mad form
// (NoH a2 - NoH) NoH + 1, the visibility Vis = G / (4 NoL NoV) with its denominator cancelled,
// VoH for Fresnel written as Fc + (1 - Fc) SpecularColor, Diffuse_Lambert(), a BxDFContext
// struct of cosines, and the deferred point light's inverse-square falloff with Karis's
// squared radius mask.
// Learned from: public ports of BRDF.ush, e.g. FlaxEngine/FlaxEngine Source/Shaders/BRDF.hlsl
// (Vis_Schlick with k = Square(Roughness) * 0.5, Vis_SmithJointApprox, F_Schlick(SpecularColor,
// VoH)) and the "D_GGX(a2, NoH)" / "Vis_SmithJointApprox(a2, NoV, NoL)" ports found in public
// GitHub code, and Karis 2013, "Real Shading in Unreal Engine 4" (SIGGRAPH course notes, eq. 3,
// 4, 5, 9); Epic's own repository is not public. Written for pbrcheck in its own words, no code
// copied.
//
// Model claimed: --geometry smith-schlick-ibl --diffuse lambert --light windowed
//   --light-floor 1e-4 (min roughness 0.045, min NoV 1e-4). Vis_Schlick's k = sqrt(a2) / 2 =
//   alpha / 2 is the "IBL" Schlick-GGX of pbrcheck's model, not Karis's (r + 1)^2 / 8.
// What differs from Unreal to make it exact (Unreal's choices are kept in
// unreal_brdf_approx.glsl): Vis_Schlick instead of the default Vis_SmithJointApprox; f90 = 1
// instead of saturate(50 SpecularColor.g); the falloff over max(d^2, 1e-4) instead of d^2 + 1.
// Forms exercised: D with (NoH a2 - NoH) NoH + 1 and alpha^2 passed in; the Schlick-GGX
//   visibility 0.25 / (Vis_SchlickV Vis_SchlickL) with the 4 NoL NoV cancelled; Schlick as
//   Fc + (1 - Fc) f0 with Pow5 by products; the specular as (D * Vis) * F; the window from
//   DistSqr * InvRadius^2; saturate and rcp macros; D_GGX and F_Schlick renamed by the glue.
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/unreal_brdf.json --no-ibl

#define saturate(x) clamp(x, 0.0, 1.0)
#define rcp(x) (1.0 / (x))

const float PI = 3.1415926535897932;

float Square(float x) { return x * x; }
float Pow4(float x) { float xx = x * x; return xx * xx; }
float Pow5(float x) { float xx = x * x; return xx * xx * x; }

// The cosines one light's BxDF evaluation reads.
struct BxDFContext {
  float NoV;
  float NoL;
  float NoH;
  float VoH;
};

BxDFContext MakeBxDFContext(float NoV, float NoL, float NoH, float VoH) {
  BxDFContext Context;
  Context.NoV = NoV;
  Context.NoL = NoL;
  Context.NoH = NoH;
  Context.VoH = VoH;
  return Context;
}

vec3 Diffuse_Lambert(vec3 DiffuseColor) {
  return DiffuseColor * (1.0 / PI);
}

// GGX / Trowbridge-Reitz [Walter et al. 2007], a2 = alpha^2.
float D_GGX(float a2, float NoH) {
  float d = (NoH * a2 - NoH) * NoH + 1.0;  // 2 mad
  return a2 / (PI * d * d);                 // 4 mul, 1 rcp
}

// Schlick's G1 fitted to Smith-GGX, k = alpha / 2 [Schlick 1994, Karis 2013], as a visibility:
// the 4 NoL NoV of the microfacet denominator cancels against G's numerators.
float Vis_Schlick(float a2, float NoV, float NoL) {
  float k = sqrt(a2) * 0.5;
  float Vis_SchlickV = NoV * (1.0 - k) + k;
  float Vis_SchlickL = NoL * (1.0 - k) + k;
  return 0.25 / (Vis_SchlickV * Vis_SchlickL);
}

// [Schlick 1994], white at grazing angles.
vec3 F_Schlick(vec3 SpecularColor, float VoH) {
  float Fc = Pow5(1.0 - VoH);  // 1 sub, 3 mul
  return Fc + (1.0 - Fc) * SpecularColor;
}

// The specular lobe of the default lit shading model, with Vis_Schlick.
vec3 SpecularGGX(float Roughness, vec3 SpecularColor, BxDFContext Context) {
  float a2 = Pow4(Roughness);
  float D = D_GGX(a2, Context.NoH);
  float Vis = Vis_Schlick(a2, Context.NoV, Context.NoL);
  vec3 F = F_Schlick(SpecularColor, Context.VoH);
  return (D * Vis) * F;
}

// Inverse-square falloff with the radius mask Square(saturate(1 - Square(DistSqr / Radius^2)))
// [Karis 2013 eq. 9]; the 1 cm floor keeps a light on the surface finite.
float GetLocalLightAttenuation(float DistSqr, float InvRadius) {
  float LightRadiusMask = Square(saturate(1.0 - Square(DistSqr * Square(InvRadius))));
  return LightRadiusMask * rcp(max(DistSqr, 1e-4));
}
