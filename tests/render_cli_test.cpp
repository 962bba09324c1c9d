// `pbrcheck render` as a user runs it: the frames it writes, --set overrides, --check, the lab's
// scene, and bad input (exit 2, the file and the problem named, nothing written).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <OpenImageIO/imageio.h>

#include <fstream>

#include "support/assets.h"
#include "support/fixtures.h"
#include "support/results.h"
#include "support/run_command.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;
using test::runPbrcheck;
const std::string kSmall = " --width 160 --height 90 --bake-size 32";

class RenderCli : public test::TempDirTest {
 protected:
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  // The render stage's parameters (the scene, the draws) and images, as render.json holds them.
  nlohmann::json renderJson(const std::string& out) const {
    const auto doc = test::readResult(dir_ / out / "render.json");
    EXPECT_EQ(doc.tool, "pbrcheck render");
    const auto j = nlohmann::json::parse(test::slurp(dir_ / out / "render.json"));
    nlohmann::json stage = j["stages"][0]["parameters"];
    for (const auto& im : j["stages"][0]["images"])
      stage["images"][im["file"].get<std::string>()] = im;
    return stage;
  }
};

// The linear frame is RGBA 32-bit float EXR, the display frame 8-bit RGB PNG, at the size asked.
TEST_F(RenderCli, DefaultSceneWritesLinearAndDisplayFrames) {
  const auto r = runPbrcheck("render -o " + path("out") + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  auto exr = OIIO::ImageInput::open(path("out/frame.exr"));
  ASSERT_TRUE(exr);
  EXPECT_EQ(exr->spec().width, 160);
  EXPECT_EQ(exr->spec().height, 90);
  EXPECT_EQ(exr->spec().nchannels, 4);
  EXPECT_EQ(exr->spec().format, OIIO::TypeDesc::FLOAT);
  auto png = OIIO::ImageInput::open(path("out/frame.png"));
  ASSERT_TRUE(png);
  EXPECT_EQ(png->spec().nchannels, 3);
  EXPECT_EQ(png->spec().format, OIIO::TypeDesc::UINT8);
  const auto j = renderJson("out");
  EXPECT_EQ(j["scene"]["width"].get<int>(), 160);
  EXPECT_EQ(j["draws"].size(), 1u);
  EXPECT_EQ(j["draws"][0]["entity"], "sphere");
  EXPECT_TRUE(j["draws"][0]["displaced"].get<bool>());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "out"), fs::directory_iterator()), 4)
      << "frame.exr, frame.png, render.json, the marker .pbrcheck-output and no temporary file";
  EXPECT_TRUE(fs::exists(dir_ / "out" / ".pbrcheck-output"));
}

// Deterministic: the same scene gives the same pixels, run after run.
TEST_F(RenderCli, SameSceneSamePixels) {
  ASSERT_EQ(runPbrcheck("render -o " + path("a") + kSmall).exit_code, 0);
  ASSERT_EQ(runPbrcheck("render -o " + path("b") + kSmall).exit_code, 0);
  EXPECT_EQ(renderJson("a")["images"], renderJson("b")["images"]);
}

