// Scene files: the strict parse (io/json_reader.h), `--set` overrides, the built-in default scene
// and the way back to JSON.
//
// The format. Every key is optional except an entity's "name"; an absent key keeps the default of
// scene.h, and "entities" defaults to none. Ranges are inclusive unless written open.
//
//   {
//     "width": 1280, "height": 720,                     integers in [1, 16384]
//     "environment": {
//       "source": "builtin:sky",                        builtin:white, builtin:sky, builtin:studio,
//                                                       builtin:gradient, or an image file
//       "intensity": 1},                                [0, inf)
//     "camera": {
//       "projection": "perspective",                    or "orthographic"
//       "position": [0, 0, 3], "target": [0, 0, 0],     distinct
//       "up": [0, 1, 0],                                not parallel to target - position
//       "fovy": 45,                                     perspective, degrees, (0, 180)
//       "height": 2,                                    orthographic view height, (0, inf)
//       "near": 0.05, "far": 100},                      0 < near < far
//     "entities": [
//       {"name": "sphere",                              non-empty, unique, without '.'
//        "enabled": true,
//        "transform": {"translation": [0, 0, 0],
//                      "rotation": [0, 0, 0],           degrees about X, then Y, then Z
//                      "scale": [1, 1, 1]},             or one number for all three; not 0
//        "mesh": {"type": "uv_sphere", "segments": 64}  segments in [4, 4096]
//              | {"type": "gltf", "file": "m.gltf"}     "file" required
//              | {"type": "skybox"},
//        "material": {
//          "color": [1, 1, 1],                          each in [0, 1]
//          "roughness": 0.5, "metalness": 0,            [0, 1]
//          "emissive": [0, 0, 0],                       each in [0, inf)
//          "emissive_strength": 1,                      [0, inf)
//          "opacity": 1,                                [0, 1]
//          "displacement_scale": 0,                     [0, 10]
//          "normal_scale": 1,
//          "preset": "procedural",                      any string (informative)
//          "maps": {                                    a key per map: albedo, normal, roughness,
//            "albedo": {"enabled": true,                metalness, ao, emissive, opacity,
//                       "file": "a.png",                displacement; each an object ("enabled"
//                       "channel": -1},                 true unless given, "file" none unless
//            ...}}}                                     given, "channel" in [-1, 3]), or true or
//     ],                                                false (no file), or a file name (enabled)
//     "light": {"enabled": true, "show_mesh": false,
//               "position": [2, 2, 2],
//               "color": [1, 1, 1],                     each in [0, inf)
//               "intensity": 10,                        [0, inf)
//               "range": 20},                           (0, inf)
//     "post": {"tone_mapping": "aces",                  none, reinhard, aces, pbr-neutral
//              "exposure": 1,                           (0, inf)
//              "gamma": "srgb"}                         none, srgb, 2.2
//   }
//
// Every number is stored as a float and must fit one. A file ("file" keys, an environment source
// that is not builtin:) resolves against the scene file's folder, or against assetsDir() when it
// starts with "$ASSETS/"; it must exist, and the Scene holds it absolute and normalised.
#include "scene/scene.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <span>
#include <sstream>
#include <string_view>

#include "io/error.h"
#include "io/json_reader.h"

