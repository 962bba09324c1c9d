// pbrcheck BRDF gallery: three.js's physical material, with three.js's own Fresnel and guards.
//
// The same file as threejs_physical.glsl (style, source, forms: see there), but with what
// three.js actually ships:
//   - Schlick's (1 - dotVH)^5 replaced by the spherical-Gaussian fit
//     exp2((-5.55473 dotVH - 6.98316) dotVH) that Karis 2013 presented (three.js F_Schlick,
//     bsdfs.glsl.js), blended as f0 (1 - fresnel) + f90 fresnel;
//   - EPSILON = 1e-6 as the floor of gv + gl in V_GGX_SmithCorrelated, which is reached at
//     grazing angles (NoV at its floor, NoL ~1e-4, roughness 0.0525) and then clamps V.
// The mapping declares both as approximations of the model ("approximations"): F_Schlick,
// G_Smith and V_Smith are accuracy measurements against the exact model (the fit is within
// 3.8e-3 of (1 - x)^5; the floor halves V at the most grazing configurations), and every other
// row is checked exactly around the shader's own F and V. Without the declaration it fails in
// F_Schlick, G_Smith and every row built on them.
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/threejs_physical_approx.json --no-ibl

#define RECIPROCAL_PI 0.3183098861837907
#define EPSILON 1e-6
#define saturate( a ) clamp( a, 0.0, 1.0 )

const float MIN_DOT_NV = 1e-4;

float pow2( const in float x ) { return x * x; }
float pow4( const in float x ) { float x2 = x * x; return x2 * x2; }

struct PhysicalMaterial {
  vec3 diffuseColor;
  float roughness;      // perceptual; three squares it inside BRDF_GGX
  vec3 specularColor;   // f0
  float specularF90;
};

// lights_physical_fragment: the standard material's inputs become a PhysicalMaterial.
PhysicalMaterial makePhysicalMaterial( const in vec3 diffuse, const in float metalnessFactor,
                                       const in float roughnessFactor ) {
  PhysicalMaterial material;
  material.diffuseColor = diffuse * ( 1.0 - metalnessFactor );
  material.roughness = max( roughnessFactor, 0.0525 );  // the base mip of a 256 PMREM
  material.roughness = min( material.roughness, 1.0 );
  material.specularColor = mix( vec3( 0.04 ), diffuse, metalnessFactor );
  material.specularF90 = 1.0;
  return material;
}

vec3 BRDF_Lambert( const in vec3 diffuseColor ) {
  return RECIPROCAL_PI * diffuseColor;
}

vec3 F_Schlick( const in vec3 f0, const in float f90, const in float dotVH ) {
  // Optimised variant presented by Epic at SIGGRAPH 2013: a spherical-Gaussian fit.
  float fresnel = exp2( ( - 5.55473 * dotVH - 6.98316 ) * dotVH );
  return f0 * ( 1.0 - fresnel ) + ( f90 * fresnel );
}

// Heitz 2014 height-correlated Smith visibility (Frostbite's "moving to PBR" listing 2).
// Note the crossed dotNL / dotNV: it is the correlated form, not a typo.
float V_GGX_SmithCorrelated( const in float alpha, const in float dotNL, const in float dotNV ) {
  float a2 = pow2( alpha );
  float gv = dotNL * sqrt( a2 + ( 1.0 - a2 ) * pow2( dotNV ) );
  float gl = dotNV * sqrt( a2 + ( 1.0 - a2 ) * pow2( dotNL ) );
  return 0.5 / max( gv + gl, EPSILON );
}

// Walter et al. 2007 eq. 33; alpha is the Disney/UE4 roughness squared.
float D_GGX( const in float alpha, const in float dotNH ) {
  float a2 = pow2( alpha );
  float denom = pow2( dotNH ) * ( a2 - 1.0 ) + 1.0;  // never 0 for alpha > 0
  return RECIPROCAL_PI * a2 / pow2( denom );
}

// GGX distribution, Schlick Fresnel, correlated Smith visibility.
vec3 BRDF_GGX( const in vec3 lightDir, const in vec3 viewDir, const in vec3 normal,
               const in PhysicalMaterial material ) {
  vec3 f0 = material.specularColor;
  float f90 = material.specularF90;
  float alpha = pow2( material.roughness );

  vec3 halfSum = lightDir + viewDir;
  vec3 halfDir = dot( halfSum, halfSum ) > 1e-12 ? normalize( halfSum ) : normal;

  float dotNL = saturate( dot( normal, lightDir ) );
  float dotNV = clamp( dot( normal, viewDir ), MIN_DOT_NV, 1.0 );
  float dotNH = saturate( dot( normal, halfDir ) );
  float dotVH = saturate( dot( viewDir, halfDir ) );

  vec3 F = F_Schlick( f0, f90, dotVH );
  float V = V_GGX_SmithCorrelated( alpha, dotNL, dotNV );
  float D = D_GGX( alpha, dotNH );
  return F * ( V * D );
}

// Physically correct punctual light falloff: inverse power law with a smooth cutoff window.
float getDistanceAttenuation( const in float lightDistance, const in float cutoffDistance,
                              const in float decayExponent ) {
  float distanceFalloff = 1.0 / max( pow( lightDistance, decayExponent ), 0.01 );
  if ( cutoffDistance > 0.0 ) {
    distanceFalloff *= pow2( saturate( 1.0 - pow4( lightDistance / cutoffDistance ) ) );
  }
  return distanceFalloff;
}
