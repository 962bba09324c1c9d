// Environment storage and filtering, shared by the bake kernels (ibl/bake/) and the renderer.
// Twin of reference/cubemap.h and reference/cube_sampling.h.
//
// Every environment texel lives in one buffer, `envTexels` (rgb, w unused). Cube maps are
// padded pyramids: level l has faces of size size >> l, each stored with a one-texel border copied
// from the neighbouring faces, so that bilinear filtering never leaves a face (seamless). Faces
// follow OpenGL (GL 4.6 Table 8.19): 0 +X, 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z; texel (i, j) has its
// centre at s = (i + 0.5) / size, t = (j + 0.5) / size.
//
// Filtering is done here, with texel reads and float arithmetic, rather than by the texture unit,
// whose weight precision OpenGL leaves to the implementation: this way the double reference
// reproduces the filter exactly, and the same numbers come out on every GPU.

#ifndef PBRCHECK_CUBEMAP_GLSL
#define PBRCHECK_CUBEMAP_GLSL

#ifndef PBR_ENV_BINDING
#define PBR_ENV_BINDING 4
#endif

layout(std430, binding = PBR_ENV_BINDING) buffer EnvTexels { vec4 envTexels[]; };
// The same buffer, read through a texture buffer: on llvmpipe its fetches run 2.5 times faster
// than storage-buffer loads. Kernels write through envTexels and read through envTexel().
layout(binding = PBR_ENV_BINDING) uniform samplerBuffer envTexelsRead;
vec4 envTexel(int i) { return texelFetch(envTexelsRead, i); }

const float PBR_PI = 3.14159265358979;

struct CubePyramid {
  int offset;  // first texel of level 0 in envTexels
  int size;    // face size of level 0
  int levels;
};

// An equirectangular (latitude-longitude) image: u = 0.5 + atan(x, -z) / (2 pi), v = acos(y) / pi,
// so that the image centre looks along -Z and its top row is +Y.
struct EquirectImage {
  int offset;
  int width;
  int height;
};

// A 2D table (the split-sum LUT): texel (x, y) has its centre at ((x + 0.5) / width,
// (y + 0.5) / height).
struct Table2D {
  int offset;
  int width;
  int height;
};

// The first texel of `level`: offset + sum over l < level of 6 (size / 2^l + 2)^2, in closed
// form for size = 2^s: 6 ((4^(s+1) - 4^(s+1-level)) / 3 + 4 (2^(s+1) - 2^(s+1-level)) + 4 level).
int pyramidLevelOffset(CubePyramid p, int level) {
  int s = findMSB(p.size);
  int a = (1 << (2 * s + 2)) - (1 << (2 * (s - level) + 2));
  int b = (1 << (s + 1)) - (1 << (s + 1 - level));
  return p.offset + 6 * (a / 3 + 4 * b + 4 * level);
}

// The texel (-1, -1) of `face` at `level`: texel (i, j) is at this + (j + 1) padded + (i + 1).
int pyramidFaceBase(CubePyramid p, int level, int face) {
  int padded = (p.size >> level) + 2;
  return pyramidLevelOffset(p, level) + face * padded * padded;
}

// i, j in [-1, size >> level]: -1 and size >> level are the border.
int pyramidIndex(CubePyramid p, int level, int face, int i, int j) {
  int padded = (p.size >> level) + 2;
  return pyramidFaceBase(p, level, face) + (j + 1) * padded + (i + 1);
}

vec3 cubeFaceDirection(int face, float s, float t) {
  float sc = s * 2.0 - 1.0;
  float tc = t * 2.0 - 1.0;
  if (face == 0) return vec3(1.0, -tc, -sc);
  if (face == 1) return vec3(-1.0, -tc, sc);
  if (face == 2) return vec3(sc, 1.0, tc);
  if (face == 3) return vec3(sc, -1.0, -tc);
  if (face == 4) return vec3(sc, -tc, 1.0);
  return vec3(-sc, -tc, -1.0);
}

// The face r selects (major axis; ties: x before y before z) and its (s, t).
int cubeFaceCoordinates(vec3 r, out vec2 st) {
  vec3 a = abs(r);
  int face;
  float sc, tc, ma;
  if (a.x >= a.y && a.x >= a.z) {
    face = r.x >= 0.0 ? 0 : 1;
    ma = a.x;
    sc = face == 0 ? -r.z : r.z;
    tc = -r.y;
  } else if (a.y >= a.z) {
    face = r.y >= 0.0 ? 2 : 3;
    ma = a.y;
    sc = r.x;
    tc = face == 2 ? r.z : -r.z;
  } else {
    face = r.z >= 0.0 ? 4 : 5;
    ma = a.z;
    sc = face == 4 ? r.x : -r.x;
    tc = -r.y;
  }
  st = vec2((sc / ma + 1.0) * 0.5, (tc / ma + 1.0) * 0.5);
  return face;
}

// Unit direction through the centre of texel (i, j) of a face of size n.
vec3 cubeTexelDirection(int face, int i, int j, int n) {
  return normalize(cubeFaceDirection(face, (float(i) + 0.5) / float(n), (float(j) + 0.5) / float(n)));
}

