// The chi-square test of direction samplers (check/chi2.h): right samplers pass, wrong ones fail,
// as in pbrt-v4's bsdfs_test.cpp and Mitsuba 3's test_chi2.py.
#include "check/chi2.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "reference/ggx.h"

namespace pbrcheck::check {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int64_t kSamples = 1'000'000;

// Uniform in [0, 1) from the top 53 bits, the same on every standard library.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

glm::dvec3 fromCosTheta(double cos_t, double phi) {
  const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
  return {sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t};
}

// `count` directions from `warp(u1, u2)`, a map of the unit square to the sphere.
template <class Warp>
std::vector<glm::dvec3> sampleDirections(Warp warp, uint64_t seed, int64_t count = kSamples) {
  std::mt19937_64 rng(seed);
  std::vector<glm::dvec3> out(static_cast<size_t>(count));
  for (auto& d : out) {
    const double u1 = uniform01(rng);
    const double u2 = uniform01(rng);
    d = warp(u1, u2);
  }
  return out;
}

// Archimedes: z uniform in [-1, 1] is uniform over the sphere (pdf 1 / (4 pi)).
glm::dvec3 uniformSphere(double u1, double u2) {
  return fromCosTheta(1.0 - 2.0 * u1, 2 * kPi * u2);
}

// Cosine-weighted hemisphere: cos^2 theta uniform in (0, 1] (pdf cos theta / pi); z > 0 as u1 < 1.
glm::dvec3 cosineHemisphere(double u1, double u2) {
  return fromCosTheta(std::sqrt(1.0 - u1), 2 * kPi * u2);
}

double uniformSpherePdf(const glm::dvec3&) { return 1.0 / (4.0 * kPi); }
double uniformHemispherePdf(const glm::dvec3& d) { return d.z > 0.0 ? 1.0 / (2.0 * kPi) : 0.0; }
double cosinePdf(const glm::dvec3& d) { return d.z > 0.0 ? d.z / kPi : 0.0; }

// The GGX distribution of normals by its inverse CDF, cos^2 theta = (1 - u1) / (1 + (a^2 - 1) u1)
// (Walter et al. 2007 eq. 35-36), has the density D(h) (n.h) per solid angle.
glm::dvec3 sampleGgx(double alpha, double u1, double u2) {
  const double cos2 = (1.0 - u1) / (1.0 + (alpha * alpha - 1.0) * u1);
  return fromCosTheta(std::sqrt(cos2), 2 * kPi * u2);
}

// D(h) (n.h) with the reference's own D_GGX (perceptual roughness sqrt(alpha), unclamped).
double ggxPdf(double alpha, const glm::dvec3& h) {
  ref::BrdfModel model;
  model.min_roughness = 0.0;
  return h.z > 0.0 ? ref::D_GGX(h.z, std::sqrt(alpha), model) * h.z : 0.0;
}

std::string label(double x) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", x);
  return s;
}

Chi2Result runAndPrint(const char* name, const std::vector<glm::dvec3>& directions,
                       const std::function<double(const glm::dvec3&)>& pdf,
                       const Chi2Options& options = {}) {
  const Chi2Result r = chi2Test(directions, pdf, options);
  std::printf("[chi2] %s: %s\n", name, r.message.c_str());
  return r;
}

// A correct sampler passes, and the quadrature integrates its pdf to 1.
TEST(Chi2, UniformSphereSamplingPasses) {
  const auto r =
      runAndPrint("uniform sphere", sampleDirections(uniformSphere, 1), uniformSpherePdf);
  EXPECT_TRUE(r.pass) << r.message;
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-4);
  // 1e6 / 12800 = 78 expected per cell at the equator, 2.4 in the rings at the poles: those two
  // rings alone are pooled.
  EXPECT_EQ(r.pooled_cells, 2 * Chi2Options{}.phi_bins);
}

TEST(Chi2, CosineHemisphereSamplingPasses) {
  const auto r = runAndPrint("cosine hemisphere", sampleDirections(cosineHemisphere, 2), cosinePdf);
  EXPECT_TRUE(r.pass) << r.message;
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-4);
  EXPECT_EQ(r.samples_in_zero_pdf_cells, 0);
}