namespace pbrcheck::scene {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Names as the JSON spells them, indexed by the enums' values.
constexpr std::array<const char*, kMapKinds> kMapNames = {
    "albedo", "normal", "roughness", "metalness", "ao", "emissive", "opacity", "displacement"};
constexpr std::array<const char*, 3> kMeshTypes = {"uv_sphere", "gltf", "skybox"};
constexpr std::array<const char*, 4> kToneMappings = {"none", "reinhard", "aces", "pbr-neutral"};
constexpr std::array<const char*, 3> kGammas = {"none", "srgb", "2.2"};
constexpr std::array<const char*, 2> kProjections = {"perspective", "orthographic"};
// ibl::builtinEnvironmentNames(), repeated so that scenes do not depend on the IBL library (a
// test keeps the two lists equal).
constexpr std::array<const char*, 4> kBuiltinEnvironments = {"builtin:white", "builtin:sky",
                                                             "builtin:studio", "builtin:gradient"};
constexpr std::string_view kBuiltinPrefix = "builtin:";
constexpr std::string_view kAssetsPrefix = "$ASSETS/";

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string formatNumber(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << x;
  return s.str();
}

template <typename Strings>
std::string joined(const Strings& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + std::string(item);
  return out;
}

// An interval with open or closed ends, written as the errors show it: "(0, 180)", "[0, inf)".
struct Range {
  double min, max;
  bool min_open = false, max_open = false;

  bool contains(double x) const {
    return (min_open ? x > min : x >= min) && (max_open ? x < max : x <= max);
  }
  std::string text() const {
    return (min_open ? "(" : "[") + formatNumber(min) + ", " + formatNumber(max) +
           (max_open ? ")" : "]");
  }
};

constexpr Range kAnyNumber{-kInf, kInf, true, true};
constexpr Range kUnit{0.0, 1.0};
constexpr Range kNonNegative{0.0, kInf, false, true};
constexpr Range kPositive{0.0, kInf, true, true};
constexpr Range kFovy{0.0, 180.0, true, true};
constexpr Range kDisplacementScale{0.0, 10.0};

// --- Reading ----------------------------------------------------------------------------------

size_t readChoice(const JsonReader& r, std::span<const char* const> allowed) {
  const std::string s = r.string();
  for (size_t i = 0; i < allowed.size(); ++i)
    if (s == allowed[i]) return i;
  r.fail("unknown value \"" + s + "\" (allowed: " + joined(allowed) + ")");
}

// The range is checked on the float that is stored too: a value just inside an open bound may
// round onto it (1e-50 for "near" becomes 0).
float readFloat(const JsonReader& r, const Range& range) {
  const double x = r.number();
  if (std::abs(x) > std::numeric_limits<float>::max())
    r.fail("value " + formatNumber(x) + " does not fit in a float");
  if (x != 0.0 && std::abs(x) < std::numeric_limits<float>::min())
    r.fail("value " + formatNumber(x) +
           " is too small for a float: it would be stored as 0 or a denormal (the smallest "
           "normal float is 1.17549e-38)");
  const float f = static_cast<float>(x);
  if (!range.contains(x) || !range.contains(f))
    r.fail("value " + formatNumber(x) + " is out of range " + range.text());
  return f;
}

void requireSize(const JsonReader& r, size_t n) {
  if (const size_t size = r.arraySize(); size != n)
    r.fail("expected " + std::to_string(n) + " numbers, got " + std::to_string(size));
}

glm::vec3 readVec3(const JsonReader& r, const Range& range = kAnyNumber) {
  requireSize(r, 3);
  return {readFloat(r.at(0), range), readFloat(r.at(1), range), readFloat(r.at(2), range)};
}

// A scale of 0 flattens the mesh and leaves its normals undefined (the normal matrix is the
// inverse transpose).
float readScaleFactor(const JsonReader& r) {
  const float s = readFloat(r, kAnyNumber);
  if (s == 0.0f) r.fail("a scale of 0 flattens the mesh");
  return s;
}

glm::vec3 readScale(const JsonReader& r) {
  if (r.json().is_number()) return glm::vec3(readScaleFactor(r));
  if (!r.json().is_array()) r.fail("expected a number or an array of 3 numbers");
  requireSize(r, 3);
  return {readScaleFactor(r.at(0)), readScaleFactor(r.at(1)), readScaleFactor(r.at(2))};
}

fs::path assetPath(const std::string& name, const fs::path& base_dir) {
  if (name.starts_with(kAssetsPrefix)) return assetsDir() / name.substr(kAssetsPrefix.size());
  return base_dir / name;  // an absolute name stays as it is
}

std::string readFile(const JsonReader& r, const fs::path& base_dir) {
  const std::string name = r.string();
  if (name.empty()) r.fail("empty file name");
  const fs::path path = fs::absolute(assetPath(name, base_dir)).lexically_normal();
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) r.fail("no such file: " + path.string());
  if (fs::is_directory(status)) r.fail("a folder, not a file: " + path.string());
  return path.string();
}

