// The pixel-level check of whole frames: with the shipped shaders every pixel of a frame agrees
// with the double-precision reference within its fp32 bound, stage by stage, under every camera,
// tone mapping and gamma; the error image covers the frame. (That it catches bugs:
// frame_mutation_test.)
#include <gtest/gtest.h>

#include "check/frame_validation.h"
#include "scene/scene.h"
#include "support/assets.h"
#include "support/fixtures.h"

namespace pbrcheck::check {
namespace {

class FrameCheck : public test::GpuSuite {};

void expectPasses(const FrameComparison& c) {
  for (const auto& r : c.rows)
    EXPECT_TRUE(r.stats.pass()) << r.stats.term << ": " << r.stats.failures << " failures, worst "
                                << r.stats.max_bound_ratio << " x its tolerance at "
                                << r.worst_where;
}

// Every stage of the pixel model has its row, and every row passes on the shipped shaders.
TEST_F(FrameCheck, ShippedShadersPassEveryRow) {
  const scene::Scene s = frameCheckScene();
  render::Renderer renderer(s, frameCheckRendererOptions());
  const FrameComparison c = checkFrame(renderer.renderRecorded(), renderer);
  expectPasses(c);
  for (const char* row :
       {"position", "material", "normal", "direct", "ibl", "color", "skybox", "display"})
    EXPECT_NE(c.find(row), nullptr) << row;
  // The sphere covers part of the frame and the skybox the rest; every pixel is displayed.
  EXPECT_EQ(c.pixels, int64_t{s.width} * s.height);
  EXPECT_GT(c.background, 0);
  EXPECT_LT(c.background, c.pixels * 9 / 10);
  EXPECT_EQ(c.find("display")->stats.values, 3 * c.pixels);
  EXPECT_EQ(c.find("skybox")->stats.values, 6 * c.background);
  EXPECT_EQ(c.find("color")->stats.values, 4 * (c.pixels - c.background));
}

// The error image has one value per pixel, each the worst error over the rows in units of its
// tolerance: all below 1 when the check passes, and not all zero (the GPU rounds differently).
TEST_F(FrameCheck, ErrorImageCoversTheFrame) {
  render::Renderer renderer(frameCheckScene(96, 54), frameCheckRendererOptions());
  const FrameComparison c = checkFrame(renderer.renderRecorded(), renderer);
  ASSERT_EQ(c.error.width, 96);
  ASSERT_EQ(c.error.height, 54);
  ASSERT_EQ(c.error.channels, 1);
  float worst = 0.0f;
  for (float e : c.error.pixels) worst = std::max(worst, e);
  EXPECT_LT(worst, 1.0f);
  EXPECT_GT(worst, 0.0f);
}

// The heat map runs black (far below the tolerance) to yellow (at or beyond it).
TEST(FrameErrorHeatMap, RunsFromBlackToYellow) {
  Image e{3, 1, 1, {0.0f, 1e-2f, 10.0f}};
  const Image h = errorHeatMap(e);
  ASSERT_EQ(h.channels, 3);
  EXPECT_LT(h.at(0, 0, 0) + h.at(0, 0, 1) + h.at(0, 0, 2), 0.05f);  // black
  EXPECT_GT(h.at(2, 0, 0), 0.9f);                                   // yellow: red and green
  EXPECT_GT(h.at(2, 0, 1), 0.9f);
  EXPECT_GT(h.at(1, 0, 0), h.at(1, 0, 2));  // in between: inferno's red-purple
}

struct PostCase {
  const char* name;
  std::vector<std::string> sets;
};

class FramePost : public test::GpuSuite, public ::testing::WithParamInterface<PostCase> {};

// Each tone mapping and gamma, an orthographic camera, the light off: the frame still agrees.
TEST_P(FramePost, Passes) {
  scene::Scene s = scene::defaultScene(GetParam().sets);
  s.width = 96;
  s.height = 64;
  render::Renderer renderer(s, frameCheckRendererOptions());
  expectPasses(checkFrame(renderer.renderRecorded(), renderer));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, FramePost,
    ::testing::Values(
        PostCase{"reinhard_gamma22", {"post.tone_mapping=reinhard", "post.gamma=\"2.2\""}},
        PostCase{"pbr_neutral_exposure", {"post.tone_mapping=pbr-neutral", "post.exposure=2.5"}},
        PostCase{"no_tone_mapping_linear", {"post.tone_mapping=none", "post.gamma=none"}},
        PostCase{"orthographic", {"camera.projection=orthographic", "camera.height=2.4"}},
        PostCase{"light_off_no_maps", {"light.enabled=false", "entities.sphere.material.maps={}"}}),
    [](const auto& p) { return std::string(p.param.name); });

// The frame is checked in strips when it has more pixels than one pass records: the strips
// join without a seam (the same numbers as one strip).
TEST_F(FrameCheck, StripsJoinSeamlessly) {
  render::Renderer renderer(frameCheckScene(64, 40), frameCheckRendererOptions());
  const render::Frame whole = renderer.renderRecorded();
  const render::Frame strips = renderer.renderRecorded(64 * 7);
  ASSERT_EQ(whole.records.size(), strips.records.size());
  for (size_t i = 0; i < whole.records.size(); ++i)
    ASSERT_EQ(std::memcmp(&whole.records[i], &strips.records[i], sizeof(render::PixelRecord)), 0)
        << "pixel " << i;
}

// The lab's scene over the shared assets: glTF models with and without tangents (the Lantern
// has them, DamagedHelmet is normal-mapped through the cotangent frame), real texture sets, an
// HDR environment.
TEST_F(FrameCheck, LabScenePasses) {
  PBRCHECK_REQUIRE_ASSET(helmet, "models/DamagedHelmet/glTF/DamagedHelmet.gltf");
  PBRCHECK_REQUIRE_ASSET(lantern, "models/Lantern/glTF/Lantern.gltf");
  PBRCHECK_REQUIRE_ASSET(env, "env/rooitou_park_1k.hdr");
  PBRCHECK_REQUIRE_ASSET(mesh, "textures/metal_mesh_008/opacitymap.jpg");
  scene::Scene s = scene::loadScene(std::filesystem::path(PBRCHECK_SOURCE_DIR) / "scenes/lab.json");
  s.width = 160;
  s.height = 90;
  render::Renderer renderer(s, frameCheckRendererOptions());
  const FrameComparison c = checkFrame(renderer.renderRecorded(), renderer);
  expectPasses(c);
  EXPECT_LT(c.background, c.pixels);
}

}  // namespace
}  // namespace pbrcheck::check
