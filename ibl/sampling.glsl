// GGX importance sampling over a sample sequence shared with the reference. Twin of
// reference/ggx_sampling.h.
//
// The sequence is Hammersley's (u_i = i / N, v_i = radical inverse of i) with cos and sin of
// phi_i = 2 pi v_i computed once in double (ibl/sample_sequence.h) and rounded to float: both sides
// read the same floats, and no shader trigonometry (whose precision OpenGL leaves open) enters.

#ifndef PBRCHECK_SAMPLING_GLSL
#define PBRCHECK_SAMPLING_GLSL

#ifndef PBR_SEQUENCE_BINDING
#define PBR_SEQUENCE_BINDING 5
#endif

// x = u, y = cos(phi), z = sin(phi)
layout(std430, binding = PBR_SEQUENCE_BINDING) readonly buffer SampleSequence { vec4 sequence[]; };

// A GGX half vector in tangent space (N = +z) by inverting the CDF of D(h) NoH in cos^2 theta
// (Walter et al. 2007 eqs. 35-36): cos^2 theta_h = (1 - u) / (1 + (alpha^2 - 1) u).
vec3 importanceSampleGGX(vec4 xi, float roughness) {
  float alpha = roughness * roughness;
  float a2 = alpha * alpha;
  float cos2 = (1.0 - xi.x) / (1.0 + (a2 - 1.0) * xi.x);
  float cosTheta = sqrt(cos2);
  float sinTheta = sqrt(max(1.0 - cos2, 0.0));
  return vec3(sinTheta * xi.y, sinTheta * xi.z, cosTheta);
}

// An orthonormal basis (T, B, N) around unit N: Duff et al. 2017, "Building an Orthonormal Basis,
// Revisited", without a singularity at the poles.
void tangentFrame(vec3 N, out vec3 T, out vec3 B) {
  float sign = N.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (sign + N.z);
  float b = N.x * N.y * a;
  T = vec3(1.0 + sign * N.x * N.x * a, sign * b, -sign * N.x);
  B = vec3(b, sign + N.y * N.y * a, -N.y);
}

#endif  // PBRCHECK_SAMPLING_GLSL
