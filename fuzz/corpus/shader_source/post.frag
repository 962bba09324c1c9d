#version 450 core
// Exposure, tone mapping and gamma of the linear frame, texel for pixel.
#include "brdf/tonemap.glsl"

layout(location = 0) out vec4 o_display;
layout(binding = 0) uniform sampler2D u_linear;
uniform float u_exposure;
uniform int u_toneMapping;
uniform int u_gamma;

void main() {
  vec4 c = texelFetch(u_linear, ivec2(gl_FragCoord.xy), 0);
  o_display = vec4(displayColor(c.rgb, u_exposure, u_toneMapping, u_gamma), 1.0);
}
