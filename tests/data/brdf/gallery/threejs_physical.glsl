// pbrcheck BRDF gallery: three.js's MeshPhysicalMaterial / MeshStandardMaterial lighting.
//
// Style imitated: three.js's WebGL shader chunks (bsdfs, lights_physical_pars_fragment,
// lights_pars_begin): `const in` parameters, pow2()/pow4() helpers, a saturate() macro,
// RECIPROCAL_PI, alpha passed first (D_GGX(alpha, dotNH), V_GGX_SmithCorrelated(alpha, dotNL,
// dotNV)), F_Schlick(f0, f90, dotVH), a PhysicalMaterial struct built from the inputs (with
// three's roughness floor of 0.0525), BRDF_GGX() that forms its own half vector, and the
// physically-correct point light falloff 1 / max(pow(d, decay), 0.01) times the squared window
// saturate(1 - (d / cutoff)^4)^2.
// Learned from: mrdoob/three.js src/renderers/shaders/ShaderChunk/bsdfs.glsl.js and
// lights_physical_pars_fragment.glsl.js (https://github.com/mrdoob/three.js); written for
// pbrcheck in its own words, no code copied.
//
// Model claimed: --geometry smith-ggx-height-correlated --diffuse lambert --light windowed
//   --light-floor 0.01 --min-roughness 0.0525 (min NoV 1e-4).
// What differs from three.js to make it exact (three.js's own Fresnel is kept in
// threejs_physical_approx.glsl): Schlick's (1 - dotVH)^5 by pow() instead of the spherical-
// Gaussian exp2 fit; dotNV is clamped below at 1e-4 where three.js saturates it to [0, 1]; the
// half vector falls back to the normal where l + v vanishes, as pbrcheck's contract does; EPSILON, the floor of gv + gl, is 1e-20 where
// three.js has 1e-6, which it reaches at grazing angles (NoV at its 1e-4 floor, NoL ~1e-4,
// roughness at 0.0525) and which then clamps the visibility (threejs_physical_approx.glsl
// keeps 1e-6).
// Forms exercised: Schlick as mix(f0, vec3(f90), fresnel) (three's f0 (1 - F) + f90 F);
//   D = RECIPROCAL_PI a2 / pow2(denom); the visibility with sqrt(a2 + (1 - a2) pow2(dotNV)) and
//   0.5 / max(gv + gl, EPSILON); the specular as F * (V * D); d^2 as pow(d, 2.0) with the 0.01
//   floor; the window by pow4(); saturate macro; D_GGX and F_Schlick renamed by the glue.
// Validate:
//   build/pbrcheck validate --brdf-map tests/data/brdf/gallery/threejs_physical.json --no-ibl

#define RECIPROCAL_PI 0.3183098861837907
#define EPSILON 1e-20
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
  float fresnel = pow( 1.0 - dotVH, 5.0 );
  return mix( f0, vec3( f90 ), fresnel );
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
