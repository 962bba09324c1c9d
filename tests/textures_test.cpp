// Material map images (scene/textures.h): the procedural maps of the built-in sphere (determinism,
// shapes, ranges, the normal map against the displacement's gradient, metalness edges) and map
// files decoded to linear (sRGB colour maps, linear data maps, channel selection).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "io/error.h"
#include "io/image_io.h"
#include "scene/scene.h"
#include "scene/textures.h"
#include "support/fixtures.h"

namespace pbrcheck::scene {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr MapKind kAllKinds[] = {MapKind::kAlbedo,    MapKind::kNormal,      MapKind::kRoughness,
                                 MapKind::kMetalness, MapKind::kAo,          MapKind::kEmissive,
                                 MapKind::kOpacity,   MapKind::kDisplacement};

int expectedChannels(MapKind kind) {
  return kind == MapKind::kAlbedo || kind == MapKind::kNormal || kind == MapKind::kEmissive ? 3 : 1;
}

std::pair<float, float> range(const Image& image) {
  const auto [lo, hi] = std::minmax_element(image.pixels.begin(), image.pixels.end());
  return {*lo, *hi};
}

// The maps are pure functions of their size: two calls give the same bytes.
TEST(ProceduralMaps, AreDeterministic) {
  for (MapKind kind : kAllKinds) {
    const Image a = proceduralMap(kind, 64), b = proceduralMap(kind, 64);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)), 0)
        << static_cast<int>(kind);
  }
}

// Width twice the height (u around the sphere, v pole to pole); 3 channels for albedo, normal and
// emissive, 1 otherwise; sizes outside [8, 8192] are refused.
TEST(ProceduralMaps, HaveTheDocumentedShape) {
  for (MapKind kind : kAllKinds) {
    const Image m = proceduralMap(kind, 32);
    EXPECT_EQ(m.width, 64);
    EXPECT_EQ(m.height, 32);
    EXPECT_EQ(m.channels, expectedChannels(kind)) << static_cast<int>(kind);
    EXPECT_EQ(m.pixels.size(), size_t{64} * 32 * m.channels);
  }
  EXPECT_EQ(proceduralMap(MapKind::kAo).height, 512);
  EXPECT_THROW(proceduralMap(MapKind::kAo, 7), std::invalid_argument);
  EXPECT_THROW(proceduralMap(MapKind::kAo, 8193), std::invalid_argument);
}

// Every value lies in its map's range: displacement [0, 1] with mortar at 0 and stone tops near 1;
// AO [0.3, 1]; roughness within the stones' 0.15 .. 0.85 and the mortar's 0.9, give or take the
// 0.03 of noise; albedo in [0, 1]; emissive in [0, 1], black on the stones and glowing in the
// mortar; opacity 0.35 in the mortar, 1 on the stones.
TEST(ProceduralMaps, ValuesLieInTheirRanges) {
  const auto [h_lo, h_hi] = range(proceduralMap(MapKind::kDisplacement, 256));
  EXPECT_EQ(h_lo, 0.0f);
  EXPECT_GT(h_hi, 0.9f);
  EXPECT_LE(h_hi, 1.0f);
  const auto [ao_lo, ao_hi] = range(proceduralMap(MapKind::kAo, 256));
  EXPECT_NEAR(ao_lo, 0.3f, 1e-6);
  EXPECT_EQ(ao_hi, 1.0f);
  const auto [r_lo, r_hi] = range(proceduralMap(MapKind::kRoughness, 256));
  EXPECT_GE(r_lo, 0.12f);
  EXPECT_LT(r_lo, 0.3f);  // some stone is smooth
  EXPECT_LE(r_hi, 0.93f);
  const auto [a_lo, a_hi] = range(proceduralMap(MapKind::kAlbedo, 256));
  EXPECT_GE(a_lo, 0.0f);
  EXPECT_LE(a_hi, 1.0f);
  EXPECT_EQ(range(proceduralMap(MapKind::kEmissive, 64)), std::make_pair(0.0f, 1.0f));
  const auto [o_lo, o_hi] = range(proceduralMap(MapKind::kOpacity, 64));
  EXPECT_NEAR(o_lo, 0.35f, 1e-6);
  EXPECT_EQ(o_hi, 1.0f);
}

