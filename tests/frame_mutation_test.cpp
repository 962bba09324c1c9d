// The pixel-level check proves it catches bugs: each seeded bug of render/mutants.json (AO on
// direct light, emissive tone-mapped or gamma-corrected twice, gamma twice or missing, the normal
// map's green flipped, tangent space as world space, opacity ignored, displacement after the
// lighting vectors, the light's reach ignored, ...) fails it, by a wide margin.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "check/frame_stage.h"
#include "render/renderer.h"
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

const Mutant& frameMutantNamed(const std::string& id) {
  for (const auto& m : frameMutants().mutants)
    if (m.id == id) return m;
  throw std::runtime_error("no frame mutant " + id);
}

class FrameBakeReuse : public test::GpuSuite {};

// A renderer takes the bake it is offered where the key is its own (a mutant of the pixel colour,
// which no bake kernel includes), and bakes for itself where a stand-in reaches the bake kernels
// (a mutant of brdf/brdf.glsl); either way the mutant is decided as when it bakes.
TEST_F(FrameBakeReuse, ARendererTakesAnOfferedBakeOnlyWhereItsKeyIsItsOwn) {
  const scene::Scene s = frameCheckScene();
  const render::Renderer checked(s, frameCheckRendererOptions());
  render::RendererOptions offered = frameCheckRendererOptions();
  offered.reuse_bake = checked.keyedBake();
  for (const char* id : {"opacity-ignored", "light-reach-ignored"}) {
    const Mutant& m = frameMutantNamed(id);
    render::RendererOptions o = offered;
    o.overrides = mutantOverride(m);
    const render::Renderer mutant(s, o);
    EXPECT_EQ(mutant.keyedBake() == checked.keyedBake(), m.file == "ibl/pixel_color.glsl") << id;
    const MutantOutcome baking = runFrameMutant(m, s, frameCheckRendererOptions(), {});
    const MutantOutcome taking = runFrameMutant(m, s, offered, {});
    EXPECT_TRUE(taking.caught) << id;
    EXPECT_EQ(taking.caught_by, baking.caught_by) << id;
    EXPECT_EQ(taking.failures, baking.failures) << id;
    EXPECT_EQ(taking.max_bound_ratio, baking.max_bound_ratio) << id;
  }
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
