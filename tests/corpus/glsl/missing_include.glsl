// Includes a file that does not exist beside it.
#include "no_such_brdf_part.glsl"
