// One configuration of the BRDF cross-check as the GPU kernel reads it, and what it writes back.
// std430 layouts of check/kernels/brdf_terms.comp; every member a vec4 so that C++ and GLSL agree
// without padding rules.
#pragma once

#include <glm/vec4.hpp>

namespace pbrcheck::check {

struct BrdfSample {
  glm::vec4 N;                      // xyz unit normal
  glm::vec4 V;                      // xyz unit direction towards the viewer
  glm::vec4 L;                      // xyz unit direction towards the light
  glm::vec4 color_roughness;        // rgb base colour (linear), w perceptual roughness
  glm::vec4 material;               // x metalness, y ambient occlusion, z opacity
  glm::vec4 P;                      // xyz shaded position
  glm::vec4 light_position_range;   // xyz light position (P + L * distance), w range
  glm::vec4 light_color_intensity;  // rgb colour, w intensity
};
static_assert(sizeof(BrdfSample) == 8 * 16);

struct BrdfGpuResult {
  glm::vec4 dots;           // NoL, NoV, NoH, LoH from computeSceneVectors(N, V, L)
  glm::vec4 H;              // xyz
  glm::vec4 R;              // xyz
  glm::vec4 f0;             // rgb computeF0
  glm::vec4 diffuse_color;  // rgb computeDiffuseColor
  glm::vec4 D_G;            // x D_GGX(NoH, roughness), y G_Smith(NoV, NoL, roughness)
  glm::vec4 F;              // rgb F_Schlick(LoH, f0)
  glm::vec4 specular;       // rgb specularBRDF(sv, mat)
  glm::vec4 diffuse;        // rgb diffuseBRDF(sv, mat)
  glm::vec4 light;          // x distance |light - P|, y pointLightAttenuation(distance, range)
  glm::vec4 light_in;       // rgb color * (intensity * attenuation)
  glm::vec4 direct;         // rgb computeDirect(sv, mat, light_in)
  glm::vec4 radiance;       // rgb shadePointLight(P, N, V, mat, light)
};
static_assert(sizeof(BrdfGpuResult) == 13 * 16);

}  // namespace pbrcheck::check
