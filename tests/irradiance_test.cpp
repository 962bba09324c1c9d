// Diffuse irradiance: the furnace oracle of cmgen (SH L00) and of the convolution, and spherical
// harmonics against the exact integral (reference/irradiance.h, environment_integrals.h).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

#include "ibl/environments.h"
#include "reference/cubemap.h"
#include "reference/environment_integrals.h"
#include "reference/irradiance.h"

namespace pbrcheck::ref {
namespace {

constexpr double kPi = std::numbers::pi;

// White furnace: L_00 = int Y_00 dw = 4 pi / (2 sqrt(pi)) = 2 sqrt(pi) (Filament's cmgen states it
// pre-multiplied by its band factor, pi); every other coefficient is 0, and E / pi = 1.
TEST(Irradiance, FurnaceSphericalHarmonics) {
  const PyramidLayout p{32, 1, 0};
  EnvTexels white(static_cast<size_t>(p.texelCount()), glm::vec4(1.0f));
  const auto L = projectSH(white, p, 0);
  EXPECT_NEAR(L[0].x, 2.0 * std::sqrt(kPi), 1e-12);
  for (int k = 1; k < 9; ++k) EXPECT_NEAR(L[k].y, 0.0, 1e-12) << k;
  for (const glm::dvec3 n : {glm::dvec3(0, 1, 0), glm::normalize(glm::dvec3(1, -2, 3))})
    EXPECT_NEAR(shIrradiance(L, n).x / kPi, 1.0, 1e-12);
}

// The cosine convolution of the furnace, over its own texel solid angles, is 1 up to the
// texel-centre quadrature of the clamped cosine across the terminator, which converges as 1 / n^2.
TEST(Irradiance, FurnaceConvolutionConvergesToOne) {
  double previous = 1.0;
  for (int n : {16, 32, 64}) {
    const PyramidLayout p{n, 1, 0};
    const int64_t solid = p.texelCount();
    EnvTexels env(static_cast<size_t>(solid + n * n), glm::vec4(1.0f));
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        env[static_cast<size_t>(solid + j * n + i)].x =
            static_cast<float>(cubeTexelSolidAngle(i, j, n));
    double worst = 0.0;
    for (const Vec3<double> N :
         {Vec3<double>{0, 0, 1}, Vec3<double>{0.6, -0.8, 0}, Vec3<double>{0.48, 0.6, 0.64}})
      worst = std::max(worst, std::abs(irradianceOverPi(env, p, 0, N, solid).x - 1.0));
    EXPECT_LT(worst, 0.4 * previous) << "n = " << n;
    EXPECT_LT(worst, 0.4 / (n * n)) << "n = " << n;
    previous = worst;
  }
  const auto pixels = equirectPixels(256, 128, std::vector<float>(256 * 128 * 3, 1.0f));
  EXPECT_NEAR(irradianceOverPiTruth(pixels, glm::dvec3(0, 0, 1)).x, 1.0, 1e-12);
}

// Three SH bands hold any environment linear in the direction exactly (bands 0 and 1), so for the
// built-in gradient the SH irradiance equals the exact integral up to the pixel quadrature.
TEST(Irradiance, SphericalHarmonicsAreExactForALinearEnvironment) {
  const Image img = ibl::builtinEnvironment("gradient", 512, 256);
  const auto pixels = equirectPixels(img.width, img.height, img.pixels);
  std::array<glm::dvec3, 9> L{};
  for (size_t p = 0; p < pixels.direction.size(); ++p) {
    const auto Y = shBasis(pixels.direction[p]);
    for (int k = 0; k < 9; ++k) L[k] += pixels.radiance[p] * (Y[k] * pixels.solid_angle[p]);
  }
  for (const glm::dvec3 n :
       {glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0), glm::normalize(glm::dvec3(1, 1, -1))}) {
    const glm::dvec3 truth = irradianceOverPiTruth(pixels, n);
    const glm::dvec3 sh = shIrradiance(L, n) / kPi;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sh[c], truth[c], 2e-4 * truth[c]) << c;
  }
}

}  // namespace
}  // namespace pbrcheck::ref