// The normal map stores unit vectors facing out of the surface, (n + 1) / 2.
TEST(ProceduralMaps, NormalMapHoldsUnitOutwardNormals) {
  const Image n = proceduralMap(MapKind::kNormal, 128);
  for (int y = 0; y < n.height; ++y)
    for (int x = 0; x < n.width; ++x) {
      const glm::dvec3 v(2.0 * n.at(x, y, 0) - 1.0, 2.0 * n.at(x, y, 1) - 1.0,
                         2.0 * n.at(x, y, 2) - 1.0);
      ASSERT_NEAR(glm::length(v), 1.0, 1e-6) << x << ", " << y;
      ASSERT_GT(v.z, 0.5) << x << ", " << y;
    }
}

// The normal map is the displacement's: n ~ (-A dh/du, +A dh/dv, 1) with A = kProceduralRelief
// and distances in arcs of the unit sphere's equator (a texel is 2 pi / width each way), central
// differences with u wrapping. The sign of y is the OpenGL / glTF convention: y points up the
// image, and v grows down it, so where the height rises down the image (the upper flank of a
// stone) the normal leans up (green above 0.5), and where it rises along +u it leans to -u.
TEST(ProceduralMaps, NormalMapIsTheGradientOfTheDisplacement) {
  const int height = 256, width = 2 * height;
  const Image n = proceduralMap(MapKind::kNormal, height);
  const Image h = proceduralMap(MapKind::kDisplacement, height);
  const double texel = 2.0 * kPi / width, a = kProceduralRelief;
  int leaning_up = 0, leaning_west = 0;
  for (int y = 1; y + 1 < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double dh_du =
          (h.at((x + 1) % width, y, 0) - h.at((x + width - 1) % width, y, 0)) / (2.0 * texel);
      const double dh_dv = (h.at(x, y + 1, 0) - h.at(x, y - 1, 0)) / (2.0 * texel);
      const glm::dvec3 expected = glm::normalize(glm::dvec3(-a * dh_du, a * dh_dv, 1.0));
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(2.0 * n.at(x, y, c) - 1.0, expected[c], 2e-6) << x << ", " << y << ", " << c;
      if (dh_dv > 1.0) {
        ASSERT_GT(n.at(x, y, 1), 0.5f) << "height rises down the image: the normal leans up";
        ++leaning_up;
      }
      if (dh_du > 1.0) {
        ASSERT_LT(n.at(x, y, 0), 0.5f) << "height rises along +u: the normal leans to -u";
        ++leaning_west;
      }
    }
  EXPECT_GT(leaning_up, 1000);
  EXPECT_GT(leaning_west, 1000);
}

// Metalness is 0 or 1 but at the edges of metal stones, anti-aliased over one texel: every
// fractional texel has a 0 or a 1 among its neighbours, and there are about as many as the edges
// are long (no more than the edges' crossings of texel rows and columns, which a ramp two texels
// wide would exceed). Metal lies on stones (displacement > 0), a third of the stone area.
TEST(ProceduralMaps, MetalnessIsBinaryExceptAtEdges) {
  const int height = 256, width = 2 * height;
  const Image m = proceduralMap(MapKind::kMetalness, height);
  const Image h = proceduralMap(MapKind::kDisplacement, height);
  int fractional = 0, crossings = 0, metal = 0, stone = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float v = m.at(x, y, 0);
      if (h.at(x, y, 0) > 0.0f) ++stone;
      if (y > 0) crossings += (v >= 0.5f) != (m.at(x, y - 1, 0) >= 0.5f);
      crossings += (v >= 0.5f) != (m.at((x + 1) % width, y, 0) >= 0.5f);
      if (v == 1.0f) {
        ++metal;
        ASSERT_GT(h.at(x, y, 0), 0.0f) << x << ", " << y;
      }
      if (v == 0.0f || v == 1.0f) continue;
      ++fractional;
      bool binary_neighbour = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int yy = std::clamp(y + dy, 0, height - 1), xx = (x + dx + width) % width;
          binary_neighbour |= m.at(xx, yy, 0) == 0.0f || m.at(xx, yy, 0) == 1.0f;
        }
      ASSERT_TRUE(binary_neighbour) << x << ", " << y << ": " << v;
    }
  EXPECT_GT(fractional, crossings / 2);
  EXPECT_LE(fractional, crossings);
  EXPECT_NEAR(static_cast<double>(metal) / stone, 1.0 / 3.0, 0.04);
}

