// The pixel-level check proves it catches bugs: each seeded bug of render/mutants.json (AO on
// direct light, emissive tone-mapped or gamma-corrected twice, gamma twice or missing, the normal
// map's green flipped, tangent space as world space, opacity ignored, displacement after the
// lighting vectors, the light's reach ignored, ...) fails it, by a wide margin.
#include <gtest/gtest.h>

#include <set>

#include "check/frame_stage.h"
#include "support/fixtures.h"

namespace pbrcheck::check {
namespace {

const MutantSet& frameMutants() {
  static const MutantSet set = loadMutants(frameMutantsFile());
  return set;
}

// The mutants the issue names are all there, and each applies to exactly one place.
TEST(FrameMutantSet, NamesEveryRequiredBugAndEachApplies) {
  std::set<std::string> ids;
  for (const auto& m : frameMutants().mutants) {
    ids.insert(m.id);
    EXPECT_NO_THROW(mutantOverride(m)) << m.id;
  }
  for (const char* id :
       {"ao-on-direct-light", "emissive-tone-mapped-twice", "emissive-gamma-corrected-twice",
        "gamma-applied-twice", "gamma-missing", "normal-map-green-flipped",
        "tangent-space-as-world-space", "opacity-ignored", "displacement-after-lighting-vectors",
        "light-reach-ignored"})
    EXPECT_TRUE(ids.count(id)) << id;
}

class FrameMutant : public test::GpuSuite, public ::testing::WithParamInterface<size_t> {};

TEST_P(FrameMutant, IsCaught) {
  static const scene::Scene s = frameCheckScene();
  const auto& m = frameMutants().mutants.at(GetParam());
  const auto out = runFrameMutant(m, s, frameCheckRendererOptions(), {});
  EXPECT_TRUE(out.compiled) << out.compile_log;
  EXPECT_TRUE(out.caught) << m.id << " (" << m.description << ") survived";
  EXPECT_GT(out.max_bound_ratio, 10.0) << m.id << " is caught only narrowly";
}

INSTANTIATE_TEST_SUITE_P(Shipped, FrameMutant,
                         ::testing::Range(size_t{0}, frameMutants().mutants.size()),
                         [](const auto& p) {
                           std::string n = frameMutants().mutants[p.param].id;
                           for (auto& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace pbrcheck::check
