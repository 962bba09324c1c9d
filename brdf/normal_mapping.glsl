// Normal mapping: the shading normal from a tangent-space normal map. Twin of
// reference/normal_mapping.h.
//
// Maps follow the OpenGL / glTF convention: x along +u, y "up" in the image (towards decreasing v,
// since v grows down the image as in glTF), z out of the surface, stored (n + 1) / 2. The frame is
// the vertex tangent where the mesh has one (glTF TANGENT: B = cross(N, T) w), otherwise the
// cotangent frame of the screen-space derivatives of position and uv (Schuler 2013, "Followup:
// Normal Mapping Without Precomputed Tangents"), whose B is d p / d v and so is negated here.

#ifndef PBRCHECK_NORMAL_MAPPING_GLSL
#define PBRCHECK_NORMAL_MAPPING_GLSL

// The derivatives a fragment's cotangent frame needs (dFdx, dFdy of position and uv).
struct SurfaceDerivatives {
  vec3 dpdx;
  vec3 dpdy;
  vec2 duvdx;
  vec2 duvdy;
};

// Schuler 2013: T ~ d p / d u and B ~ d p / d v solved from the screen-space derivatives, scaled
// together so that the larger has unit length (keeps the map's proportions on stretched uvs).
mat3 cotangentFrame(vec3 N, SurfaceDerivatives d) {
  vec3 dp2perp = cross(d.dpdy, N);
  vec3 dp1perp = cross(N, d.dpdx);
  vec3 T = dp2perp * d.duvdx.x + dp1perp * d.duvdy.x;
  vec3 B = dp2perp * d.duvdx.y + dp1perp * d.duvdy.y;
  float invmax = inversesqrt(max(max(dot(T, T), dot(B, B)), 1e-30));
  return mat3(T * invmax, -B * invmax, N);
}

mat3 tangentFrame(vec3 N, vec4 tangent) {
  vec3 T = normalize(tangent.xyz - N * dot(N, tangent.xyz));
  vec3 B = cross(N, T) * tangent.w;
  return mat3(T, B, N);
}

// The shading normal: N perturbed by the map texel (n + 1) / 2, its xy scaled by `scale`. N is
// the interpolated vertex normal, unit length.
vec3 perturbNormal(vec3 N, vec4 tangent, SurfaceDerivatives d, vec3 mapTexel, float scale) {
  vec3 n = mapTexel * 2.0 - 1.0;
  n.xy *= scale;
  mat3 TBN = tangent.w != 0.0 ? tangentFrame(N, tangent) : cotangentFrame(N, d);
  return normalize(TBN * n);
}

#endif  // PBRCHECK_NORMAL_MAPPING_GLSL
