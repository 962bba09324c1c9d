// Scene files, --set overrides, the default and lab scenes, and transforms (scene/scene.h).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <glm/vec4.hpp>

#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <string>

#include "ibl/environments.h"
#include "io/error.h"
#include "io/json_reader.h"
#include "scene/scene.h"

namespace glm {
// Readable failures for the vectors compared below.
inline void PrintTo(const vec3& v, std::ostream* os) {
  *os << "[" << v.x << ", " << v.y << ", " << v.z << "]";
}
}  // namespace glm

namespace pbrcheck::scene {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSourceDir = PBRCHECK_SOURCE_DIR;

// Every field of two scenes, so that a field the JSON forgets fails here.
void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.environment.source, b.environment.source);
  EXPECT_EQ(a.environment.intensity, b.environment.intensity);
  EXPECT_EQ(a.camera.perspective, b.camera.perspective);
  EXPECT_EQ(a.camera.position, b.camera.position);
  EXPECT_EQ(a.camera.target, b.camera.target);
  EXPECT_EQ(a.camera.up, b.camera.up);
  EXPECT_EQ(a.camera.fovy_degrees, b.camera.fovy_degrees);
  EXPECT_EQ(a.camera.height, b.camera.height);
  EXPECT_EQ(a.camera.near, b.camera.near);
  EXPECT_EQ(a.camera.far, b.camera.far);
  ASSERT_EQ(a.entities.size(), b.entities.size());
  for (size_t i = 0; i < a.entities.size(); ++i) {
    SCOPED_TRACE("entity " + a.entities[i].name);
    const Entity &x = a.entities[i], &y = b.entities[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.enabled, y.enabled);
    EXPECT_EQ(x.transform.translation, y.transform.translation);
    EXPECT_EQ(x.transform.rotation_degrees, y.transform.rotation_degrees);
    EXPECT_EQ(x.transform.scale, y.transform.scale);
    EXPECT_EQ(x.mesh.kind, y.mesh.kind);
    EXPECT_EQ(x.mesh.segments, y.mesh.segments);
    EXPECT_EQ(x.mesh.file, y.mesh.file);
    const Material &m = x.material, &n = y.material;
    EXPECT_EQ(m.color, n.color);
    EXPECT_EQ(m.roughness, n.roughness);
    EXPECT_EQ(m.metalness, n.metalness);
    EXPECT_EQ(m.emissive, n.emissive);
    EXPECT_EQ(m.emissive_strength, n.emissive_strength);
    EXPECT_EQ(m.opacity, n.opacity);
    EXPECT_EQ(m.displacement_scale, n.displacement_scale);
    EXPECT_EQ(m.normal_scale, n.normal_scale);
    EXPECT_EQ(m.preset, n.preset);
    for (int k = 0; k < kMapKinds; ++k) {
      SCOPED_TRACE(std::string("map ") + mapName(static_cast<MapKind>(k)));
      EXPECT_EQ(m.maps[k].enabled, n.maps[k].enabled);
      EXPECT_EQ(m.maps[k].file, n.maps[k].file);
      EXPECT_EQ(m.maps[k].channel, n.maps[k].channel);
    }
  }
  EXPECT_EQ(a.light.enabled, b.light.enabled);
  EXPECT_EQ(a.light.show_mesh, b.light.show_mesh);
  EXPECT_EQ(a.light.position, b.light.position);
  EXPECT_EQ(a.light.color, b.light.color);
  EXPECT_EQ(a.light.intensity, b.light.intensity);
  EXPECT_EQ(a.light.range, b.light.range);
  EXPECT_EQ(a.post.tone_mapping, b.post.tone_mapping);
  EXPECT_EQ(a.post.exposure, b.post.exposure);
  EXPECT_EQ(a.post.gamma, b.post.gamma);
}

