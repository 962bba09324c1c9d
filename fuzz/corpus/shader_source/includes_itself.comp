#version 450 core
#include "fuzz.glsl"
