// Every entry point of filament_style.glsl, then a line that does not compile (line 3).
#include "filament_style.glsl"
float broken() { return 1.0 +; }