// --set changes one value of the scene, and the frame with it.
TEST_F(RenderCli, SetOverridesASceneValue) {
  ASSERT_EQ(runPbrcheck("render -o " + path("a") + kSmall).exit_code, 0);
  const auto r = runPbrcheck("render -o " + path("b") + kSmall +
                             " --set entities.sphere.material.roughness=0.3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = renderJson("b");
  EXPECT_FLOAT_EQ(j["scene"]["entities"][1]["material"]["roughness"].get<float>(), 0.3f);
  EXPECT_NE(j["images"]["frame.exr"], renderJson("a")["images"]["frame.exr"]);
}

// --check recomputes every pixel: it passes on the shipped shaders and writes its error image.
TEST_F(RenderCli, CheckPassesAndWritesTheErrorImage) {
  const auto r = runPbrcheck("render --check -o " + path("out") + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("Pixel check"), std::string::npos);
  const auto doc = test::readResult(path("out/check.json"));
  EXPECT_TRUE(doc.pass());
  ASSERT_EQ(doc.stages.size(), 1u);
  EXPECT_EQ(doc.stages[0].id, "render-check");
  EXPECT_EQ(doc.stages[0].parameters["pixels"].get<int>(), 160 * 90);
  EXPECT_EQ(doc.stages[0].rows.size(), 8u);
  for (const char* f : {"error.exr", "error.png"}) EXPECT_TRUE(fs::exists(dir_ / "out" / f)) << f;
}

// A frame mutant given as a stand-in file makes --check fail with exit 1 (a check, not an input,
// failed).
TEST_F(RenderCli, CheckFailsWithExitOneOnAMutatedShader) {
  const fs::path shader = fs::path(PBRCHECK_SOURCE_DIR) / "brdf/tonemap.glsl";
  std::string text = test::slurp(shader);
  const std::string find = "return encodeDisplay(toneMap(";
  ASSERT_NE(text.find(find), std::string::npos);
  text.replace(text.find(find), find.size(), "return 0.5 * encodeDisplay(toneMap(");
  write("tonemap.glsl", text);
  const auto r = runPbrcheck("render --check -o " + path("out") + kSmall +
                             " --shader brdf/tonemap.glsl=" + path("tonemap.glsl"));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL"), std::string::npos) << r.out;
}

TEST_F(RenderCli, LabSceneRendersFromTheSharedAssets) {
  PBRCHECK_REQUIRE_ASSET(helmet, "models/DamagedHelmet/glTF/DamagedHelmet.gltf");
  PBRCHECK_REQUIRE_ASSET(lantern, "models/Lantern/glTF/Lantern.gltf");
  PBRCHECK_REQUIRE_ASSET(env, "env/rooitou_park_1k.hdr");
  const auto r = runPbrcheck("render " + std::string(PBRCHECK_SOURCE_DIR) + "/scenes/lab.json -o " +
                             path("out") + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = renderJson("out");
  std::set<std::string> entities;
  for (const auto& d : j["draws"]) entities.insert(d["entity"].get<std::string>());
  EXPECT_EQ(entities, (std::set<std::string>{"helmet", "lantern", "sphere"}));
}

// --- Bad input: exit 2, the file and the problem named, no output written ---------------------

struct BadInput {
  const char* name;
  const char* scene;     // the scene file's text ("" for none: the default scene)
  const char* args;      // more arguments
  const char* expected;  // in the message
};

class RenderBadInput : public test::TempDirTest, public ::testing::WithParamInterface<BadInput> {};

TEST_P(RenderBadInput, ExitsTwoNamingTheProblemAndWritesNothing) {
  const BadInput& c = GetParam();
  std::string args = "render -o " + path("out") + kSmall + " " + c.args;
  if (*c.scene) {
    std::ofstream(dir_ / "scene.json") << c.scene;
    args += " " + path("scene.json");
  }
  const auto r = runPbrcheck(args);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "frame.exr"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "frame.png"));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RenderBadInput,
    ::testing::Values(
        BadInput{"malformed_json", "{\"width\": 64,", "", "scene.json"},
        BadInput{"unknown_key", R"({"widht": 64})", "", "/widht"},
        BadInput{"wrong_type", R"({"camera": {"fovy": "wide"}})", "", "/camera/fovy"},
        BadInput{"bad_value",
                 R"({"entities": [{"name": "s", "mesh": {"type": "uv_sphere"},
                     "material": {"roughness": 1.5}}]})",
                 "", "/entities/0/material/roughness"},
        BadInput{"missing_texture",
                 R"({"entities": [{"name": "s", "mesh": {"type": "uv_sphere"},
                     "material": {"maps": {"albedo": "nowhere.png"}}}]})",
                 "", "nowhere.png"},
        BadInput{"missing_environment", R"({"environment": {"source": "sky.hdr"}})", "", "sky.hdr"},
        BadInput{"missing_gltf",
                 R"({"entities": [{"name": "m", "mesh": {"type": "gltf", "file": "m.gltf"}}]})", "",
                 "m.gltf"},
        BadInput{"missing_scene_file", "", "nowhere.json", "nowhere.json"},
        BadInput{"unknown_entity_in_set", "", "--set entities.cube.enabled=false", "cube"},
        BadInput{"set_without_value", "", "--set camera.fovy", "camera.fovy"}),
    [](const auto& p) { return std::string(p.param.name); });

// A glTF whose texture file is missing: exit 2 naming the model and the image.
TEST_F(RenderCli, GltfWithAMissingTextureIsAnInputError) {
  const fs::path src = fs::path(PBRCHECK_SOURCE_DIR) / "tests/data/gltf";
  write("tri.gltf", R"({
    "asset": {"version": "2.0"},
    "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]}],
    "images": [{"uri": "gone.png"}], "textures": [{"source": 0}],
    "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
    "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})");
  write("scene.json", R"({"entities": [{"name": "tri", "mesh": {"type": "gltf", "file": "tri.gltf"},
                            "material": {"maps": {"albedo": true}}}]})");
  const auto r = runPbrcheck("render " + path("scene.json") + " -o " + path("out") + kSmall);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("tri.gltf"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gone.png"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "frame.exr"));
}

}  // namespace
}  // namespace pbrcheck
