// libFuzzer target: scene files (scene/scene.h), in memory as loadScene reads them: parseJson,
// `--set` assignments (applyOverride), the strict parseScene; then toJson of the scene, which must
// parse again to the same scene.
//
// Input: the scene's JSON text, optionally followed by a NUL byte and one --set assignment per
// line. Files the scene names resolve against a scratch folder holding a few (empty) files, and
// $ASSETS/ against a folder holding those scenes/lab.json names, so that the seeds parse whole.
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz/fuzz_support.h"
#include "io/json_reader.h"
#include "scene/scene.h"

namespace {

namespace fs = std::filesystem;
using namespace pbrcheck;

fs::path sceneDir() { return fuzz::scratchDir() / "scene"; }

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  for (const char* name : {"a.png", "b.exr", "env.hdr", "model.gltf", "maps/normal.png"})
    fuzz::writeFile(sceneDir() / name, "");
  const fs::path assets = fuzz::scratchDir() / "assets";
  for (const char* name :
       {"env/rooitou_park_1k.hdr", "models/DamagedHelmet/glTF/DamagedHelmet.gltf",
        "models/Lantern/glTF/Lantern.gltf", "textures/metal_mesh_008/basecolor.jpg",
        "textures/metal_mesh_008/normalmap.jpg", "textures/metal_mesh_008/roughnessmap.jpg",
        "textures/metal_mesh_008/metallicmap.jpg", "textures/metal_mesh_008/aomap.jpg",
        "textures/metal_mesh_008/opacitymap.jpg", "textures/metal_mesh_008/heightmap.png"})
    fuzz::writeFile(assets / name, "");
  ::setenv("PBRCHECK_ASSETS", assets.c_str(), 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input = fuzz::bytes(data, size);
  const size_t nul = input.find('\0');
  const std::string text = input.substr(0, nul);
  std::vector<std::string> overrides;
  if (nul != std::string::npos) {
    size_t start = nul + 1;
    for (size_t end; (end = input.find('\n', start)) != std::string::npos; start = end + 1)
      overrides.push_back(input.substr(start, end - start));
    overrides.push_back(input.substr(start));
  }

  scene::Scene parsed;
  const bool accepted = fuzz::acceptsOrInputError([&] {
    nlohmann::json doc = parseJson(text, "fuzz.json");
    for (const std::string& o : overrides) scene::applyOverride(doc, o);
    parsed = scene::parseScene(doc, "fuzz.json", sceneDir());
  });
  if (!accepted) return 0;

  // scene.h: "parseScene of it gives the same scene".
  const nlohmann::json saved = scene::toJson(parsed);
  scene::Scene again;
  try {
    again = scene::parseScene(saved, "saved.json", sceneDir());
  } catch (const InputError& e) {
    fuzz::fail(std::string("toJson of an accepted scene does not parse: ") + e.what() + "\n" +
               saved.dump());
  }
  if (scene::toJson(again) != saved)
    fuzz::fail("toJson -> parseScene -> toJson changed the scene:\n" + saved.dump() + "\n" +
               scene::toJson(again).dump());
  return 0;
}