void expectRoundTrip(const Scene& s) {
  const json j = toJson(s);
  const Scene back = parseScene(j, "saved.json", "/nonexistent");  // every path is absolute
  expectSameScene(back, s);
  EXPECT_EQ(toJson(back), j);
}

// A fresh folder of its own for every test (mkdtemp), and PBRCHECK_ASSETS restored afterwards.
class SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = (fs::temp_directory_path() / "pbrcheck_scene_test_XXXXXX").string();
    ASSERT_NE(::mkdtemp(name.data()), nullptr);
    dir_ = name;
    if (const char* a = std::getenv("PBRCHECK_ASSETS")) saved_assets_ = a;
  }
  void TearDown() override {
    fs::remove_all(dir_);
    if (saved_assets_)
      ::setenv("PBRCHECK_ASSETS", saved_assets_->c_str(), 1);
    else
      ::unsetenv("PBRCHECK_ASSETS");
  }

  // Creates the file (and its folders) with some bytes: scenes only check that files exist.
  fs::path touch(const std::string& relative) const {
    const fs::path p = dir_ / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "x";
    return p;
  }

  Scene parse(const std::string& text) const {
    return parseScene(parseJson(text, "scene.json"), "scene.json", dir_);
  }

  std::string errorOf(const std::string& text) const {
    try {
      parse(text);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }

  fs::path dir_;

 private:
  std::optional<std::string> saved_assets_;
};

