// pbrcheck BRDF gallery: Unreal Engine's BRDF.ush, with Unreal's default choices.
//
// The same file as unreal_brdf.glsl (style, source, forms: see there), but with what Unreal's
// default lit shading model actually uses:
//   - Vis_SmithJointApprox: Hammon-style linear fit of the height-correlated Smith visibility,
//     0.5 / (NoL (NoV (1 - a) + a) + NoV (NoL (1 - a) + a)), a = alpha;
//   - F_Schlick with f90 = saturate(50 SpecularColor.g) ("anything below 2 % is shadowing");
//   - the inverse-square falloff over DistSqr + 1 (Karis 2013 eq. 9), not max(DistSqr, floor).
// The mapping claims the model Vis_SmithJointApprox approximates (smith-ggx-height-correlated).
// Its mapping claims --f90 unreal and declares V (the fit, 0.29 relative) and attenuation
// (d^2 + 1: finite at the light, where 1 / d^2 is not; up to 1.0 relative) approximations of the
// model; every other row is checked exactly around the shader's own V and falloff. Without the
// declaration it fails in G_Smith, pointLightAttenuation and every composed row.
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/unreal_brdf_approx.json --no-ibl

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

// Approximation of the joint (height-correlated) Smith term for GGX [Heitz 2014]: the square
// roots replaced by their linear interpolation in a.
float Vis_SmithJointApprox(float a2, float NoV, float NoL) {
  float a = sqrt(a2);
  float Vis_SmithV = NoL * (NoV * (1.0 - a) + a);
  float Vis_SmithL = NoV * (NoL * (1.0 - a) + a);
  return 0.5 * rcp(Vis_SmithV + Vis_SmithL);
}

// [Schlick 1994]; anything less than 2 % reflectance is physically impossible and is instead
// taken as pre-baked micro-occlusion: f90 follows the green channel of f0.
vec3 F_Schlick(vec3 SpecularColor, float VoH) {
  float Fc = Pow5(1.0 - VoH);  // 1 sub, 3 mul
  return saturate(50.0 * SpecularColor.g) * Fc + (1.0 - Fc) * SpecularColor;
}

// The specular lobe of the default lit shading model.
vec3 SpecularGGX(float Roughness, vec3 SpecularColor, BxDFContext Context) {
  float a2 = Pow4(Roughness);
  float D = D_GGX(a2, Context.NoH);
  float Vis = Vis_SmithJointApprox(a2, Context.NoV, Context.NoL);
  vec3 F = F_Schlick(SpecularColor, Context.VoH);
  return (D * Vis) * F;
}

// Inverse-square falloff with the radius mask Square(saturate(1 - Square(DistSqr / Radius^2)))
// [Karis 2013 eq. 9]; the + 1 keeps a light on the surface finite.
float GetLocalLightAttenuation(float DistSqr, float InvRadius) {
  float LightRadiusMask = Square(saturate(1.0 - Square(DistSqr * Square(InvRadius))));
  return LightRadiusMask * rcp(DistSqr + 1.0);
}
