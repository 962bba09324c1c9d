// The pixel-level check of whole frames: with the shipped shaders every pixel of a frame agrees
// with the double-precision reference within its fp32 bound, stage by stage, under every camera,
// tone mapping and gamma; the error image covers the frame. (That it catches bugs:
// frame_mutation_test.)
#include <gtest/gtest.h>

#include "check/frame_stage.h"
#include "scene/scene.h"
#include "support/assets.h"
#include "support/fixtures.h"

namespace pbrcheck::check {
namespace {

class FrameCheck : public test::GpuSuite {};

void expectPasses(const FrameComparison& c) {
  for (const auto& r : c.rows)
    EXPECT_TRUE(r.stats.pass()) << r.stats.term << ": " << r.stats.failures << " failures, worst "
                                << r.stats.max_bound_ratio << " x its tolerance at " << r.where;
}

// Every stage of the pixel model has its row, and every row passes on the shipped shaders.
TEST_F(FrameCheck, ShippedShadersPassEveryRow) {
  const scene::Scene s = frameCheckScene();
  render::Renderer renderer(s, frameCheckRendererOptions());
  const FrameComparison c = checkFrame(renderer.renderRecorded(), renderer);
  expectPasses(c);
  for (const char* row : {"position", "setupMaterial", "perturbNormal", "shadePointLight",
                          "computeIBL", "combineLighting", "skybox", "displayColor"})
    EXPECT_NE(c.find(row), nullptr) << row;
  // The sphere covers part of the frame and the skybox the rest; every pixel is displayed.
  EXPECT_EQ(c.pixels, int64_t{s.width} * s.height);
  EXPECT_GT(c.background, 0);
  EXPECT_LT(c.background, c.pixels * 9 / 10);
  EXPECT_EQ(c.find("displayColor")->stats.values, 3 * c.pixels);
  EXPECT_EQ(c.find("skybox")->stats.values, 6 * c.background);
  EXPECT_EQ(c.find("combineLighting")->stats.values, 4 * (c.pixels - c.background));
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

// Every value of two frames, linear and display, within 1e-6 (the same GL calls on the same
// driver: in practice bit for bit).
void expectSameFrame(const render::Frame& a, const render::Frame& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  ASSERT_EQ(a.linear.pixels.size(), b.linear.pixels.size());
  ASSERT_EQ(a.display.pixels.size(), b.display.pixels.size());
  float worst = 0.0f;
  for (size_t i = 0; i < a.linear.pixels.size(); ++i)
    worst = std::max(worst, std::abs(a.linear.pixels[i] - b.linear.pixels[i]));
  for (size_t i = 0; i < a.display.pixels.size(); ++i)
    worst = std::max(worst, std::abs(a.display.pixels[i] - b.display.pixels[i]));
  EXPECT_LE(worst, 1e-6f);
}

void expectSameDraws(const render::Renderer& a, const render::Renderer& b) {
  ASSERT_EQ(a.draws().size(), b.draws().size());
  for (size_t k = 0; k < a.draws().size(); ++k) {
    const render::DrawInfo &x = a.draws()[k], &y = b.draws()[k];
    EXPECT_EQ(x.entity, y.entity);
    EXPECT_EQ(x.model, y.model) << x.entity;
    EXPECT_EQ(x.color, y.color) << x.entity;
    EXPECT_EQ(x.roughness, y.roughness) << x.entity;
    EXPECT_EQ(x.metalness, y.metalness) << x.entity;
    EXPECT_EQ(x.emissive, y.emissive) << x.entity;
    EXPECT_EQ(x.opacity, y.opacity) << x.entity;
    EXPECT_EQ(x.normal_scale, y.normal_scale) << x.entity;
    EXPECT_EQ(x.maps, y.maps) << x.entity;
    EXPECT_EQ(x.transparent, y.transparent) << x.entity;
    EXPECT_EQ(x.displaced, y.displaced) << x.entity;
  }
}

// The sphere's every material factor and its transform changed through Renderer::update (what
// the viewer's sliders do): the frame is a new Renderer's frame of the same scene, the pixel check
// passes on it, an opacity below 1 makes the sphere transparent and 1 opaque again.
TEST_F(FrameCheck, InPlaceChangeIsAFreshRenderersFrame) {
  const scene::Scene s0 = frameCheckScene(96, 64), opaque = scene::defaultScene();
  scene::Scene s1 = s0;
  s1.entities[1].material.maps = opaque.entities[1].material.maps;  // no opacity map
  scene::Scene s2 = s1;
  scene::Entity& sphere = s2.entities[1];
  ASSERT_EQ(sphere.name, "sphere");
  sphere.material.roughness = 0.35f;
  sphere.material.metalness = 0.2f;
  sphere.material.color = {0.9f, 0.5f, 0.3f};
  sphere.material.emissive = {0.3f, 0.1f, 0.0f};
  sphere.material.emissive_strength = 2.0f;
  sphere.material.opacity = 0.6f;
  sphere.material.normal_scale = 0.5f;
  sphere.material.displacement_scale = 0.06f;
  sphere.transform = {{0.1f, -0.05f, 0.2f}, {10.0f, 20.0f, 5.0f}, {1.1f, 0.9f, 1.0f}};
  s2.camera.position = {0.3f, 0.6f, 3.0f};
  s2.post.exposure = 1.7f;

  render::Renderer renderer(s1, frameCheckRendererOptions());
  const render::Frame before = renderer.render();
  ASSERT_FALSE(renderer.draws().at(0).transparent);
  ASSERT_FALSE(render::needsRebuild(s1, s2));
  ASSERT_TRUE(renderer.update(s2));
  EXPECT_EQ(scene::toJson(renderer.scene()), scene::toJson(s2));
  EXPECT_TRUE(renderer.draws().at(0).transparent) << "opacity 0.6";
  const render::Frame changed = renderer.render();
  {
    render::Renderer fresh(s2, frameCheckRendererOptions());
    expectSameDraws(renderer, fresh);
    expectSameFrame(changed, fresh.render());
  }
  expectPasses(checkFrame(renderer.renderRecorded(), renderer));

  // Back: opaque again, the first frame again.
  ASSERT_TRUE(renderer.update(s1));
  EXPECT_FALSE(renderer.draws().at(0).transparent);
  expectSameFrame(renderer.render(), before);
  // The opacity map (another map switched on) is a new Renderer's: refused, nothing changed.
  EXPECT_TRUE(render::needsRebuild(s1, s0));
  EXPECT_FALSE(renderer.update(s0));
  EXPECT_EQ(scene::toJson(renderer.scene()), scene::toJson(s1));
}

// What needs a new Renderer (a load, an upload or a bake) and what does not.
TEST(RendererNeedsRebuild, LoadsUploadsAndBakesOnly) {
  const scene::Scene s = scene::defaultScene();
  const auto with = [&](const std::string& set) { return scene::defaultScene({set}); };
  for (const char* set :
       {"entities.sphere.material.maps.albedo=false", "entities.sphere.material.maps.normal=false",
        "entities.sphere.material.maps.roughness={\"enabled\": true, \"channel\": 1}",
        "entities.sphere.enabled=false", "entities.skybox.enabled=false",
        "entities.sphere.mesh.segments=32", "environment.source=builtin:studio",
        "light.show_mesh=true"})
    EXPECT_TRUE(render::needsRebuild(s, with(set))) << set;
  for (const char* set :
       {"entities.sphere.material.roughness=0.9", "entities.sphere.material.metalness=0.1",
        "entities.sphere.material.color=[1, 0, 0]", "entities.sphere.material.emissive=[1, 1, 0]",
        "entities.sphere.material.emissive_strength=3", "entities.sphere.material.opacity=0.5",
        "entities.sphere.material.normal_scale=0.2",
        "entities.sphere.material.displacement_scale=0.1", "entities.sphere.material.preset=x",
        "entities.sphere.transform.translation=[1, 0, 0]", "entities.sphere.transform.scale=2",
        "camera.fovy=60", "light.intensity=3", "light.enabled=false", "post.exposure=2",
        "environment.intensity=0.5", "width=64"})
    EXPECT_FALSE(render::needsRebuild(s, with(set))) << set;
}

// The benchmark's override stays over an in-place change: the scene's roughness is the
// reference again only when the override is cleared.
TEST_F(FrameCheck, MaterialOverrideStaysOverAnUpdate) {
  scene::Scene s = frameCheckScene(32, 32);
  render::Renderer renderer(s, frameCheckRendererOptions());
  renderer.setMaterialOverride(0.2f, std::nullopt);
  s.entities[1].material.roughness = 0.7f;
  s.entities[1].material.metalness = 0.4f;
  ASSERT_TRUE(renderer.update(s));
  EXPECT_FLOAT_EQ(renderer.draws().at(0).roughness, 0.2f);
  EXPECT_FLOAT_EQ(renderer.draws().at(0).metalness, 0.4f);
  renderer.setMaterialOverride(std::nullopt, std::nullopt);
  EXPECT_FLOAT_EQ(renderer.draws().at(0).roughness, 0.7f);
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

// The lab's glTF models changed in place (their factors are the scene's times the model's, the
// helmet's glow the model's until the scene sets one, the Lantern's opacity 0.75 back to 1): a
// new Renderer's frame, and the pixel check passes.
TEST_F(FrameCheck, LabSceneInPlaceChangeIsAFreshRenderersFrame) {
  PBRCHECK_REQUIRE_ASSET(helmet, "models/DamagedHelmet/glTF/DamagedHelmet.gltf");
  PBRCHECK_REQUIRE_ASSET(lantern, "models/Lantern/glTF/Lantern.gltf");
  PBRCHECK_REQUIRE_ASSET(env, "env/rooitou_park_1k.hdr");
  PBRCHECK_REQUIRE_ASSET(mesh, "textures/metal_mesh_008/opacitymap.jpg");
  scene::Scene s = scene::loadScene(std::filesystem::path(PBRCHECK_SOURCE_DIR) / "scenes/lab.json");
  s.width = 160;
  s.height = 90;
  render::Renderer renderer(s, frameCheckRendererOptions());
  for (auto& e : s.entities) {
    if (e.name == "helmet") {
      e.material.roughness = 0.6f;
      e.material.emissive = {0.5f, 0.2f, 0.1f};
      e.transform.rotation_degrees = {0.0f, 30.0f, 0.0f};
    } else if (e.name == "lantern") {
      e.material.opacity = 1.0f;
      e.material.color = {0.8f, 0.8f, 1.0f};
      e.transform.translation += glm::vec3(0.0f, 0.2f, 0.3f);
    } else if (e.name == "sphere") {
      e.material.displacement_scale = 0.04f;
      e.material.metalness = 0.5f;
    }
  }
  ASSERT_TRUE(renderer.update(s));
  {
    render::Renderer fresh(s, frameCheckRendererOptions());
    expectSameDraws(renderer, fresh);
    expectSameFrame(renderer.render(), fresh.render());
  }
  expectPasses(checkFrame(renderer.renderRecorded(), renderer));
}

}  // namespace
}  // namespace pbrcheck::check