std::string overrideError(json doc, const std::string& assignment) {
  try {
    applyOverride(doc, assignment);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// --- The default scene ------------------------------------------------------------------------

// scenes/default.json is the built-in default written out: the two cannot drift apart.
TEST_F(SceneTest, DefaultFileEqualsTheBuiltInDefault) {
  const fs::path file = kSourceDir / "scenes" / "default.json";
  EXPECT_EQ(parseJsonFile(file), defaultSceneJson());
  expectSameScene(loadScene(file), defaultScene());
}

// The default is what scene.h documents: the procedural sphere under builtin:sky, the skybox and
// the point light, needing no files.
TEST_F(SceneTest, DefaultSceneHasTheDocumentedContent) {
  const Scene s = defaultScene();
  EXPECT_EQ(s.width, 1280);
  EXPECT_EQ(s.height, 720);
  EXPECT_EQ(s.environment.source, "builtin:sky");
  EXPECT_TRUE(s.camera.perspective);
  EXPECT_EQ(s.camera.position, glm::vec3(0.0f, 0.4f, 3.2f));
  EXPECT_EQ(s.camera.target, glm::vec3(0.0f));
  EXPECT_EQ(s.camera.fovy_degrees, 45.0f);
  ASSERT_EQ(s.entities.size(), 2u);
  EXPECT_EQ(s.entities[0].name, "skybox");
  EXPECT_EQ(s.entities[0].mesh.kind, MeshKind::kSkybox);
  const Entity* sphere = s.find("sphere");
  ASSERT_NE(sphere, nullptr);
  EXPECT_EQ(sphere->mesh.kind, MeshKind::kUvSphere);
  EXPECT_EQ(sphere->mesh.segments, 128);
  EXPECT_EQ(sphere->material.color, glm::vec3(1.0f));
  EXPECT_EQ(sphere->material.roughness, 1.0f);
  EXPECT_EQ(sphere->material.metalness, 1.0f);
  EXPECT_EQ(sphere->material.displacement_scale, 0.03f);
  EXPECT_EQ(sphere->material.preset, "procedural");
  for (int k = 0; k < kMapKinds; ++k) {
    const MapKind kind = static_cast<MapKind>(k);
    SCOPED_TRACE(mapName(kind));
    EXPECT_EQ(sphere->material.map(kind).enabled,
              kind != MapKind::kOpacity && kind != MapKind::kEmissive);
    EXPECT_EQ(sphere->material.map(kind).file, "") << "the procedural maps need no file";
  }
  EXPECT_TRUE(s.light.enabled);
  EXPECT_EQ(s.light.position, glm::vec3(2.0f, 2.5f, 3.0f));
  EXPECT_EQ(s.light.intensity, 15.0f);
  EXPECT_EQ(s.light.range, 20.0f);
  EXPECT_EQ(s.light.color, glm::vec3(1.0f, 0.95f, 0.9f));
  EXPECT_EQ(s.post.tone_mapping, ToneMapping::kAces);
  EXPECT_EQ(s.post.exposure, 1.0f);
  EXPECT_EQ(s.post.gamma, Gamma::kSrgb);
}

// An empty file is scene.h's defaults with no entities.
TEST_F(SceneTest, AbsentKeysKeepTheDefaultsOfTheHeader) {
  expectSameScene(parse("{}"), Scene{});
  const Scene s = parse(R"({"entities": [{"name": "a"}], "camera": {"fovy": 30}})");
  expectSameScene(s, [] {
    Scene expected;
    expected.camera.fovy_degrees = 30.0f;
    expected.entities.push_back(Entity{.name = "a"});
    return expected;
  }());
}

// --- Round trip ---------------------------------------------------------------------------------

// toJson writes every field: parsing it again gives the same scene, for the default and for a
// scene where every field differs from its default.
TEST_F(SceneTest, ToJsonRoundTripsThroughParseScene) {
  expectRoundTrip(defaultScene());
  touch("model.gltf");
  touch("tex/a.png");
  touch("env.hdr");
  const Scene s = parse(R"({
    "width": 640, "height": 480,
    "environment": {"source": "env.hdr", "intensity": 0.5},
    "camera": {"projection": "orthographic", "position": [1, 2, 3], "target": [0, 1, 0],
               "up": [0, 0, 1], "fovy": 30, "height": 4, "near": 0.1, "far": 50},
    "entities": [
      {"name": "model", "enabled": false,
       "transform": {"translation": [1, -2, 3.5], "rotation": [10, 20, 30], "scale": [1, 2, 3]},
       "mesh": {"type": "gltf", "file": "model.gltf"},
       "material": {"color": [0.1, 0.2, 0.3], "roughness": 0.25, "metalness": 0.75,
                    "emissive": [2, 3, 4], "emissive_strength": 5, "opacity": 0.6,
                    "displacement_scale": 0.1, "normal_scale": -0.5, "preset": "custom",
                    "maps": {"albedo": {"enabled": false, "file": "tex/a.png", "channel": 2},
                             "normal": "tex/a.png", "roughness": true,
                             "metalness": {"channel": 1}, "ao": false,
                             "emissive": {"file": "tex/a.png"}, "opacity": "tex/a.png",
                             "displacement": {"enabled": true, "channel": 0}}}},
      {"name": "ball", "transform": {"scale": 0.5}, "mesh": {"type": "uv_sphere", "segments": 7}},
      {"name": "sky", "mesh": {"type": "skybox"}}
    ],
    "light": {"enabled": false, "show_mesh": true, "position": [-1, 5, 2], "color": [3, 2, 1],
              "intensity": 0, "range": 0.5},
    "post": {"tone_mapping": "pbr-neutral", "exposure": 2.5, "gamma": "2.2"}
  })");
  EXPECT_FALSE(s.camera.perspective);
  EXPECT_EQ(s.environment.source, (dir_ / "env.hdr").string());
  EXPECT_EQ(s.entities[0].mesh.file, (dir_ / "model.gltf").string());
  EXPECT_EQ(s.entities[0].material.map(MapKind::kEmissive).file, (dir_ / "tex/a.png").string());
  EXPECT_TRUE(s.entities[0].material.map(MapKind::kEmissive).enabled)
      << "a map given as an object is enabled unless it says otherwise";
  EXPECT_EQ(s.entities[1].transform.scale, glm::vec3(0.5f)) << "one number scales all axes";
  EXPECT_EQ(s.post.gamma, Gamma::kPower22);
  expectRoundTrip(s);
}

// Saved numbers are the shortest decimals of their floats, not the floats' binary expansions.
TEST_F(SceneTest, ToJsonWritesFloatsAsTheirShortestDecimals) {
  const json j = toJson(defaultScene());
  EXPECT_EQ(j["light"]["color"].dump(), "[1.0,0.95,0.9]");
  EXPECT_EQ(j["entities"][1]["material"]["displacement_scale"].dump(), "0.03");
}

// --- Errors -------------------------------------------------------------------------------------

// Every error names the scene file, the JSON path and the problem.
TEST_F(SceneTest, UnknownKeysAndWrongTypesAreErrors) {
  EXPECT_EQ(errorOf(R"({"camera": {"fov": 60}})"),
            "scene.json: /camera/fov: unknown key (allowed here: projection, position, target, "
            "up, fovy, height, near, far)");
  EXPECT_EQ(errorOf(R"({"lights": {}})"),
            "scene.json: /lights: unknown key (allowed here: width, height, environment, "
            "camera, entities, light, post)");
  EXPECT_EQ(errorOf(R"({"light": {"intensity": "bright"}})"),
            "scene.json: /light/intensity: expected a number, got a string");
  EXPECT_EQ(errorOf(R"({"width": 12.5})"), "scene.json: /width: expected an integer, got a number");
  EXPECT_EQ(errorOf(R"({"entities": {}})"),
            "scene.json: /entities: expected an array, got an object");
  EXPECT_EQ(errorOf(R"({"light": {"color": [1, 0]}})"),
            "scene.json: /light/color: expected 3 numbers, got 2");
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a", "transform": {"scale": "big"}}]})"),
            "scene.json: /entities/0/transform/scale: expected a number or an array of 3 numbers");
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a", "material": {"maps": {"normal": 1}}}]})"),
            "scene.json: /entities/0/material/maps/normal: expected an object, true or false, or "
            "a file name");
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a", "material": {"maps": {"bump": true}}}]})"),
            "scene.json: /entities/0/material/maps/bump: unknown key (allowed here: albedo, "
            "normal, roughness, metalness, ao, emissive, opacity, displacement)");
  EXPECT_EQ(errorOf(R"({"post": {"tone_mapping": "filmic"}})"),
            "scene.json: /post/tone_mapping: unknown value \"filmic\" (allowed: none, reinhard, "
            "aces, pbr-neutral)");
  EXPECT_EQ(errorOf("[]"), "scene.json: /: expected an object, got an array");
}

