#version 450 core
// The environment behind everything: level 0 of the prefiltered pyramid (the source itself) in
// the direction through each pixel. Records like frame.frag, with draw index 0.
#include "ibl/ibl.glsl"

layout(location = 0) out vec4 o_color;
uniform mat4 u_inverseViewProjection;
uniform IblEnvironment u_ibl;
uniform float u_envIntensity;
uniform vec2 u_viewport;

#ifdef PBRCHECK_RECORD
struct SkyRecord {
  vec4 direction;  // xyz the ray direction (unit), w = 0: background
  vec4 color;
};
layout(std430, binding = 3) writeonly buffer SkyRecords { SkyRecord skyRecords[]; };
uniform ivec4 u_recordRect;
#endif

// The ray through pixel centre `fragCoord`: from the near plane to the far plane.
vec3 rayDirection(vec2 fragCoord) {
  vec2 ndc = fragCoord / u_viewport * 2.0 - 1.0;
  vec4 nearPoint = u_inverseViewProjection * vec4(ndc, -1.0, 1.0);
  vec4 farPoint = u_inverseViewProjection * vec4(ndc, 1.0, 1.0);
  return normalize(farPoint.xyz / farPoint.w - nearPoint.xyz / nearPoint.w);
}

void main() {
  vec3 dir = rayDirection(gl_FragCoord.xy);
  o_color = vec4(pyramidSampleLevel(u_ibl.prefiltered, dir, 0) * u_envIntensity, 1.0);
#ifdef PBRCHECK_RECORD
  ivec2 p = ivec2(gl_FragCoord.xy) - u_recordRect.xy;
  if (p.x >= 0 && p.y >= 0 && p.x < u_recordRect.z && p.y < u_recordRect.w)
    skyRecords[p.y * u_recordRect.z + p.x] = SkyRecord(vec4(dir, 0.0), o_color);
#endif
}