std::string readEnvironmentSource(const JsonReader& r, const fs::path& base_dir) {
  const std::string source = r.string();
  if (!source.starts_with(kBuiltinPrefix)) return readFile(r, base_dir);
  for (const char* name : kBuiltinEnvironments)
    if (source == name) return source;
  r.fail("unknown built-in environment \"" + source +
         "\" (built-in: " + joined(kBuiltinEnvironments) + ")");
}

Environment readEnvironment(const JsonReader& r, const fs::path& base_dir) {
  r.requireObject({"source", "intensity"});
  Environment e;
  if (auto v = r.optional("source")) e.source = readEnvironmentSource(*v, base_dir);
  if (auto v = r.optional("intensity")) e.intensity = readFloat(*v, kNonNegative);
  return e;
}

// glm::lookAt divides by |target - position| and by |up x forward|: both must be nonzero.
void checkViewFrame(const JsonReader& r, const Camera& c) {
  const glm::dvec3 forward = glm::dvec3(c.target) - glm::dvec3(c.position);
  const glm::dvec3 up(c.up);
  if (forward == glm::dvec3(0.0)) r.fail("target equals position: no view direction");
  if (glm::length(glm::cross(forward, up)) <= 1e-6 * glm::length(forward) * glm::length(up))
    r.fail("up is zero or parallel to the view direction (target - position)");
}

Camera readCamera(const JsonReader& r) {
  r.requireObject({"projection", "position", "target", "up", "fovy", "height", "near", "far"});
  Camera c;
  if (auto v = r.optional("projection")) c.perspective = readChoice(*v, kProjections) == 0;
  if (auto v = r.optional("position")) c.position = readVec3(*v);
  if (auto v = r.optional("target")) c.target = readVec3(*v);
  if (auto v = r.optional("up")) c.up = readVec3(*v);
  if (auto v = r.optional("fovy")) c.fovy_degrees = readFloat(*v, kFovy);
  if (auto v = r.optional("height")) c.height = readFloat(*v, kPositive);
  if (auto v = r.optional("near")) c.near = readFloat(*v, kPositive);
  if (auto v = r.optional("far")) c.far = readFloat(*v, kPositive);
  // Named at /camera: either key may be the one left at its default.
  if (!(c.near < c.far))
    r.fail("near (" + formatNumber(c.near) + ") must be less than far (" + formatNumber(c.far) +
           ")");
  checkViewFrame(r, c);
  return c;
}

Transform readTransform(const JsonReader& r) {
  r.requireObject({"translation", "rotation", "scale"});
  Transform t;
  if (auto v = r.optional("translation")) t.translation = readVec3(*v);
  if (auto v = r.optional("rotation")) t.rotation_degrees = readVec3(*v);
  if (auto v = r.optional("scale")) t.scale = readScale(*v);
  return t;
}

// The keys allowed depend on the type, so that a key of another type ("segments" of a glTF) is an
// error rather than ignored.
Mesh readMesh(const JsonReader& r, const fs::path& base_dir) {
  Mesh m;
  if (auto v = r.optional("type")) m.kind = static_cast<MeshKind>(readChoice(*v, kMeshTypes));
  switch (m.kind) {
    case MeshKind::kUvSphere:
      r.requireObject({"type", "segments"});
      if (auto v = r.optional("segments")) m.segments = static_cast<int>(v->integer(4, 4096));
      break;
    case MeshKind::kGltf:
      r.requireObject({"type", "file"});
      m.file = readFile(r["file"], base_dir);
      break;
    case MeshKind::kSkybox:
      r.requireObject({"type"});
      break;
  }
  return m;
}