TEST_F(SceneTest, ValuesOutOfRangeAreErrors) {
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a", "material": {"roughness": -0.1}}]})"),
            "scene.json: /entities/0/material/roughness: value -0.1 is out of range [0, 1]");
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a", "material": {"color": [1, 1.5, 0]}}]})"),
            "scene.json: /entities/0/material/color/1: value 1.5 is out of range [0, 1]");
  EXPECT_EQ(errorOf(R"({"camera": {"fovy": 0}})"),
            "scene.json: /camera/fovy: value 0 is out of range (0, 180)");
  EXPECT_EQ(errorOf(R"({"camera": {"fovy": 180}})"),
            "scene.json: /camera/fovy: value 180 is out of range (0, 180)");
  EXPECT_EQ(errorOf(R"({"camera": {"near": 5, "far": 5}})"),
            "scene.json: /camera: near (5) must be less than far (5)");
  EXPECT_EQ(errorOf(R"({"camera": {"near": 200}})"),
            "scene.json: /camera: near (200) must be less than far (100)")
      << "a near beyond the default far";
  EXPECT_EQ(errorOf(R"({"camera": {"near": 1e-50}})"),
            "scene.json: /camera/near: value 1e-50 is too small for a float: it would be stored as "
            "0 or a denormal (the smallest normal float is 1.17549e-38)")
      << "a value that underflows the float that is stored is named as such";
  EXPECT_EQ(errorOf(R"({"light": {"range": 1e-300}})"),
            "scene.json: /light/range: value 1e-300 is too small for a float: it would be stored "
            "as 0 or a denormal (the smallest normal float is 1.17549e-38)");
  EXPECT_EQ(errorOf(R"({"light": {"range": 0}})"),
            "scene.json: /light/range: value 0 is out of range (0, inf)");
  EXPECT_EQ(errorOf(R"({"light": {"intensity": 1e39}})"),
            "scene.json: /light/intensity: value 1e+39 does not fit in a float");
  EXPECT_EQ(errorOf(R"({"height": 0})"), "scene.json: /height: value 0 is out of range [1, 16384]");
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a", "mesh": {"segments": 3}}]})"),
            "scene.json: /entities/0/mesh/segments: value 3 is out of range [4, 4096]");
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a", "mesh": {"segments": 4097}}]})"),
            "scene.json: /entities/0/mesh/segments: value 4097 is out of range [4, 4096]");
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a", "mesh": {"type": "skybox", "segments": 8}}]})"),
            "scene.json: /entities/0/mesh/segments: unknown key (allowed here: type)");
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a", "transform": {"scale": [1, 0, 1]}}]})"),
            "scene.json: /entities/0/transform/scale/1: a scale of 0 flattens the mesh");
  EXPECT_EQ(errorOf(R"({"camera": {"position": [1, 1, 1], "target": [1, 1, 1]}})"),
            "scene.json: /camera: target equals position: no view direction");
  EXPECT_EQ(
      errorOf(R"({"camera": {"up": [0, 0, -2]}})"),
      "scene.json: /camera: up is zero or parallel to the view direction (target - position)");
}

