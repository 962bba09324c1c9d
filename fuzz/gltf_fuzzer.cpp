// libFuzzer target: the glTF loading path (scene/mesh.h, loadGltf through tinygltf). The bytes are
// the .gltf (or, starting with "glTF", a .glb), written beside a fixed quad.bin and two image
// files; loadGltf must answer with an InputError or a model the renderer can draw: every index
// inside its primitive's vertices, whole triangles, materials that exist.
//
// quad.bin is the quad of tests/mesh_test.cpp: 4 positions (VEC3 FLOAT, bytes 0..48), 4 normals
// (48..96), 4 uvs (VEC2 FLOAT, 96..128), 6 UNSIGNED_SHORT indices (128..140).
#include <cstring>
#include <string>
#include <vector>

#include "fuzz/fuzz_support.h"
#include "scene/mesh.h"

namespace {

namespace fs = std::filesystem;
using namespace pbrcheck;

fs::path gltfDir() { return fuzz::scratchDir() / "gltf"; }

template <typename T>
void append(std::string& out, const std::vector<T>& values) {
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

void checkModel(const scene::GltfModel& model) {
  for (size_t p = 0; p < model.primitives.size(); ++p) {
    const scene::GltfPrimitive& prim = model.primitives[p];
    const std::string where = "primitive " + std::to_string(p) + ": ";
    if (prim.mesh.indices.size() % 3 != 0) fuzz::fail(where + "not whole triangles");
    for (uint32_t i : prim.mesh.indices)
      if (i >= prim.mesh.vertices.size()) fuzz::fail(where + "index out of range");
    if (prim.material < -1 || prim.material >= static_cast<int>(model.materials.size()))
      fuzz::fail(where + "material out of range");
  }
  if (model.triangles() == 0) fuzz::fail("a model with no triangles was accepted");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::string bin;
  append(bin, std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  append(bin, std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
  append(bin, std::vector<float>{0, 1, 1, 1, 1, 0, 0, 0});
  append(bin, std::vector<uint16_t>{0, 1, 2, 0, 2, 3});
  fuzz::writeFile(gltfDir() / "quad.bin", bin);
  fuzz::writeFile(gltfDir() / "albedo.png", "");
  fuzz::writeFile(gltfDir() / "normal map.png", "");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const fs::path file = gltfDir() / "fuzz.gltf";
  fuzz::writeFile(file, std::string_view(reinterpret_cast<const char*>(data), size));
  scene::GltfModel model;
  if (fuzz::acceptsOrInputError([&] { model = scene::loadGltf(file); })) checkModel(model);
  return 0;
}
