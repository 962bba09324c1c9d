// The scene model that scene files, `--set` overrides (and later the viewer) edit, and that
// `pbrcheck render` draws: an environment, a camera, entities with meshes and materials, one point
// light, and the post-processing of the frame.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace pbrcheck::scene {

// The eight maps a material may use, in this order everywhere (arrays, JSON keys, shader
// bindings).
enum class MapKind {
  kAlbedo,
  kNormal,
  kRoughness,
  kMetalness,
  kAo,
  kEmissive,
  kOpacity,
  kDisplacement
};
inline constexpr int kMapKinds = 8;
const char* mapName(MapKind k);  // "albedo", "normal", "roughness", "metalness", "ao", "emissive",
                                 // "opacity", "displacement"

struct MapSlot {
  bool enabled = false;
  // An image file (resolved to an absolute path when the scene is loaded), or empty: the built-in
  // procedural map of a sphere, or the map a glTF model's material names.
  std::string file;
  int channel = -1;  // for scalar maps, the channel to read (glTF: roughness G = 1, metalness
                     // B = 2); -1: the first channel
};

struct Material {
  glm::vec3 color{1.0f};     // base colour factor (linear), multiplies the albedo map
  float roughness = 0.5f;    // perceptual roughness factor, multiplies the roughness map
  float metalness = 0.0f;    // multiplies the metalness map
  glm::vec3 emissive{0.0f};  // emissive colour factor (linear), multiplies the emissive map
  float emissive_strength = 1.0f;
  float opacity = 1.0f;             // multiplies the opacity map
  float displacement_scale = 0.0f;  // world units per unit of height (the map's value, 0..1)
  float normal_scale = 1.0f;        // scales the normal map's xy (glTF normalTexture.scale)
  std::array<MapSlot, kMapKinds> maps{};
  // Where a preset was chosen (a named texture set of the sphere, "procedural" for the built-in
  // maps): informative, the maps above are what is drawn.
  std::string preset;

  const MapSlot& map(MapKind k) const { return maps[static_cast<size_t>(k)]; }
  MapSlot& map(MapKind k) { return maps[static_cast<size_t>(k)]; }
};

struct Transform {
  glm::vec3 translation{0.0f};
  glm::vec3 rotation_degrees{0.0f};  // Euler angles, applied X, then Y, then Z
  glm::vec3 scale{1.0f};
  glm::mat4 matrix() const;  // T * Rz * Ry * Rx * S
};

enum class MeshKind { kUvSphere, kGltf, kSkybox };

struct Mesh {
  MeshKind kind = MeshKind::kUvSphere;
  int segments = 64;  // UV sphere: segments around, segments / 2 rings
  std::string file;   // glTF 2.0 (.gltf or .glb), absolute once loaded
};

struct Entity {
  std::string name;  // unique; --set addresses entities.NAME
  bool enabled = true;
  Transform transform;
  Mesh mesh;
  Material material;  // glTF models: merged over the model's own material
};

struct Camera {
  bool perspective = true;
  glm::vec3 position{0.0f, 0.0f, 3.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovy_degrees = 45.0f;  // perspective: vertical field of view, in (0, 180)
  float height = 2.0f;         // orthographic: the view's height in world units
  float near = 0.05f, far = 100.0f;
};

// The point light: attenuation saturate(1 - (d / range)^4)^2 / max(d^2, 1e-4) (brdf/brdf.glsl).
struct Light {
  bool enabled = true;
  bool show_mesh = false;  // draw a small emissive sphere where it is (it still lights when hidden)
  glm::vec3 position{2.0f, 2.0f, 2.0f};
  glm::vec3 color{1.0f};
  float intensity = 10.0f;  // radiant intensity, W/sr
  float range = 20.0f;      // reach: no light at or beyond this distance
};

struct Environment {
  std::string source = "builtin:sky";  // builtin:NAME or an image file (absolute once loaded)
  float intensity = 1.0f;              // scales the environment's radiance
};

enum class ToneMapping { kNone, kReinhard, kAces, kPbrNeutral };
enum class Gamma { kNone, kSrgb, kPower22 };

struct Post {
  ToneMapping tone_mapping = ToneMapping::kAces;
  float exposure = 1.0f;  // linear multiplier before tone mapping
  Gamma gamma = Gamma::kSrgb;
};

struct Scene {
  int width = 1280, height = 720;
  Environment environment;
  Camera camera;
  std::vector<Entity> entities;  // the skybox is one (mesh kind skybox)
  Light light;
  Post post;

  const Entity* find(const std::string& name) const;
};

const char* name(ToneMapping t);
const char* name(Gamma g);

// --- Files ----------------------------------------------------------------------------------
//
// A scene file is JSON (docs/FRAMES.md, "Scene files"). Parsing is strict: an unknown key, a wrong type, a bad
// value (roughness outside [0, 1], fovy of 0 or 180, near >= far, a non-positive size, ...), a
// duplicate entity name, or a file that does not exist is an InputError that names the scene file
// and the JSON path ("lab.json: /entities/2/material/maps/normal/file: no such file ...").
// Relative paths resolve against the scene file's folder; a path that starts with "$ASSETS/"
// resolves against the shared assets ($PBRCHECK_ASSETS, default ../shared/assets beside the
// source tree).

Scene parseScene(const nlohmann::json& doc, const std::string& file_name,
                 const std::filesystem::path& base_dir);
Scene loadScene(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

// The built-in default scene, needing no files: a UV sphere with every procedural map under
// builtin:sky, the skybox, the point light.
nlohmann::json defaultSceneJson();
Scene defaultScene(const std::vector<std::string>& overrides = {});

// `--set PATH=VALUE`: PATH is dot-separated keys ("camera.fovy", "light.color"), where an
// "entities" segment is followed by an entity's name ("entities.sphere.material.roughness");
// VALUE is JSON (0.3, true, [1, 0, 0], "builtin:studio") or, if it does not parse as JSON, a
// plain string. InputError "--set ASSIGNMENT: ..." for a malformed assignment or an unknown
// entity; the scene's own strict parse then checks the value.
void applyOverride(nlohmann::json& doc, const std::string& assignment);

// The scene as JSON again (what the viewer saves; parseScene of it gives the same scene).
nlohmann::json toJson(const Scene& s);

std::filesystem::path assetsDir();

}  // namespace pbrcheck::scene
