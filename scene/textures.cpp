#include "scene/textures.h"

#include <OpenImageIO/imageio.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <tbb/parallel_for.h>

#include "io/error.h"
#include "util/memo.h"

namespace pbrcheck::scene {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = std::numbers::pi;

// --- The stones ----------------------------------------------------------------------------
//
// A staggered brick layout of kRows rows (v) by kColumns stones around (u), every other row
// shifted by half a stone. A stone covers kStoneSize of its cell each way, the rest is mortar; at
// the sphere's equator a cell is square (2 pi / 16 = pi / 8 of arc).

constexpr int kRows = 8, kColumns = 16;
constexpr double kStoneSize = 0.9;
constexpr glm::dvec3 kGlow(1.0, 0.45, 0.12);  // the emissive map's mortar (linear)
constexpr double kMortarOpacity = 0.35;

// Salts of the per-stone (and noise lattice) hashes, one per property.
constexpr uint32_t kPeakSalt = 1, kRoughnessSalt = 2, kColourSalt = 3, kShadeSalt = 4,
                   kNoiseSalt = 5;

// A deterministic hash of (a, b, salt) in [0, 1): Wellons' lowbias32 of the three combined.
double hash(int a, int b, uint32_t salt) {
  uint32_t x = static_cast<uint32_t>(a) * 0x9E3779B1u ^ static_cast<uint32_t>(b) * 0x85EBCA77u ^
               salt * 0xC2B2AE3Du;
  x ^= x >> 16;
  x *= 0x7FEB352Du;
  x ^= x >> 15;
  x *= 0x846CA68Bu;
  x ^= x >> 16;
  return x / 4294967296.0;
}

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Where a point falls: its cell, and its place in the cell's stone.
struct StonePoint {
  int row = 0, column = 0;  // column in [0, kColumns)
  double p = 0.0, q = 0.0;  // along u and v, -1 .. 1 across the stone, beyond in the mortar