// A map that is named at all is meant to be drawn: "enabled" defaults to true here.
MapSlot readMap(const JsonReader& r, const fs::path& base_dir) {
  if (r.json().is_boolean()) return {.enabled = r.boolean()};
  if (r.json().is_string()) return {.enabled = true, .file = readFile(r, base_dir)};
  if (!r.json().is_object()) r.fail("expected an object, true or false, or a file name");
  r.requireObject({"enabled", "file", "channel"});
  MapSlot m{.enabled = true};
  if (auto v = r.optional("enabled")) m.enabled = v->boolean();
  if (auto v = r.optional("file")) m.file = readFile(*v, base_dir);
  if (auto v = r.optional("channel")) m.channel = static_cast<int>(v->integer(-1, 3));
  return m;
}

void readMaps(const JsonReader& r, const fs::path& base_dir, Material& m) {
  r.requireObject(
      {"albedo", "normal", "roughness", "metalness", "ao", "emissive", "opacity", "displacement"});
  for (int k = 0; k < kMapKinds; ++k) {
    const MapKind kind = static_cast<MapKind>(k);
    if (auto v = r.optional(mapName(kind))) m.map(kind) = readMap(*v, base_dir);
  }
}

Material readMaterial(const JsonReader& r, const fs::path& base_dir) {
  r.requireObject({"color", "roughness", "metalness", "emissive", "emissive_strength", "opacity",
                   "displacement_scale", "normal_scale", "preset", "maps"});
  Material m;
  if (auto v = r.optional("color")) m.color = readVec3(*v, kUnit);
  if (auto v = r.optional("roughness")) m.roughness = readFloat(*v, kUnit);
  if (auto v = r.optional("metalness")) m.metalness = readFloat(*v, kUnit);
  if (auto v = r.optional("emissive")) m.emissive = readVec3(*v, kNonNegative);
  if (auto v = r.optional("emissive_strength")) m.emissive_strength = readFloat(*v, kNonNegative);
  if (auto v = r.optional("opacity")) m.opacity = readFloat(*v, kUnit);
  if (auto v = r.optional("displacement_scale"))
    m.displacement_scale = readFloat(*v, kDisplacementScale);
  if (auto v = r.optional("normal_scale")) m.normal_scale = readFloat(*v, kAnyNumber);
  if (auto v = r.optional("preset")) m.preset = v->string();
  if (auto v = r.optional("maps")) readMaps(*v, base_dir, m);
  return m;
}

// '.' separates the keys of a --set path, so a name with one could not be addressed.
std::string readEntityName(const JsonReader& r) {
  const std::string name = r.string();
  if (name.empty()) r.fail("an entity name must not be empty");
  if (name.find('.') != std::string::npos)
    r.fail("entity name \"" + name + "\" contains '.', which separates the keys of --set");
  return name;
}

Entity readEntity(const JsonReader& r, const fs::path& base_dir) {
  r.requireObject({"name", "enabled", "transform", "mesh", "material"});
  Entity e;
  e.name = readEntityName(r["name"]);
  if (auto v = r.optional("enabled")) e.enabled = v->boolean();
  if (auto v = r.optional("transform")) e.transform = readTransform(*v);
  if (auto v = r.optional("mesh")) e.mesh = readMesh(*v, base_dir);
  if (auto v = r.optional("material")) e.material = readMaterial(*v, base_dir);
  return e;
}

std::vector<Entity> readEntities(const JsonReader& r, const fs::path& base_dir) {
  std::vector<Entity> entities;
  for (size_t i = 0; i < r.arraySize(); ++i) {
    Entity e = readEntity(r.at(i), base_dir);
    for (size_t j = 0; j < i; ++j)
      if (entities[j].name == e.name)
        r.at(i)["name"].fail("duplicate entity name \"" + e.name + "\" (also " + r.at(j).path() +
                             ")");
    entities.push_back(std::move(e));
  }
  return entities;
}

