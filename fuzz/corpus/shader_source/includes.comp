#version 450 core
#include "nested.glsl"
#include "sub/inner.glsl"
#include <library.glsl>
#include "brdf/brdf.glsl"  // the override
/*
#include "missing.glsl"
*/
void main() {}
