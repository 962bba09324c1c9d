// Every entry point (valid_brdf.glsl), then macros that each use the one before twice: 2^22
// statements from a few hundred bytes (40 s and 4 GB in Mesa's preprocessor). Refused before the
// compiler sees it (gpu/macro_expansion.h).
#include "valid_brdf.glsl"
#define S0 x = sin(x);
#define S1 S0 S0
#define S2 S1 S1
#define S3 S2 S2
#define S4 S3 S3
#define S5 S4 S4
#define S6 S5 S5
#define S7 S6 S6
#define S8 S7 S7
#define S9 S8 S8
#define S10 S9 S9
#define S11 S10 S10
#define S12 S11 S11
#define S13 S12 S12
#define S14 S13 S13
#define S15 S14 S14
#define S16 S15 S15
#define S17 S16 S16
#define S18 S17 S17
#define S19 S18 S18
#define S20 S19 S19
#define S21 S20 S20
#define S22 S21 S21
float bomb(float x) { S22 return x; }
