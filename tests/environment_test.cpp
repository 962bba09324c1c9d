// Environments: the built-in procedural ones and loading from files (ibl/environments.h).
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <fstream>
#include <numbers>

#include "ibl/environments.h"
#include "io/error.h"
#include "reference/cubemap.h"
#include "reference/environment_integrals.h"
#include "support/fixtures.h"

namespace pbrcheck::ibl {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(BuiltinEnvironments, AreFiniteAndNonNegative) {
  for (const auto& name : builtinEnvironmentNames()) {
    const Image img = builtinEnvironment(name, 256, 128);
    EXPECT_NO_THROW(validateTexels(img, name, {})) << name;
  }
  const Image white = builtinEnvironment("white", 64, 32);
  for (float v : white.pixels) ASSERT_EQ(v, 1.0f);
}

// The sun keeps its power through rasterisation: radiance 1.2e5 over a disc 0.53 degrees across
// gives 8.06 W/m^2 at normal incidence, though it covers about a pixel and a half.
TEST(BuiltinEnvironments, SunKeepsItsPower) {
  const Image img = builtinEnvironment("sky", 1024, 512);
  const auto pixels = ref::equirectPixels(img.width, img.height, img.pixels);
  const double az = 45.0 * kPi / 180.0, el = 35.0 * kPi / 180.0;
  const glm::dvec3 sun(std::cos(el) * std::sin(az), std::sin(el), -std::cos(el) * std::cos(az));
  double power = 0.0;
  for (size_t i = 0; i < pixels.direction.size(); ++i)
    if (glm::dot(pixels.direction[i], sun) > std::cos(1.5 * kPi / 180.0))
      power += pixels.radiance[i].x * pixels.solid_angle[i];
  const double disc = 1.2e5 * 2.0 * kPi * (1.0 - std::cos(0.265 * kPi / 180.0));
  EXPECT_NEAR(power, disc, 0.05 * disc);
}

class EnvironmentFiles : public test::TempDirTest {};

TEST_F(EnvironmentFiles, ErrorsNameTheSpecAndTheProblem) {
  try {
    loadEnvironment("builtin:nope");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("built-ins: white, sky, studio, gradient"),
              std::string::npos);
  }
  try {
    loadEnvironment(path("missing.hdr"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path("missing.hdr"), 0), 0u) << e.what();
  }
  Image square;
  square.width = square.height = 8;
  square.channels = 3;
  square.pixels.assign(8 * 8 * 3, 0.5f);
  writeExr(path("square.exr"), square);
  try {
    loadEnvironment(path("square.exr"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("aspect 2:1"), std::string::npos) << e.what();
  }
}

// A six-face strip (as `pbrcheck bake` writes its levels) loads as the same environment.
TEST_F(EnvironmentFiles, SixFaceStripLoadsAsTheSameEnvironment) {
  const int n = 64;
  Image strip;
  strip.width = n;
  strip.height = 6 * n;
  strip.channels = 3;
  strip.pixels.resize(static_cast<size_t>(n) * 6 * n * 3);
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const auto L = builtinRadiance("gradient", ref::cubeTexelDirection(f, i, j, n));
        for (int c = 0; c < 3; ++c) strip.at(i, f * n + j, c) = static_cast<float>(L[c]);
      }
  writeExr(path("strip.exr"), strip, {.half = false, .envmap = "cube"});
  const Image eq = loadEnvironment(path("strip.exr"));
  ASSERT_EQ(eq.width, 4 * n);
  ASSERT_EQ(eq.height, 2 * n);
  for (int y = 3; y < eq.height; y += 17)
    for (int x = 0; x < eq.width; x += 23) {
      const double phi = ((x + 0.5) / eq.width - 0.5) * 2.0 * kPi,
                   theta = kPi * (y + 0.5) / eq.height;
      const glm::dvec3 d(std::sin(theta) * std::sin(phi), std::cos(theta),
                         -std::sin(theta) * std::cos(phi));
      const auto L = builtinRadiance("gradient", d);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(eq.at(x, y, c), L[c], 5e-3) << x << "," << y;
    }
}

}  // namespace
}  // namespace pbrcheck::ibl

namespace pbrcheck::ibl {
namespace {

// An image file of `w` x `h` RGB texels, all `value`, of `type`; a data window `data` (x, y, w,
// h) inside the display window where given.
void writeOiio(const std::string& file, int w, int h, OIIO::TypeDesc type, float value,
               const int* data = nullptr) {
  OIIO::ImageSpec spec(data ? data[2] : w, data ? data[3] : h, 3, type);
  if (data) {
    spec.x = data[0];
    spec.y = data[1];
    spec.full_x = spec.full_y = 0;
    spec.full_width = w;
    spec.full_height = h;
  }
  auto out = OIIO::ImageOutput::create(file);
  ASSERT_TRUE(out && out->open(file, spec)) << OIIO::geterror();
  std::vector<float> texels(static_cast<size_t>(spec.width) * spec.height * 3, value);
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, texels.data()));
  out->close();
}

class LdrAndCroppedEnvironments : public test::TempDirTest {};

// 8- and 16-bit PNG and JPEG environments hold sRGB-encoded values: grey 128 is radiance 0.216,
// not 0.502 (issue 13, item 9). HDR and EXR texels are taken as linear.
TEST_F(LdrAndCroppedEnvironments, AnLdrEnvironmentIsDecodedFromSrgb) {
  writeOiio(path("grey8.png"), 16, 8, OIIO::TypeDesc::UINT8, 128.0f / 255.0f);
  writeOiio(path("grey16.png"), 16, 8, OIIO::TypeDesc::UINT16, 0.5f);
  writeOiio(path("grey.jpg"), 16, 8, OIIO::TypeDesc::UINT8, 128.0f / 255.0f);
  writeOiio(path("grey.exr"), 16, 8, OIIO::TypeDesc::HALF, 0.5f);
  for (float v : loadEnvironment(path("grey8.png")).pixels)
    ASSERT_NEAR(v, srgbToLinear(128.0 / 255.0), 1e-6);
  for (float v : loadEnvironment(path("grey16.png")).pixels)
    ASSERT_NEAR(v, srgbToLinear(32768.0 / 65535.0), 1e-5);
  for (float v : loadEnvironment(path("grey.jpg")).pixels)
    ASSERT_NEAR(v, srgbToLinear(128.0 / 255.0), 0.01);  // JPEG's own rounding
  for (float v : loadEnvironment(path("grey.exr")).pixels) ASSERT_EQ(v, 0.5f);
}

// An EXR whose data window is smaller than its display window: the data in its place in the
// whole image, black elsewhere (it was baked as if the crop were the whole sphere).
TEST_F(LdrAndCroppedEnvironments, AnExrDataWindowLiesInItsDisplayWindow) {
  const int data[4] = {4, 2, 6, 3};  // x, y, w, h
  writeOiio(path("crop.exr"), 16, 8, OIIO::TypeDesc::FLOAT, 2.0f, data);
  const Image img = loadEnvironment(path("crop.exr"));
  ASSERT_EQ(img.width, 16);
  ASSERT_EQ(img.height, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) {
      const bool inside = x >= 4 && x < 10 && y >= 2 && y < 5;
      ASSERT_EQ(img.at(x, y, 0), inside ? 2.0f : 0.0f) << x << ", " << y;
    }
}

}  // namespace
}  // namespace pbrcheck::ibl
