#version 450 core
#include "self.glsl"
