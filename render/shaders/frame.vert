#version 450 core
// Entities: world-space position, normal, uv and tangent; displacement along the normal by the
// height map times its scale, before anything downstream (V and L) sees the position.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec4 a_tangent;

uniform mat4 u_model;
uniform mat3 u_normalMatrix;
uniform mat4 u_viewProjection;
uniform bool u_displacement;
uniform float u_displacementScale;
layout(binding = 7) uniform sampler2D u_heightMap;

out vec3 v_worldPos;
out vec3 v_normal;
out vec2 v_uv;
out vec4 v_tangent;

invariant gl_Position;  // the check's depth pre-pass and its shading pass must rasterise alike

void main() {
  vec3 N = normalize(u_normalMatrix * a_normal);
  vec3 P = (u_model * vec4(a_position, 1.0)).xyz;
  if (u_displacement) P += N * (textureLod(u_heightMap, a_uv, 0.0).r * u_displacementScale);
  v_worldPos = P;
  v_normal = N;
  v_uv = a_uv;
  v_tangent = a_tangent.w != 0.0 ? vec4(mat3(u_model) * a_tangent.xyz, a_tangent.w) : vec4(0.0);
  gl_Position = u_viewProjection * vec4(P, 1.0);
}