// A pdf whose support ends inside cells (a hemisphere about a tilted axis, as a BSDF's pdf seen
// from an oblique frame) is integrated accurately enough by the adaptive quadrature to pass.
TEST(Chi2, TiltedHemisphereSamplingPasses) {
  const double beta = 0.5;
  const glm::dvec3 n(std::sin(beta), 0.0, std::cos(beta));
  auto tilted = [&](double u1, double u2) {
    const glm::dvec3 d = fromCosTheta(1.0 - u1, 2 * kPi * u2);  // uniform about +z, z in (0, 1]
    return glm::dvec3(d.x * std::cos(beta) + d.z * std::sin(beta), d.y,
                      -d.x * std::sin(beta) + d.z * std::cos(beta));
  };
  const auto r = runAndPrint(
      "tilted hemisphere", sampleDirections(tilted, 13),
      [&](const glm::dvec3& d) { return glm::dot(d, n) > 0.0 ? 1.0 / (2.0 * kPi) : 0.0; });
  EXPECT_TRUE(r.pass) << r.message;
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-4);
}

// A sampler that does not follow the pdf it claims is rejected.
TEST(Chi2, CosineSamplingFailsAgainstUniformHemispherePdf) {
  const auto r = runAndPrint("cosine vs uniform hemisphere pdf",
                             sampleDirections(cosineHemisphere, 3), uniformHemispherePdf);
  EXPECT_FALSE(r.pass);
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-4);  // the pdf is right, the sampler is not
  EXPECT_LT(r.p_value, 1e-12);
}

// A stray pow(cos theta, 1.1) in a cosine sampler moves samples by a few degrees: still rejected.
TEST(Chi2, SubtlyBiasedCosineSamplingFails) {
  auto biased = [](double u1, double u2) {
    return fromCosTheta(std::pow(std::sqrt(1.0 - u1), 1.1), 2 * kPi * u2);
  };
  const auto r = runAndPrint("cosine with cos^1.1", sampleDirections(biased, 4), cosinePdf);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.samples_in_zero_pdf_cells, 0);  // rejected by the statistic alone
}

// The GGX inverse CDF samples the reference's D(h) (n.h), down to the peaked alpha = 0.05 whose
// lobe fits in the first two rings of cells; Sidak-corrected over the three alphas.
class Chi2Ggx : public ::testing::TestWithParam<double> {};

TEST_P(Chi2Ggx, InverseCdfSamplingPasses) {
  const double alpha = GetParam();
  Chi2Options options;
  options.significance = sidakSignificance(0.01, 3);
  const auto directions =
      sampleDirections([&](double u1, double u2) { return sampleGgx(alpha, u1, u2); },
                       10 + std::llround(alpha * 100));
  const std::string name = "GGX alpha " + label(alpha);
  const auto r = runAndPrint(
      name.c_str(), directions, [&](const glm::dvec3& h) { return ggxPdf(alpha, h); }, options);
  EXPECT_TRUE(r.pass) << r.message;
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-4);
}

// Sampling alpha against a pdf of 1.2 alpha (a valid pdf, of the wrong lobe) is rejected.
TEST_P(Chi2Ggx, WrongAlphaInPdfFails) {
  const double alpha = GetParam();
  Chi2Options options;
  options.significance = sidakSignificance(0.01, 3);
  const auto directions =
      sampleDirections([&](double u1, double u2) { return sampleGgx(alpha, u1, u2); },
                       20 + std::llround(alpha * 100));
  const std::string name = "GGX alpha " + label(alpha) + " vs pdf of 1.2 alpha";
  const auto r = runAndPrint(
      name.c_str(), directions, [&](const glm::dvec3& h) { return ggxPdf(1.2 * alpha, h); },
      options);
  EXPECT_FALSE(r.pass);
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Alpha, Chi2Ggx, ::testing::Values(0.05, 0.3, 1.0));

// A pdf that integrates to 0.5 is rejected for that reason, whatever the samples.
TEST(Chi2, PdfIntegratingToHalfFails) {
  const auto r = runAndPrint("uniform sphere vs half its pdf", sampleDirections(uniformSphere, 5),
                             [](const glm::dvec3&) { return 0.5 / (4.0 * kPi); });
  EXPECT_FALSE(r.pass);
  EXPECT_NEAR(r.pdf_integral, 0.5, 1e-4);
  EXPECT_NE(r.message.find("pdf integrates to 0.5"), std::string::npos) << r.message;
}

