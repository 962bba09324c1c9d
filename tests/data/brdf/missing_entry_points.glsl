// Only one of the entry points a BRDF file must define.
float D_GGX(float NoH, float roughness) { return 1.0; }