Light readLight(const JsonReader& r) {
  r.requireObject({"enabled", "show_mesh", "position", "color", "intensity", "range"});
  Light l;
  if (auto v = r.optional("enabled")) l.enabled = v->boolean();
  if (auto v = r.optional("show_mesh")) l.show_mesh = v->boolean();
  if (auto v = r.optional("position")) l.position = readVec3(*v);
  if (auto v = r.optional("color")) l.color = readVec3(*v, kNonNegative);
  if (auto v = r.optional("intensity")) l.intensity = readFloat(*v, kNonNegative);
  if (auto v = r.optional("range")) l.range = readFloat(*v, kPositive);
  return l;
}

Post readPost(const JsonReader& r) {
  r.requireObject({"tone_mapping", "exposure", "gamma"});
  Post p;
  if (auto v = r.optional("tone_mapping"))
    p.tone_mapping = static_cast<ToneMapping>(readChoice(*v, kToneMappings));
  if (auto v = r.optional("exposure")) p.exposure = readFloat(*v, kPositive);
  if (auto v = r.optional("gamma")) p.gamma = static_cast<Gamma>(readChoice(*v, kGammas));
  return p;
}

// --- Overrides --------------------------------------------------------------------------------

std::vector<std::string> splitKeys(const std::string& path) {
  std::vector<std::string> keys;
  size_t start = 0;
  for (size_t dot; (dot = path.find('.', start)) != std::string::npos; start = dot + 1)
    keys.push_back(path.substr(start, dot - start));
  keys.push_back(path.substr(start));
  return keys;
}

// A VALUE that is not JSON is a plain string, so that "--set environment.source=builtin:studio"
// needs no shell-quoted JSON quotes.
json overrideValue(const std::string& text) {
  json value = json::parse(text, nullptr, /*allow_exceptions=*/false);
  return value.is_discarded() ? json(text) : value;
}

json& entityNamed(json& doc, const std::string& name, const std::string& assignment) {
  std::vector<std::string> names;
  if (json* entities = doc.contains("entities") ? &doc["entities"] : nullptr;
      entities && entities->is_array()) {
    for (json& e : *entities) {
      const auto it = e.is_object() ? e.find("name") : e.end();
      if (it == e.end() || !it->is_string()) continue;
      if (*it == name) return e;
      names.push_back(it->get<std::string>());
    }
  }
  throw InputError("--set " + assignment + ": no entity named \"" + name + "\" (" +
                   (names.empty() ? "the scene has none" : "entities: " + joined(names)) + ")");
}

// --- Writing ----------------------------------------------------------------------------------

// The shortest decimal that reads back as the same float ("0.95", not 0.949999988079071), so
// that saved scenes stay readable; the float's exact value where that decimal would not survive
// the reading through double.
double jsonNumber(float f) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, f).ptr;
  double d = 0.0;
  std::from_chars(text, end, d);
  return static_cast<float>(d) == f ? d : static_cast<double>(f);
}

json toJson(const glm::vec3& v) {
  return json::array({jsonNumber(v.x), jsonNumber(v.y), jsonNumber(v.z)});
}

json toJson(const MapSlot& m) {
  json j{{"enabled", m.enabled}, {"channel", m.channel}};
  if (!m.file.empty()) j["file"] = m.file;  // no file: the key is absent ("" is not a file)
  return j;
}