// AO is 1 on the open tops of the stones (most of their area) and at its darkest, 0.3, in the
// mortar (displacement 0).
TEST(ProceduralMaps, AoIsDarkInTheMortar) {
  const Image ao = proceduralMap(MapKind::kAo, 128);
  const Image h = proceduralMap(MapKind::kDisplacement, 128);
  size_t open = 0;
  for (size_t i = 0; i < ao.pixels.size(); ++i) {
    if (h.pixels[i] == 0.0f) {
      ASSERT_NEAR(ao.pixels[i], 0.3f, 1e-6) << i;
    }
    if (ao.pixels[i] == 1.0f) ++open;
  }
  EXPECT_GT(open, ao.pixels.size() / 3);
}

// Metal stones are gold, copper or silver (every channel at least 0.33, their F0); dielectric
// stones are warm (red >= green >= blue); the mortar, away from the stones' anti-aliased edges, is
// grey.
TEST(ProceduralMaps, AlbedoMatchesTheMaterials) {
  const Image c = proceduralMap(MapKind::kAlbedo, 128);
  const Image m = proceduralMap(MapKind::kMetalness, 128);
  const Image h = proceduralMap(MapKind::kDisplacement, 128);
  const auto mortarAround = [&](int x, int y) {
    bool mortar = true;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        mortar &= h.at((x + dx + h.width) % h.width, std::clamp(y + dy, 0, h.height - 1), 0) == 0;
    return mortar;
  };
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const float r = c.at(x, y, 0), g = c.at(x, y, 1), b = c.at(x, y, 2);
      if (m.at(x, y, 0) == 1.0f) {
        ASSERT_GE(std::min({r, g, b}), 0.33f) << x << ", " << y;
      } else if (h.at(x, y, 0) > 0.0f) {
        ASSERT_TRUE(r >= g && g >= b) << x << ", " << y;
      } else if (mortarAround(x, y)) {
        ASSERT_NEAR(r, g, 0.02f) << x << ", " << y;
        ASSERT_NEAR(g, b, 0.02f) << x << ", " << y;
      }
    }
}

// IEC 61966-2-1: the linear segment below 0.04045, exact ends, continuity at the joint, mutual
// inverses.
TEST(Srgb, TransferFunctionAndInverse) {
  EXPECT_EQ(srgbToLinear(0.0), 0.0);
  EXPECT_DOUBLE_EQ(srgbToLinear(1.0), 1.0);
  EXPECT_DOUBLE_EQ(srgbToLinear(0.04), 0.04 / 12.92);
  EXPECT_NEAR(srgbToLinear(0.5), 0.21404114048223255, 1e-15);
  EXPECT_NEAR(srgbToLinear(188.0 / 255.0), 0.50288, 1e-5);
  EXPECT_NEAR(srgbToLinear(0.04045 - 1e-12), srgbToLinear(0.04045 + 1e-12), 1e-6);
  EXPECT_DOUBLE_EQ(linearToSrgb(1.0), 1.0);
  for (double v = 0.0; v <= 1.0; v += 1.0 / 64)
    EXPECT_NEAR(linearToSrgb(srgbToLinear(v)), v, 1e-12);
}

class MapFiles : public test::TempDirTest {
 protected:
  // A 4 x 2 image of `channels` channels, every texel `values`.
  static Image flat(int channels, std::vector<float> values) {
    Image image{4, 2, channels, {}};
    for (int i = 0; i < 8; ++i)
      image.pixels.insert(image.pixels.end(), values.begin(), values.end());
    return image;
  }
};

