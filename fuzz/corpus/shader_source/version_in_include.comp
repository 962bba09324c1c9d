// a comment first
#version 450 core
#include "versioned.glsl"