TEST_F(SceneTest, EntityNamesAreRequiredUniqueAndAddressable) {
  EXPECT_EQ(errorOf(R"({"entities": [{"mesh": {"type": "skybox"}}]})"),
            "scene.json: /entities/0: missing key \"name\"");
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a"}, {"name": "b"}, {"name": "a"}]})"),
            "scene.json: /entities/2/name: duplicate entity name \"a\" (also /entities/0)");
  EXPECT_EQ(errorOf(R"({"entities": [{"name": ""}]})"),
            "scene.json: /entities/0/name: an entity name must not be empty");
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a.b"}]})"),
            "scene.json: /entities/0/name: entity name \"a.b\" contains '.', which separates the "
            "keys of --set");
}

TEST_F(SceneTest, MissingFilesAreErrorsNamingTheResolvedPath) {
  const std::string missing = (dir_ / "missing.png").string();
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a", "material": {"maps": {"albedo": true,
            "normal": {"file": "missing.png"}}}}]})"),
            "scene.json: /entities/0/material/maps/normal/file: no such file: " + missing);
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a"},
            {"name": "b", "material": {"maps": {"normal": "sub/../missing.png"}}}]})"),
            "scene.json: /entities/1/material/maps/normal: no such file: " + missing)
      << "the string form, the path normalised";
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "m", "mesh": {"type": "gltf", "file": "m.gltf"}}]})"),
            "scene.json: /entities/0/mesh/file: no such file: " + (dir_ / "m.gltf").string());
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "m", "mesh": {"type": "gltf"}}]})"),
            "scene.json: /entities/0/mesh: missing key \"file\"");
  EXPECT_EQ(errorOf(R"({"environment": {"source": "env.hdr"}})"),
            "scene.json: /environment/source: no such file: " + (dir_ / "env.hdr").string());
  EXPECT_EQ(errorOf(R"({"environment": {"source": "."}})"),
            "scene.json: /environment/source: a folder, not a file: " + (dir_ / "").string());
  EXPECT_EQ(errorOf(R"({"entities": [{"name": "a", "material": {"maps": {"ao": ""}}}]})"),
            "scene.json: /entities/0/material/maps/ao: empty file name");
}