// An 8-bit colour map is sRGB: 188 decodes to 0.5029; a data map (roughness) in the same file
// stays linear (188 / 255 = 0.737).
TEST_F(MapFiles, EightBitColourIsSrgbDataIsLinear) {
  writePng(path("grey.png"), flat(3, {188 / 255.0f, 188 / 255.0f, 188 / 255.0f}));
  const Image albedo = loadMapImage(path("grey.png"), MapKind::kAlbedo);
  EXPECT_EQ(albedo.channels, 3);
  EXPECT_EQ(albedo.width, 4);
  for (float v : albedo.pixels) EXPECT_FLOAT_EQ(v, static_cast<float>(srgbToLinear(188 / 255.0)));
  EXPECT_NEAR(albedo.pixels[0], 0.50289, 1e-5);
  const Image emissive = loadMapImage(path("grey.png"), MapKind::kEmissive);
  EXPECT_FLOAT_EQ(emissive.pixels[0], albedo.pixels[0]);
  const Image rough = loadMapImage(path("grey.png"), MapKind::kRoughness);
  EXPECT_EQ(rough.channels, 1);
  for (float v : rough.pixels) EXPECT_FLOAT_EQ(v, 188 / 255.0f);
  const Image normal = loadMapImage(path("grey.png"), MapKind::kNormal);
  EXPECT_FLOAT_EQ(normal.pixels[0], 188 / 255.0f);
}

// A float file holds linear values already: an EXR albedo is read as stored.
TEST_F(MapFiles, FloatColourIsReadAsStored) {
  writeExr(path("albedo.exr"), flat(3, {0.25f, 0.5f, 2.0f}), {.half = false});
  const Image albedo = loadMapImage(path("albedo.exr"), MapKind::kAlbedo);
  EXPECT_EQ(albedo.pixels[0], 0.25f);
  EXPECT_EQ(albedo.pixels[1], 0.5f);
  EXPECT_EQ(albedo.pixels[2], 2.0f);
}

// Scalar maps keep the channel asked for (glTF: roughness G, metalness B, occlusion R), the first
// one by default; channel 3 is alpha, 1 in a file without one.
TEST_F(MapFiles, ScalarMapsKeepTheirChannel) {
  writePng(path("mr.png"), flat(3, {10 / 255.0f, 100 / 255.0f, 200 / 255.0f}));
  EXPECT_FLOAT_EQ(loadMapImage(path("mr.png"), MapKind::kAo).pixels[0], 10 / 255.0f);
  EXPECT_FLOAT_EQ(loadMapImage(path("mr.png"), MapKind::kAo, 0).pixels[0], 10 / 255.0f);
  EXPECT_FLOAT_EQ(loadMapImage(path("mr.png"), MapKind::kRoughness, 1).pixels[0], 100 / 255.0f);
  const Image metal = loadMapImage(path("mr.png"), MapKind::kMetalness, 2);
  EXPECT_EQ(metal.channels, 1);
  EXPECT_EQ(metal.pixels.size(), 8u);
  EXPECT_FLOAT_EQ(metal.pixels[0], 200 / 255.0f);
  EXPECT_EQ(loadMapImage(path("mr.png"), MapKind::kOpacity, 3).pixels[0], 1.0f);
  writePng(path("rgba.png"), flat(4, {0.0f, 0.0f, 0.0f, 51 / 255.0f}));
  EXPECT_FLOAT_EQ(loadMapImage(path("rgba.png"), MapKind::kOpacity, 3).pixels[0], 51 / 255.0f);
  EXPECT_THROW(loadMapImage(path("mr.png"), MapKind::kAo, 4), std::invalid_argument);
}

// A bad file is readImage's InputError, naming the file.
TEST_F(MapFiles, MissingFileIsAnInputError) {
  try {
    loadMapImage(path("none.png"), MapKind::kAlbedo);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path("none.png") + ": cannot read", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace pbrcheck::scene
