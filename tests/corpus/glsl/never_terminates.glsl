// Compiles, defines every entry point, and does not finish in any useful time: D_GGX runs a loop
// of 60000 iterations of 1024 dependent sin() each, for every sample (6e10 sin() over a
// validate of 1000 samples). A loop alone would not do: llvmpipe ends a shader's loops after
// 65535 iterations in all, nested or not, so `while (true) {}` and nested loops end early.
// The kernel's D row calls this D_GGX; the other terms use valid_brdf.glsl's (renamed D_GGX_valid).
#define D_GGX D_GGX_valid
#include "valid_brdf.glsl"
#undef D_GGX

#define STEP acc = fract(acc * 1.618034 + sin(acc + NoH));
#define STEP8 STEP STEP STEP STEP STEP STEP STEP STEP
#define STEP64 STEP8 STEP8 STEP8 STEP8 STEP8 STEP8 STEP8 STEP8
#define STEP1024 STEP64 STEP64 STEP64 STEP64 STEP64 STEP64 STEP64 STEP64 \
                 STEP64 STEP64 STEP64 STEP64 STEP64 STEP64 STEP64 STEP64

float D_GGX(float NoH, float roughness) {
  float acc = roughness;
  for (int i = 0; i < 60000; ++i) {
    STEP1024
  }
  return D_GGX_valid(NoH, roughness) + 1e-30 * acc;
}