// Samples where the pdf is 0 are rejected, however few: the whole lower hemisphere of a sphere
// sampler against a hemispherical pdf, and three stray samples among a million good ones.
TEST(Chi2, SamplesWherePdfIsZeroFail) {
  const auto sphere = runAndPrint("uniform sphere vs cosine hemisphere pdf",
                                  sampleDirections(uniformSphere, 6), cosinePdf);
  EXPECT_FALSE(sphere.pass);
  EXPECT_GT(sphere.samples_in_zero_pdf_cells, 490'000);

  auto directions = sampleDirections(cosineHemisphere, 7);
  for (size_t k : {10u, 20000u, 777777u}) directions[k].z = -directions[k].z;
  const auto few = runAndPrint("cosine hemisphere with 3 flipped", directions, cosinePdf);
  EXPECT_FALSE(few.pass);
  EXPECT_EQ(few.samples_in_zero_pdf_cells, 3);
  EXPECT_NE(few.message.find("3 samples in cells where the pdf integrates to 0"), std::string::npos)
      << few.message;
}

// Directions with a NaN or infinite component are failures, counted and named.
TEST(Chi2, NonFiniteDirectionsFail) {
  auto directions = sampleDirections(uniformSphere, 8, 100'000);
  directions[42] = {NAN, 0.0, 1.0};
  directions[4242] = {0.0, INFINITY, 0.0};
  const auto r = runAndPrint("uniform sphere with 2 non-finite", directions, uniformSpherePdf);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.non_finite_directions, 2);
  EXPECT_NE(r.message.find("2 directions are not finite"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("#42"), std::string::npos) << r.message;
}

// Directions need not be unit vectors: they are normalised before binning.
TEST(Chi2, DirectionsAreNormalised) {
  auto directions = sampleDirections(uniformSphere, 9, 100'000);
  for (size_t k = 0; k < directions.size(); k += 2) directions[k] *= 3.5;
  EXPECT_TRUE(chi2Test(directions, uniformSpherePdf).pass);
}

// A pdf that is negative or not finite somewhere is a failure, named with a direction.
TEST(Chi2, NegativeOrNonFinitePdfFails) {
  const auto directions = sampleDirections(uniformSphere, 10, 100'000);
  const auto negative = runAndPrint("negative pdf", directions, [](const glm::dvec3& d) {
    return d.x > 0.99 ? -1.0 : 1.0 / (4.0 * kPi);
  });
  EXPECT_FALSE(negative.pass);
  EXPECT_NE(negative.message.find("pdf is negative or not finite"), std::string::npos);
  const auto nan = runAndPrint("NaN pdf", directions, [](const glm::dvec3& d) {
    return d.z > 0.999 ? NAN : 1.0 / (4.0 * kPi);
  });
  EXPECT_FALSE(nan.pass);
  EXPECT_NE(nan.message.find("pdf is negative or not finite"), std::string::npos);
}

// With few samples the low cells are pooled into one (pbrt-v4, Mitsuba): dof counts the cells
// after pooling, and the correct sampler still passes.
TEST(Chi2, LowExpectedCellsArePooled) {
  const double alpha = 0.05;
  const auto r = runAndPrint(
      "GGX alpha 0.05, 1e4 samples",
      sampleDirections([&](double u1, double u2) { return sampleGgx(alpha, u1, u2); }, 11, 10'000),
      [&](const glm::dvec3& h) { return ggxPdf(alpha, h); });
  EXPECT_TRUE(r.pass) << r.message;
  // Most of the upper hemisphere's 6400 cells are pooled; the lower hemisphere's are empty, and
  // left out of the statistic rather than pooled.
  EXPECT_GT(r.pooled_cells, 5000);
  EXPECT_LE(r.pooled_cells, 6400);
  EXPECT_EQ(r.degrees_of_freedom, r.cells - 1);
  EXPECT_GE(r.degrees_of_freedom, 1);
}

// The result does not depend on the number of threads.
TEST(Chi2, IndependentOfThreadCount) {
  const auto directions = sampleDirections(cosineHemisphere, 12, 200'000);
  const Chi2Result parallel = chi2Test(directions, cosinePdf);
  Chi2Result serial;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    serial = chi2Test(directions, cosinePdf);
  }
  EXPECT_EQ(parallel.statistic, serial.statistic);
  EXPECT_EQ(parallel.pdf_integral, serial.pdf_integral);
  EXPECT_EQ(parallel.message, serial.message);
}

// Sidak: 1 - (1 - alpha)^(1 / n) keeps the family-wise rate of n independent tests at alpha.
TEST(Chi2, SidakSignificance) {
  EXPECT_NEAR(sidakSignificance(0.01, 5), 1.0 - std::pow(0.99, 1.0 / 5.0), 1e-15);
  EXPECT_DOUBLE_EQ(sidakSignificance(0.01, 1), 0.01);
  EXPECT_NEAR(1.0 - std::pow(1.0 - sidakSignificance(0.05, 7), 7), 0.05, 1e-15);
}

}  // namespace
}  // namespace pbrcheck::check