vec3 pyramidTexel(CubePyramid p, int level, int face, int i, int j) {
  return envTexel(pyramidIndex(p, level, face, i, j)).rgb;
}

// Bilinear filtering of one level at (s, t) of `face`; the border supplies the neighbours.
vec3 pyramidBilinear(CubePyramid p, int level, int face, vec2 st) {
  int n = p.size >> level;
  vec2 xy = st * float(n) - 0.5;
  vec2 cell = floor(xy);
  vec2 w = xy - cell;
  ivec2 a = clamp(ivec2(cell), ivec2(-1), ivec2(n - 1));
  int padded = n + 2;
  int i00 = pyramidFaceBase(p, level, face) + (a.y + 1) * padded + (a.x + 1);
  vec3 t00 = envTexel(i00).rgb;
  vec3 t10 = envTexel(i00 + 1).rgb;
  vec3 t01 = envTexel(i00 + padded).rgb;
  vec3 t11 = envTexel(i00 + padded + 1).rgb;
  return mix(mix(t00, t10, w.x), mix(t01, t11, w.x), w.y);
}

// Trilinear filtering: bilinear in levels floor(lod) and floor(lod) + 1, mixed by the fraction.
// lod is clamped to [0, levels - 1].
vec3 pyramidTrilinear(CubePyramid p, vec3 dir, float lod) {
  vec2 st;
  int face = cubeFaceCoordinates(dir, st);
  float l = clamp(lod, 0.0, float(p.levels - 1));
  float l0 = floor(l);
  int level = int(l0);
  vec3 c0 = pyramidBilinear(p, level, face, st);
  if (level >= p.levels - 1) return c0;
  vec3 c1 = pyramidBilinear(p, level + 1, face, st);
  return mix(c0, c1, l - l0);
}

vec3 pyramidSampleLevel(CubePyramid p, vec3 dir, int level) {
  vec2 st;
  int face = cubeFaceCoordinates(dir, st);
  return pyramidBilinear(p, level, face, st);
}

// The neighbour texel that border texel (i, j) of `face` copies (see reference/cubemap.h).
ivec3 cubeBorderSource(int face, int i, int j, int n) {
  vec3 d = cubeFaceDirection(face, (float(i) + 0.5) / float(n), (float(j) + 0.5) / float(n));
  vec2 st;
  int f = cubeFaceCoordinates(d, st);
  ivec2 ij = clamp(ivec2(floor(st * float(n))), ivec2(0), ivec2(n - 1));
  return ivec3(f, ij);
}

// Bilinear filtering of an equirectangular image at direction d (unit): longitude wraps,
// latitude clamps to the first and last rows.
vec3 equirectTexel(EquirectImage e, int x, int y) {
  return envTexel(e.offset + y * e.width + x).rgb;
}

vec3 equirectBilinear(EquirectImage e, vec3 d) {
  float u = 0.5 + atan(d.x, -d.z) / (2.0 * PBR_PI);
  float v = acos(clamp(d.y, -1.0, 1.0)) / PBR_PI;
  vec2 xy = vec2(u * float(e.width), v * float(e.height)) - 0.5;
  vec2 cell = floor(xy);
  vec2 w = xy - cell;
  int x0 = int(cell.x);  // in [-1, width - 1]: -1 wraps to the last column
  int y0 = int(cell.y);
  int xa = x0 < 0 ? x0 + e.width : min(x0, e.width - 1);
  int xb = xa + 1 == e.width ? 0 : xa + 1;
  int ya = clamp(y0, 0, e.height - 1);
  int yb = clamp(y0 + 1, 0, e.height - 1);
  vec3 t00 = equirectTexel(e, xa, ya);
  vec3 t10 = equirectTexel(e, xb, ya);
  vec3 t01 = equirectTexel(e, xa, yb);
  vec3 t11 = equirectTexel(e, xb, yb);
  return mix(mix(t00, t10, w.x), mix(t01, t11, w.x), w.y);
}

// Bilinear filtering of a 2D table at (x, y) in [0, 1]^2, clamped to its edge texels.
vec2 table2DBilinear(Table2D t, vec2 coord) {
  vec2 xy = coord * vec2(float(t.width), float(t.height)) - 0.5;
  vec2 cell = floor(xy);
  vec2 w = xy - cell;
  ivec2 a = ivec2(cell);
  int x0 = clamp(a.x, 0, t.width - 1);
  int x1 = clamp(a.x + 1, 0, t.width - 1);
  int y0 = clamp(a.y, 0, t.height - 1);
  int y1 = clamp(a.y + 1, 0, t.height - 1);
  vec2 t00 = envTexel(t.offset + y0 * t.width + x0).xy;
  vec2 t10 = envTexel(t.offset + y0 * t.width + x1).xy;
  vec2 t01 = envTexel(t.offset + y1 * t.width + x0).xy;
  vec2 t11 = envTexel(t.offset + y1 * t.width + x1).xy;
  return mix(mix(t00, t10, w.x), mix(t01, t11, w.x), w.y);
}

#endif  // PBRCHECK_CUBEMAP_GLSL
