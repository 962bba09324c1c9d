#version 450 core
// The light's own mesh: a small emissive sphere in its colour.
layout(location = 0) out vec4 o_color;
uniform vec3 u_color;
void main() { o_color = vec4(u_color, 1.0); }