  // 1 - p^4 - q^4: positive on the stone (a rounded square), 1 at its centre.
  double shape() const { return 1.0 - p * p * p * p - q * q * q * q; }
};

// Any (u, v): u wraps around, and rows continue beyond v = 0 and 1.
StonePoint locate(double u, double v) {
  StonePoint s;
  const double y = v * kRows;
  s.row = static_cast<int>(std::floor(y));
  const double x = u * kColumns - ((s.row & 1) ? 0.5 : 0.0);
  const double fx = std::floor(x);
  s.column = (static_cast<int>(fx) % kColumns + kColumns) % kColumns;
  s.p = (x - fx - 0.5) * 2.0 / kStoneSize;
  s.q = (y - s.row - 0.5) * 2.0 / kStoneSize;
  return s;
}

// Every third stone, counted row by row, is metal.
bool isMetal(const StonePoint& s) { return (s.row * kColumns + s.column) % 3 == 0; }

// The height field in [0, 1): a smooth dome per stone (smoothstep of its shape, so that it meets
// the mortar with zero slope), its peak 0.7 .. 1 varying by stone; 0 in the mortar.
double stoneHeight(double u, double v) {
  const StonePoint s = locate(u, v);
  return (0.7 + 0.3 * hash(s.row, s.column, kPeakSalt)) * smoothstep(0.0, 1.0, s.shape());
}

// --- Texels --------------------------------------------------------------------------------

struct Grid {
  int width = 0, height = 0;
  double u(int x) const { return (x + 0.5) / width; }
  double v(int y) const { return (y + 0.5) / height; }
};

// How much of texel `s` the stone covers, anti-aliased over one texel: its signed distance to the
// stone's edge, in texels, to first order (shape / |grad shape|), on a ramp one texel wide.
double coverage(const StonePoint& s, const Grid& g) {
  const double dp = 2.0 * kColumns / (kStoneSize * g.width);  // d p / d x per texel
  const double dq = 2.0 * kRows / (kStoneSize * g.height);    // d q / d y per texel
  const double gradient = 4.0 * std::hypot(s.p * s.p * s.p * dp, s.q * s.q * s.q * dq);
  if (gradient == 0.0) return 1.0;  // the stone's centre
  return std::clamp(0.5 + s.shape() / gradient, 0.0, 1.0);
}

// The tangent-space normal of the sphere displaced by kProceduralRelief * stoneHeight: central
// differences of the height over one texel each way, u wrapping around, v reading the rows beyond
// the image (mortar). Distances are arcs of the unit sphere at its equator (2 pi per unit of u, pi
// per unit of v: square texels), as a tangent-space map takes its uv mapping to be isometric.
// x is along +u, y up the image (-v): n ~ (-A dh/du, +A dh/dv, 1).
glm::dvec3 tangentNormal(int x, int y, const Grid& g) {
  const double texel = 2.0 * kPi / g.width;
  const int left = (x + g.width - 1) % g.width, right = (x + 1) % g.width;
  const double dh_du =
      (stoneHeight(g.u(right), g.v(y)) - stoneHeight(g.u(left), g.v(y))) / (2.0 * texel);
  const double dh_dv =
      (stoneHeight(g.u(x), g.v(y + 1)) - stoneHeight(g.u(x), g.v(y - 1))) / (2.0 * texel);
  return glm::normalize(glm::dvec3(-kProceduralRelief * dh_du, kProceduralRelief * dh_dv, 1.0));
}

// Ambient occlusion: 1 in the open, down to 0.3 towards the stone's edge and in the mortar.
double occlusion(const StonePoint& s) { return 0.3 + 0.7 * smoothstep(0.0, 0.5, s.shape()); }

// Smooth value noise in [0, 1), periodic in u: hashed values on a lattice of cells x cells / 2
// over the texture, blended with smoothstep weights.
double valueNoise(double u, double v, int cells) {
  const double x = u * cells, y = v * cells / 2;
  const int i = static_cast<int>(std::floor(x)), j = static_cast<int>(std::floor(y));
  const double tx = smoothstep(0.0, 1.0, x - i), ty = smoothstep(0.0, 1.0, y - j);
  const auto at = [&](int a, int b) {
    return hash((a % cells + cells) % cells, b, kNoiseSalt + static_cast<uint32_t>(cells));
  };
  return std::lerp(std::lerp(at(i, j), at(i + 1, j), tx),
                   std::lerp(at(i, j + 1), at(i + 1, j + 1), tx), ty);
}

// Per-stone roughness 0.15 .. 0.85, mortar 0.9, plus noise of +-0.03 in two octaves.
double roughness(double u, double v, const Grid& g) {
  const StonePoint s = locate(u, v);
  const double stone = 0.15 + 0.7 * hash(s.row, s.column, kRoughnessSalt);
  const double noise = 0.67 * valueNoise(u, v, 64) + 0.33 * valueNoise(u, v, 256);
  return std::lerp(0.9, stone, coverage(s, g)) + 0.03 * (2.0 * noise - 1.0);
}

// Linear albedo: metals gold, copper or silver (their F0), dielectric stones a warm stone colour
// (sandstone, terracotta, ochre, umber, warm grey) shaded by 0.85 .. 1.15, mortar grey.
glm::dvec3 albedo(const StonePoint& s, const Grid& g) {
  static const glm::dvec3 kMetals[] = {
      {1.0, 0.766, 0.336}, {0.955, 0.637, 0.538}, {0.972, 0.960, 0.915}};
  static const glm::dvec3 kStones[] = {{0.52, 0.38, 0.24},
                                       {0.42, 0.19, 0.11},
                                       {0.48, 0.33, 0.12},
                                       {0.26, 0.19, 0.13},
                                       {0.34, 0.30, 0.26}};
  static const glm::dvec3 kMortar(0.22, 0.22, 0.21);
  const double pick = hash(s.row, s.column, kColourSalt);
  const glm::dvec3 stone = isMetal(s) ? kMetals[static_cast<int>(pick * 3)]
                                      : kStones[static_cast<int>(pick * 5)] *
                                            (0.85 + 0.3 * hash(s.row, s.column, kShadeSalt));
  return glm::mix(kMortar, stone, coverage(s, g));
}

// An image of `channels` channels whose texel (x, y) is texel(x, y, out), computed in double and
// rounded to float once.
template <class Texel>
Image generate(const Grid& g, int channels, const Texel& texel) {
  Image image{g.width, g.height, channels, {}};
  image.pixels.resize(static_cast<size_t>(g.width) * g.height * channels);
  // Rows in parallel: each texel is its own, so the image does not depend on the thread count.
  tbb::parallel_for(0, g.height, [&](int y) {
    std::array<double, 3> value{};
    for (int x = 0; x < g.width; ++x) {
      texel(x, y, value);
      for (int c = 0; c < channels; ++c) image.at(x, y, c) = static_cast<float>(value[c]);
    }
  });
  return image;
}

// --- Map files -----------------------------------------------------------------------------

bool isColourMap(MapKind kind) { return kind == MapKind::kAlbedo || kind == MapKind::kEmissive; }

int mapChannels(MapKind kind) { return isColourMap(kind) || kind == MapKind::kNormal ? 3 : 1; }

// Whether the file stores 8-bit values (the format of its first subimage).
bool isEightBit(const fs::path& file) {
  const auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw InputError(file.string() + ": cannot read: " + OIIO::geterror());
  return in->spec().format == OIIO::TypeDesc::UINT8;
}

// 8-bit values k / 255 through a table of srgbToLinear(k / 255), rounded to float once.
void decodeSrgb(Image& image) {
  static const std::array<float, 256> kTable = [] {
    std::array<float, 256> t{};
    for (size_t k = 0; k < t.size(); ++k) t[k] = static_cast<float>(srgbToLinear(k / 255.0));
    return t;
  }();
  for (float& v : image.pixels) v = kTable[static_cast<size_t>(std::lround(v * 255.0f))];
}

Image channelOf(const Image& image, int channel) {
  Image out{image.width, image.height, 1, {}};
  out.pixels.resize(static_cast<size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) out.at(x, y, 0) = image.at(x, y, channel);
  return out;
}

}  // namespace

