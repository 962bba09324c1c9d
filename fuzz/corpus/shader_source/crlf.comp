#version 450 core
#include "common.glsl"
void main() {}