json toJson(const Material& m) {
  json maps = json::object();
  for (int k = 0; k < kMapKinds; ++k) {
    const MapKind kind = static_cast<MapKind>(k);
    maps[mapName(kind)] = toJson(m.map(kind));
  }
  return {{"color", toJson(m.color)},
          {"roughness", jsonNumber(m.roughness)},
          {"metalness", jsonNumber(m.metalness)},
          {"emissive", toJson(m.emissive)},
          {"emissive_strength", jsonNumber(m.emissive_strength)},
          {"opacity", jsonNumber(m.opacity)},
          {"displacement_scale", jsonNumber(m.displacement_scale)},
          {"normal_scale", jsonNumber(m.normal_scale)},
          {"preset", m.preset},
          {"maps", maps}};
}

// Only the keys of the mesh's type, as the parse allows.
json toJson(const Mesh& m) {
  json j{{"type", kMeshTypes[static_cast<size_t>(m.kind)]}};
  if (m.kind == MeshKind::kUvSphere) j["segments"] = m.segments;
  if (m.kind == MeshKind::kGltf) j["file"] = m.file;
  return j;
}

json toJson(const Entity& e) {
  return {{"name", e.name},
          {"enabled", e.enabled},
          {"transform",
           {{"translation", toJson(e.transform.translation)},
            {"rotation", toJson(e.transform.rotation_degrees)},
            {"scale", toJson(e.transform.scale)}}},
          {"mesh", toJson(e.mesh)},
          {"material", toJson(e.material)}};
}

json toJson(const std::vector<Entity>& entities) {
  json j = json::array();
  for (const Entity& e : entities) j.push_back(toJson(e));
  return j;
}

json toJson(const Environment& e) {
  return {{"source", e.source}, {"intensity", jsonNumber(e.intensity)}};
}

json toJson(const Camera& c) {
  return {{"projection", kProjections[c.perspective ? 0 : 1]},
          {"position", toJson(c.position)},
          {"target", toJson(c.target)},
          {"up", toJson(c.up)},
          {"fovy", jsonNumber(c.fovy_degrees)},
          {"height", jsonNumber(c.height)},
          {"near", jsonNumber(c.near)},
          {"far", jsonNumber(c.far)}};
}

json toJson(const Light& l) {
  return {{"enabled", l.enabled},
          {"show_mesh", l.show_mesh},
          {"position", toJson(l.position)},
          {"color", toJson(l.color)},
          {"intensity", jsonNumber(l.intensity)},
          {"range", jsonNumber(l.range)}};
}

json toJson(const Post& p) {
  return {{"tone_mapping", name(p.tone_mapping)},
          {"exposure", jsonNumber(p.exposure)},
          {"gamma", name(p.gamma)}};
}

// The built-in default scene (scenes/default.json is a copy of it). The sphere's maps carry the
// variation of colour, roughness and metalness, so its factors are 1.
constexpr const char* kDefaultScene = R"({
  "width": 1280,
  "height": 720,
  "environment": {"source": "builtin:sky"},
  "camera": {"projection": "perspective", "position": [0, 0.4, 3.2], "target": [0, 0, 0],
             "fovy": 45},
  "entities": [
    {"name": "skybox", "mesh": {"type": "skybox"}},
    {"name": "sphere",
     "mesh": {"type": "uv_sphere", "segments": 128},
     "material": {"color": [1, 1, 1], "roughness": 1, "metalness": 1, "displacement_scale": 0.03,
                  "preset": "procedural",
                  "maps": {"albedo": true, "normal": true, "roughness": true, "metalness": true,
                           "ao": true, "emissive": false, "opacity": false, "displacement": true}}}
  ],
  "light": {"enabled": true, "position": [2, 2.5, 3], "color": [1, 0.95, 0.9], "intensity": 15,
            "range": 20},
  "post": {"tone_mapping": "aces", "exposure": 1, "gamma": "srgb"}
})";

}  // namespace

const char* mapName(MapKind k) { return kMapNames[static_cast<size_t>(k)]; }
const char* name(ToneMapping t) { return kToneMappings[static_cast<size_t>(t)]; }
const char* name(Gamma g) { return kGammas[static_cast<size_t>(g)]; }

