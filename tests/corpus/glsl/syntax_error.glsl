// Every entry point (valid_brdf.glsl), then a line that does not compile (line 3).
#include "valid_brdf.glsl"
float broken(float x) { return x * ; }