namespace {

Image generateMap(MapKind kind, int height) {
  if (height < 8 || height > 8192)
    throw std::invalid_argument("proceduralMap: height " + std::to_string(height) +
                                " is outside [8, 8192]");
  const Grid g{2 * height, height};
  using Texel = std::array<double, 3>;
  switch (kind) {
    case MapKind::kAlbedo:
      return generate(g, 3, [&](int x, int y, Texel& out) {
        const glm::dvec3 c = albedo(locate(g.u(x), g.v(y)), g);
        out = {c.x, c.y, c.z};
      });
    case MapKind::kNormal:
      return generate(g, 3, [&](int x, int y, Texel& out) {
        const glm::dvec3 n = (tangentNormal(x, y, g) + 1.0) / 2.0;
        out = {n.x, n.y, n.z};
      });
    case MapKind::kRoughness:
      return generate(g, 1,
                      [&](int x, int y, Texel& out) { out[0] = roughness(g.u(x), g.v(y), g); });
    case MapKind::kMetalness:
      return generate(g, 1, [&](int x, int y, Texel& out) {
        const StonePoint s = locate(g.u(x), g.v(y));
        out[0] = isMetal(s) ? coverage(s, g) : 0.0;
      });
    case MapKind::kAo:
      return generate(
          g, 1, [&](int x, int y, Texel& out) { out[0] = occlusion(locate(g.u(x), g.v(y))); });
    case MapKind::kEmissive:  // the mortar glows, warm orange; the stones are dark
      return generate(g, 3, [&](int x, int y, Texel& out) {
        const double glow = 1.0 - coverage(locate(g.u(x), g.v(y)), g);
        out = {glow * kGlow.x, glow * kGlow.y, glow * kGlow.z};
      });
    case MapKind::kOpacity:  // the stones opaque, the mortar see-through
      return generate(g, 1, [&](int x, int y, Texel& out) {
        out[0] = std::lerp(kMortarOpacity, 1.0, coverage(locate(g.u(x), g.v(y)), g));
      });
    case MapKind::kDisplacement:
      return generate(g, 1,
                      [&](int x, int y, Texel& out) { out[0] = stoneHeight(g.u(x), g.v(y)); });
  }
  throw std::invalid_argument("proceduralMap: unknown map kind");
}

}  // namespace

Image proceduralMap(MapKind kind, int height) {
  // Every Renderer of a run draws the same maps: each generated once (util/memo.h).
  static util::Memo<std::pair<MapKind, int>, Image> memo;
  return *memo.get({kind, height}, [&] { return generateMap(kind, height); });
}

Image loadMapImage(const fs::path& file, MapKind kind, int channel) {
  if (channel < -1 || channel > 3)
    throw std::invalid_argument("loadMapImage: channel " + std::to_string(channel) +
                                " is outside [-1, 3]");
  const bool scalar = mapChannels(kind) == 1;
  ImageReadOptions options;
  options.channels = !scalar ? 3 : (channel < 0 ? 1 : 4);
  Image image = readImage(file, options);
  if (scalar && channel >= 0) image = channelOf(image, channel);
  if (isColourMap(kind) && isEightBit(file)) decodeSrgb(image);
  return image;
}

}  // namespace pbrcheck::scene
