// Includes itself.
#include "include_cycle.glsl"
