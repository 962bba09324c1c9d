// GGX importance sampling, reference (reference/ggx_sampling.h) and GLSL (ibl/sampling.glsl):
// a chi-square goodness-of-fit test of the half vectors against D(h) cos(theta_h), in the manner
// of pbrt-v4 and Mitsuba 3: 10^6 uniform random samples per case, 80 x 160 cells, pooling below
// 5, significance 0.01 with Sidak's correction over every case.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <cmath>
#include <numbers>
#include <random>

#include "check/chi2.h"
#include "gpu/buffer.h"
#include "gpu/program.h"
#include "gpu/shader_library.h"
#include "reference/ggx.h"
#include "reference/ggx_sampling.h"
#include "support/fixtures.h"

namespace pbrcheck {
namespace {

constexpr int kSamples = 1'000'000;
const double kRoughness[] = {0.2, 0.5, 0.8, 1.0};
constexpr int kTests = 2 * 4;  // two samplers, four roughnesses

// Uniform (u, cos phi, sin phi) from a seeded Mersenne twister: random, not the
// Hammersley sequence, whose regularity would make any chi-square too good.
std::vector<glm::vec4> uniformSequence(uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u01 = [&] { return static_cast<double>(rng() >> 11) * 0x1p-53; };
  std::vector<glm::vec4> s(kSamples);
  for (auto& x : s) {
    const double u = u01(), phi = 2.0 * std::numbers::pi * u01();
    x = {static_cast<float>(u), static_cast<float>(std::cos(phi)),
         static_cast<float>(std::sin(phi)), 0.0f};
  }
  return s;
}

std::function<double(const glm::dvec3&)> ggxHalfVectorPdf(double roughness) {
  ref::BrdfModel unclamped;
  unclamped.min_roughness = 0.0;
  return [=](const glm::dvec3& h) {
    return h.z > 0.0 ? ref::D_GGX(h.z, roughness, unclamped) * h.z : 0.0;
  };
}

check::Chi2Options options() {
  check::Chi2Options o;
  o.significance = check::sidakSignificance(0.01, kTests);
  return o;
}

class GgxSamplingReference : public ::testing::TestWithParam<double> {};

TEST_P(GgxSamplingReference, MatchesTheGgxDistributionOfNormals) {
  const double r = GetParam();
  std::vector<glm::dvec3> dirs;
  dirs.reserve(kSamples);
  for (const auto& xi : uniformSequence(17)) {
    const auto h = ref::importanceSampleGGX(ref::sequenceSample<double>(xi), r);
    dirs.push_back({h.x, h.y, h.z});
  }
  const auto result = check::chi2Test(dirs, ggxHalfVectorPdf(r), options());
  EXPECT_TRUE(result.pass) << "roughness " << r << ": " << result.message;
}

INSTANTIATE_TEST_SUITE_P(Roughness, GgxSamplingReference, ::testing::ValuesIn(kRoughness));

class GgxSamplingGlsl : public test::GpuSuite, public ::testing::WithParamInterface<double> {};

TEST_P(GgxSamplingGlsl, MatchesTheGgxDistributionOfNormals) {
  const double r = GetParam();
  const auto program =
      gpu::Program::compute(gpu::loadProjectShader("check/kernels/ggx_samples.comp"));
  const auto seq = uniformSequence(29);
  const auto in = gpu::StorageBuffer::from(std::span<const glm::vec4>(seq));
  gpu::StorageBuffer out(seq.size() * sizeof(glm::vec4));
  in.bindBase(5);
  out.bindBase(1);
  glProgramUniform1f(program.id(), program.uniform("u_roughness"), static_cast<float>(r));
  glProgramUniform1i(program.id(), program.uniform("u_count"), kSamples);
  glUseProgram(program.id());
  glDispatchCompute((kSamples + 63) / 64, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<glm::dvec3> dirs;
  for (const auto& d : out.read<glm::vec4>(seq.size())) dirs.push_back({d.x, d.y, d.z});
  const auto result = check::chi2Test(dirs, ggxHalfVectorPdf(r), options());
  EXPECT_TRUE(result.pass) << "roughness " << r << ": " << result.message;
}

INSTANTIATE_TEST_SUITE_P(Roughness, GgxSamplingGlsl, ::testing::ValuesIn(kRoughness));

// The test has power: sampling at one roughness but testing against another fails.
TEST(GgxSamplingChi2, DetectsAWrongRoughness) {
  std::vector<glm::dvec3> dirs;
  for (const auto& xi : uniformSequence(5)) {
    const auto h = ref::importanceSampleGGX(ref::sequenceSample<double>(xi), 0.5);
    dirs.push_back({h.x, h.y, h.z});
  }
  EXPECT_FALSE(check::chi2Test(dirs, ggxHalfVectorPdf(0.55), options()).pass);
}

}  // namespace
}  // namespace pbrcheck