glm::mat4 Transform::matrix() const {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), translation);
  m = glm::rotate(m, glm::radians(rotation_degrees.z), glm::vec3(0.0f, 0.0f, 1.0f));
  m = glm::rotate(m, glm::radians(rotation_degrees.y), glm::vec3(0.0f, 1.0f, 0.0f));
  m = glm::rotate(m, glm::radians(rotation_degrees.x), glm::vec3(1.0f, 0.0f, 0.0f));
  return glm::scale(m, scale);
}

const Entity* Scene::find(const std::string& entity_name) const {
  for (const Entity& e : entities)
    if (e.name == entity_name) return &e;
  return nullptr;
}

fs::path assetsDir() {
  if (const char* dir = std::getenv("PBRCHECK_ASSETS"); dir && *dir)
    return fs::path(dir).lexically_normal();
  return (fs::path(PBRCHECK_SOURCE_DIR) / ".." / "shared" / "assets").lexically_normal();
}

Scene parseScene(const json& doc, const std::string& file_name, const fs::path& base_dir) {
  const JsonReader r(doc, file_name);
  r.requireObject({"width", "height", "environment", "camera", "entities", "light", "post"});
  const fs::path base = fs::absolute(base_dir);
  Scene s;
  if (auto v = r.optional("width")) s.width = static_cast<int>(v->integer(1, 16384));
  if (auto v = r.optional("height")) s.height = static_cast<int>(v->integer(1, 16384));
  if (auto v = r.optional("environment")) s.environment = readEnvironment(*v, base);
  if (auto v = r.optional("camera")) s.camera = readCamera(*v);
  if (auto v = r.optional("entities")) s.entities = readEntities(*v, base);
  if (auto v = r.optional("light")) s.light = readLight(*v);
  if (auto v = r.optional("post")) s.post = readPost(*v);
  return s;
}

Scene loadScene(const fs::path& file, const std::vector<std::string>& overrides) {
  json doc = parseJsonFile(file);
  for (const std::string& o : overrides) applyOverride(doc, o);
  return parseScene(doc, file.string(), fs::absolute(file).parent_path());
}

json defaultSceneJson() { return json::parse(kDefaultScene); }

// Files named by --set on the default scene resolve against the working directory, where the
// command line was typed.
Scene defaultScene(const std::vector<std::string>& overrides) {
  json doc = defaultSceneJson();
  for (const std::string& o : overrides) applyOverride(doc, o);
  return parseScene(doc, "default scene", fs::current_path());
}

void applyOverride(json& doc, const std::string& assignment) {
  const auto fail = [&](const std::string& problem) {
    throw InputError("--set " + assignment + ": " + problem);
  };
  const size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) fail("expected PATH=VALUE (e.g. camera.fovy=60)");
  const std::string path = assignment.substr(0, equals);
  const std::vector<std::string> keys = splitKeys(path);
  for (const std::string& key : keys)
    if (key.empty()) fail("empty key in " + path);
  json* node = &doc;
  std::string walked;  // the keys followed so far, for the errors
  for (size_t i = 0; i < keys.size(); ++i) {
    if (node->is_null()) *node = json::object();  // created where absent
    if (!node->is_object()) fail((walked.empty() ? "the scene" : walked) + " is not an object");
    walked += (walked.empty() ? "" : ".") + keys[i];
    if (i == 0 && keys[0] == "entities" && keys.size() > 1) {
      node = &entityNamed(doc, keys[1], assignment);
      walked += "." + keys[++i];
    } else {
      node = &(*node)[keys[i]];
    }
  }
  *node = overrideValue(assignment.substr(equals + 1));
}

json toJson(const Scene& s) {
  return {{"width", s.width},
          {"height", s.height},
          {"environment", toJson(s.environment)},
          {"camera", toJson(s.camera)},
          {"entities", toJson(s.entities)},
          {"light", toJson(s.light)},
          {"post", toJson(s.post)}};
}

}  // namespace pbrcheck::scene