// The built-in environments are ibl/'s, in its order, without scene/ depending on ibl/.
TEST_F(SceneTest, UnknownBuiltInEnvironmentsAreErrors) {
  std::string names;
  for (const std::string& n : ibl::builtinEnvironmentNames()) {
    EXPECT_EQ(parse(R"({"environment": {"source": "builtin:)" + n + "\"}}").environment.source,
              "builtin:" + n);
    names += (names.empty() ? "builtin:" : ", builtin:") + n;
  }
  EXPECT_EQ(errorOf(R"({"environment": {"source": "builtin:forest"}})"),
            "scene.json: /environment/source: unknown built-in environment \"builtin:forest\" "
            "(built-in: " +
                names + ")");
}

// A syntax error gives the file, line and column (parseJson's message).
TEST_F(SceneTest, SyntaxErrorsGiveLineAndColumn) {
  const fs::path file = dir_ / "bad.json";
  std::ofstream(file) << "{\n  \"width\": 12,\n  \"height\": }\n";
  try {
    loadScene(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string prefix = file.string() + ":3:13: JSON syntax error";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

// --- --set
// ----------------------------------------------------------------------------------------

TEST_F(SceneTest, OverridesSetValuesByPath) {
  const Scene s = defaultScene({"entities.sphere.material.roughness=0.3", "camera.fovy=60",
                                "light.color=[1, 0, 0]", "environment.source=builtin:studio"});
  EXPECT_EQ(s.find("sphere")->material.roughness, 0.3f);
  EXPECT_EQ(s.camera.fovy_degrees, 60.0f);
  EXPECT_EQ(s.light.color, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_EQ(s.environment.source, "builtin:studio");

  json doc = defaultSceneJson();
  applyOverride(doc, "environment.source=builtin:studio");
  EXPECT_EQ(doc["environment"]["source"], "builtin:studio") << "not JSON: a plain string";
  applyOverride(doc, "entities.sphere.enabled=false");
  EXPECT_EQ(doc["entities"][1]["enabled"], false) << "JSON: a boolean";
}

// Intermediate objects are created where the scene has none.
TEST_F(SceneTest, OverridesCreateAbsentObjects) {
  json doc = {{"width", 10}};
  applyOverride(doc, "light.intensity=3");
  EXPECT_EQ(doc, json::parse(R"({"width": 10, "light": {"intensity": 3}})"));
}

TEST_F(SceneTest, OverridesOfLoadedScenesApply) {
  const fs::path file = dir_ / "s.json";
  std::ofstream(file) << R"({"entities": [{"name": "ball"}]})";
  const Scene s = loadScene(file, {"entities.ball.mesh.segments=16", "post.gamma=\"2.2\""});
  EXPECT_EQ(s.find("ball")->mesh.segments, 16);
  EXPECT_EQ(s.post.gamma, Gamma::kPower22) << "a string that reads as JSON needs its quotes";
  EXPECT_THROW(loadScene(file, {"post.gamma=2.2"}), InputError) << "2.2 is a number";
}

TEST_F(SceneTest, BadOverridesAreErrors) {
  const json doc = defaultSceneJson();
  EXPECT_EQ(overrideError(doc, "entities.cube.enabled=false"),
            "--set entities.cube.enabled=false: no entity named \"cube\" (entities: skybox, "
            "sphere)");
  EXPECT_EQ(overrideError(json::object(), "entities.cube.enabled=false"),
            "--set entities.cube.enabled=false: no entity named \"cube\" (the scene has none)");
  EXPECT_EQ(overrideError(doc, "nope"), "--set nope: expected PATH=VALUE (e.g. camera.fovy=60)");
  EXPECT_EQ(overrideError(doc, "=1"), "--set =1: expected PATH=VALUE (e.g. camera.fovy=60)");
  EXPECT_EQ(overrideError(doc, "camera..fovy=1"),
            "--set camera..fovy=1: empty key in camera..fovy");
  EXPECT_EQ(overrideError(doc, "light.color.r=1"),
            "--set light.color.r=1: light.color is not an object");
  // The value itself is checked by the scene's strict parse.
  try {
    defaultScene({"entities.sphere.material.roughness=2"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "default scene: /entities/1/material/roughness: value 2 is out of range [0, 1]");
  }
}

// --- Paths ------------------------------------------------------------------------------------

// "$ASSETS/..." resolves against $PBRCHECK_ASSETS, other relative paths against the scene's
// folder; the scene holds them absolute and normalised.
TEST_F(SceneTest, AssetsAndRelativePathsResolve) {
  const fs::path env = touch("assets/env/fake.hdr");
  const fs::path tex = touch("assets/tex/a.png");
  const fs::path local = touch("local.png");
  ::setenv("PBRCHECK_ASSETS", (dir_ / "assets").c_str(), 1);
  EXPECT_EQ(assetsDir(), dir_ / "assets");
  const Scene s = parse(R"({"environment": {"source": "$ASSETS/env/fake.hdr"},
    "entities": [{"name": "a", "material": {"maps": {"albedo": "$ASSETS/tex/a.png",
                                                    "normal": "./sub/../local.png"}}}]})");
  EXPECT_EQ(s.environment.source, env.string());
  EXPECT_EQ(s.entities[0].material.map(MapKind::kAlbedo).file, tex.string());
  EXPECT_EQ(s.entities[0].material.map(MapKind::kNormal).file, local.string());
  EXPECT_EQ(
      errorOf(R"({"environment": {"source": "$ASSETS/env/none.hdr"}})"),
      "scene.json: /environment/source: no such file: " + (dir_ / "assets/env/none.hdr").string());

  ::unsetenv("PBRCHECK_ASSETS");
  EXPECT_EQ(assetsDir(), (kSourceDir / "../shared/assets").lexically_normal());
}

// The lab's scene loads over the shared assets.
TEST_F(SceneTest, LabSceneLoads) {
  const fs::path assets = assetsDir();
  if (!fs::is_directory(assets))
    GTEST_SKIP() << "the shared assets are absent from " << assets
                 << " (set PBRCHECK_ASSETS to the folder of ../shared/assets)";
  const Scene s = loadScene(kSourceDir / "scenes" / "lab.json");
  EXPECT_EQ(s.environment.source, (assets / "env/rooitou_park_1k.hdr").string());
  EXPECT_EQ(s.camera.position, glm::vec3(0.0f, 0.3f, 5.0f));
  ASSERT_EQ(s.entities.size(), 4u);
  EXPECT_EQ(s.entities[0].mesh.kind, MeshKind::kSkybox);

  const Entity* helmet = s.find("helmet");
  ASSERT_NE(helmet, nullptr);
  EXPECT_EQ(helmet->mesh.file, (assets / "models/DamagedHelmet/glTF/DamagedHelmet.gltf").string());
  EXPECT_EQ(helmet->transform.translation, glm::vec3(-1.6f, 0.0f, 0.0f));
  EXPECT_EQ(helmet->material.roughness, 1.0f) << "factors of 1: the textures decide";
  EXPECT_EQ(helmet->material.metalness, 1.0f);
  for (MapKind k : {MapKind::kAlbedo, MapKind::kNormal, MapKind::kRoughness, MapKind::kMetalness,
                    MapKind::kAo, MapKind::kEmissive}) {
    EXPECT_TRUE(helmet->material.map(k).enabled) << mapName(k);
    EXPECT_EQ(helmet->material.map(k).file, "") << mapName(k) << ": the model's own texture";
  }

  const Entity* lantern = s.find("lantern");
  ASSERT_NE(lantern, nullptr);
  EXPECT_EQ(lantern->mesh.file, (assets / "models/Lantern/glTF/Lantern.gltf").string());
  EXPECT_EQ(lantern->transform.scale, glm::vec3(0.08f));
  EXPECT_EQ(lantern->transform.translation, glm::vec3(1.6f, -1.0f, 0.0f));
  // The Lantern ships no opacity texture: its opacity is the factor, drawn blended.
  EXPECT_EQ(lantern->material.opacity, 0.75f);
  EXPECT_FALSE(lantern->material.map(MapKind::kOpacity).enabled);

  const Entity* sphere = s.find("sphere");
  ASSERT_NE(sphere, nullptr);
  EXPECT_EQ(sphere->mesh.segments, 128);
  EXPECT_EQ(sphere->material.preset, "metal_mesh_008");
  EXPECT_EQ(sphere->material.displacement_scale, 0.02f);
  const fs::path set = assets / "textures/metal_mesh_008";
  EXPECT_EQ(sphere->material.map(MapKind::kAlbedo).file, (set / "basecolor.jpg").string());
  EXPECT_EQ(sphere->material.map(MapKind::kDisplacement).file, (set / "heightmap.png").string());
  EXPECT_EQ(sphere->material.map(MapKind::kOpacity).file, (set / "opacitymap.jpg").string());
  EXPECT_FALSE(sphere->material.map(MapKind::kEmissive).enabled);
  expectRoundTrip(s);
}

// --- Transforms and look-ups
// ----------------------------------------------------------------------

// T * Rz * Ry * Rx * S: scaled first, rotated about X, then Y, then Z, then translated.
TEST(Transform, MatrixAppliesScaleRotationsXYZThenTranslation) {
  const auto apply = [](const Transform& t, glm::vec3 p) {
    const glm::vec4 q = t.matrix() * glm::vec4(p, 1.0f);
    return glm::vec3(q);
  };
  const auto near = [](glm::vec3 a, glm::vec3 b) {
    return std::abs(a.x - b.x) < 1e-5f && std::abs(a.y - b.y) < 1e-5f &&
           std::abs(a.z - b.z) < 1e-5f;
  };
  const Transform t{.translation = {1, 2, 3}, .rotation_degrees = {0, 0, 90}, .scale = {2, 2, 2}};
  // (1, 0, 0) -> scaled (2, 0, 0) -> 90 degrees about Z (0, 2, 0) -> translated (1, 4, 3).
  EXPECT_TRUE(near(apply(t, {1, 0, 0}), {1, 4, 3}));
  // X before Y: (0, 1, 0) -> about X (0, 0, 1) -> about Y (1, 0, 0); Y first would give (0, 0, 1).
  EXPECT_TRUE(near(apply({.rotation_degrees = {90, 90, 0}}, {0, 1, 0}), {1, 0, 0}));
  // Scale before rotation: (1, 1, 0) scaled by (3, 1, 1) is (3, 1, 0), about Z (-1, 3, 0).
  EXPECT_TRUE(
      near(apply({.rotation_degrees = {0, 0, 90}, .scale = {3, 1, 1}}, {1, 1, 0}), {-1, 3, 0}));
}

TEST(Scene, FindReturnsNullWhereNoEntityHasTheName) {
  const Scene s = defaultScene();
  EXPECT_EQ(s.find("sphere"), &s.entities[1]);
  EXPECT_EQ(s.find("cube"), nullptr);
  EXPECT_EQ(Scene{}.find("sphere"), nullptr);
}

TEST(Scene, NamesAreTheJsonSpellings) {
  EXPECT_STREQ(name(ToneMapping::kPbrNeutral), "pbr-neutral");
  EXPECT_STREQ(name(Gamma::kPower22), "2.2");
  EXPECT_STREQ(mapName(MapKind::kAo), "ao");
  EXPECT_STREQ(mapName(MapKind::kDisplacement), "displacement");
}

}  // namespace
}  // namespace pbrcheck::scene
