// Sweep files and the sweep generator (check/sweep.h).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstring>

#include "check/sweep.h"
#include "io/error.h"

namespace pbrcheck::check {
namespace {

std::string errorOf(const std::string& json) {
  try {
    parseSweep(json, "sweep.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepFile, DefaultRoundTripsThroughJson) {
  const SweepSpec a = defaultSweep();
  const SweepSpec b = parseSweep(defaultSweepJson(), "default.json");
  EXPECT_EQ(toJson(a), toJson(b));
}

TEST(SweepFile, AbsentKeysKeepTheirDefaults) {
  const SweepSpec s = parseSweep(R"({"count": 12, "roughness": {"max": 0.5}})", "s.json");
  EXPECT_EQ(s.count, 12);
  EXPECT_EQ(s.roughness.max, 0.5);
  EXPECT_EQ(s.roughness.log_fraction, defaultSweep().roughness.log_fraction);
}

TEST(SweepFile, ErrorsNameTheFileThePathAndTheProblem) {
  EXPECT_EQ(errorOf(R"({"count": 10, "roughness": {"min": -1}})"),
            "sweep.json: /roughness/min: value -1 is out of range [0, 1]");
  EXPECT_EQ(errorOf(R"({"count": "many"})"),
            "sweep.json: /count: expected an integer, got a string");
  EXPECT_NE(errorOf(R"({"rougness": {}})").find("sweep.json: /rougness: unknown key"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"light": {"distance": {"min": 2, "max": 1}}})").find("/light/distance"),
            std::string::npos);
  EXPECT_NE(
      errorOf(R"({"roughness": {"exact_fraction": 0.5, "exact": []}})").find("exact is empty"),
      std::string::npos);
  EXPECT_EQ(errorOf("{\"count\": 10,\n \"seed\": }").rfind("sweep.json:2:", 0), 0u)
      << "a syntax error gives its line";
  EXPECT_NE(errorOf("[1, 2]").find("expected an object"), std::string::npos);
}

// Deterministic: a sample is a pure function of (spec, index), whatever the batch it is drawn in.
TEST(SweepGenerator, SamplesArePureFunctionsOfTheirIndex) {
  const SweepSpec s = defaultSweep();
  const auto batch = generateSamples(s, 1000, 64);
  for (int k = 0; k < 64; ++k) {
    const BrdfSample a = generateSample(s, 1000 + k);
    EXPECT_EQ(0, std::memcmp(&a, &batch[static_cast<size_t>(k)], sizeof a));
  }
  SweepSpec other = s;
  other.seed = s.seed + 1;
  const BrdfSample a = generateSample(s, 5), b = generateSample(other, 5);
  EXPECT_NE(0, std::memcmp(&a, &b, sizeof a)) << "the seed changes the sweep";
}

// The default sweep reaches the places where shaders break.
TEST(SweepGenerator, DefaultCoversTheHardCases) {
  const SweepSpec s = defaultSweep();
  const auto samples = generateSamples(s, 0, 20000);
  int rough0 = 0, rough1 = 0, near_zero = 0, below = 0, grazing = 0, view_below = 0, axis = 0,
      metal = 0;
  for (const auto& x : samples) {
    const glm::vec3 N(x.N), V(x.V), L(x.L);
    const float r = x.color_roughness.w;
    rough0 += r == 0.0f;
    rough1 += r == 1.0f;
    near_zero += r > 0.0f && r < 0.01f;
    below += glm::dot(N, L) < 0.0f;
    grazing += std::abs(glm::dot(N, L)) < 1e-2f;
    view_below += glm::dot(N, V) < 0.0f;
    axis += std::abs(N.x) == 1.0f || std::abs(N.y) == 1.0f || std::abs(N.z) == 1.0f;
    metal += x.material.x == 1.0f;
    EXPECT_NEAR(glm::length(N), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(L), 1.0f, 1e-6f);
  }
  EXPECT_GT(rough0, 100);
  EXPECT_GT(rough1, 100);
  EXPECT_GT(near_zero, 1000);
  EXPECT_GT(below, 2000);
  EXPECT_GT(grazing, 1000);
  EXPECT_GT(view_below, 300);
  EXPECT_GT(axis, 200);
  EXPECT_GT(metal, 3000);
}

}  // namespace
}  // namespace pbrcheck::check
