// One sweep configuration as the kernels read it (check/brdf_sample.h, std430, every member a
// vec4), and its material and light: the one place the GLSL side unpacks a sample. Included after
// "brdf/brdf.glsl" (MatProps, PointLight), which it does not include itself: a BRDF of a user's
// own need not guard against a second inclusion.

#ifndef PBRCHECK_SAMPLE_GLSL
#define PBRCHECK_SAMPLE_GLSL

struct Sample {
  vec4 N;
  vec4 V;
  vec4 L;
  vec4 color_roughness;        // rgb base colour, w perceptual roughness
  vec4 material;               // x metalness, y ambient occlusion, z opacity
  vec4 P;
  vec4 light_position_range;   // xyz position, w range
  vec4 light_color_intensity;  // rgb colour, w intensity
};

MatProps sampleMaterial(Sample s) {
  MatProps m;
  m.ambient_occlusion = s.material.y;
  m.opacity = s.material.z;
  m.metalness = s.material.x;
  m.roughness = s.color_roughness.w;
  m.emissive = vec3(0.0);
  m.color = s.color_roughness.rgb;
  return m;
}

PointLight sampleLight(Sample s) {
  PointLight light;
  light.position = s.light_position_range.xyz;
  light.range = s.light_position_range.w;
  light.color = s.light_color_intensity.rgb;
  light.intensity = s.light_color_intensity.w;
  return light;
}

// The invocation's configuration index: batches beyond 65535 work groups spread along y.
uint sampleIndex() {
  return gl_GlobalInvocationID.y * gl_NumWorkGroups.x * gl_WorkGroupSize.x +
         gl_GlobalInvocationID.x;
}

#endif  // PBRCHECK_SAMPLE_GLSL
