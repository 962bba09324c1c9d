#include "scene/mesh.h"

#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "io/error.h"
#include "io/files.h"
#include "io/json_reader.h"

namespace pbrcheck::scene {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = std::numbers::pi;

// --- UV sphere -----------------------------------------------------------------------------

// The vertex at polar angle pi * row / rows from +Y and at u = column / columns (longitude
// 2 pi u, eastward seen from +Y: +X at u = 0, -Z at u = 1/4). The seam's column (u = 1) takes its
// angle from u = 0, so that both columns share their position exactly.
Vertex sphereVertex(int row, int rows, double column, int columns) {
  const double theta = kPi * row / rows, phi = 2.0 * kPi * std::fmod(column, columns) / columns;
  const double s = std::sin(theta);
  const glm::vec3 p(s * std::cos(phi), std::cos(theta), -s * std::sin(phi));
  Vertex v;
  v.position = p;
  v.normal = p;
  v.uv = glm::vec2(column / columns, static_cast<double>(row) / rows);
  v.tangent = glm::vec4(-std::sin(phi), 0.0, -std::cos(phi), 1.0);  // d p / d u, normalised
  return v;
}

void addTriangle(MeshData& mesh, uint32_t a, uint32_t b, uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// --- glTF: file names, containers, buffers -------------------------------------------------

// tinygltf's messages end each line with '\n'; ours are one line.
std::string oneLine(const std::string& text) {
  std::string line;
  std::istringstream lines(text);
  for (std::string part; std::getline(lines, part);) {
    if (part.empty()) continue;
    if (!line.empty()) line += "; ";
    line += part;
  }
  return line.empty() ? "unknown error" : line;
}

// URIs are percent-encoded ("my%20file.png").
std::string percentDecode(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

bool isDataUri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

bool isGlb(const std::string& bytes) { return bytes.rfind("glTF", 0) == 0; }

// The JSON chunk of a GLB (a 12-byte header, then chunks of length, type and data, JSON first),
// or "" where the container is malformed, which tinygltf then reports.
std::string glbJson(const std::string& bytes) {
  constexpr uint32_t kJsonChunk = 0x4E4F534A;  // "JSON", little-endian
  if (bytes.size() < 20) return "";
  uint32_t length = 0, type = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  std::memcpy(&type, bytes.data() + 16, 4);
  if (type != kJsonChunk || length > bytes.size() - 20) return "";
  return bytes.substr(20, length);
}

// "a..b", the byte range [a, b).
std::string byteRange(size_t begin, size_t end) {
  return std::to_string(begin) + ".." + std::to_string(end);
}

// begin + stride * (count - 1) + size, the end of `count` elements of `size` bytes; SIZE_MAX
// where that overflows.
size_t rangeEnd(size_t begin, size_t stride, size_t count, size_t size) {
  if (count == 0) return begin;
  size_t end = 0;
  if (__builtin_mul_overflow(stride, count - 1, &end) || __builtin_add_overflow(end, size, &end) ||
      __builtin_add_overflow(end, begin, &end))
    return std::numeric_limits<size_t>::max();
  return end;
}

// tinygltf reports a missing or short .bin by its path alone; this names the buffer, and runs
// before tinygltf reads the files. Malformed entries are left to tinygltf.
void checkBufferFiles(const std::string& json_text, const std::string& name, const fs::path& dir) {
  const nlohmann::json doc = parseJson(json_text, name);
  if (!doc.is_object() || !doc.contains("buffers") || !doc["buffers"].is_array()) return;
  const nlohmann::json& buffers = doc["buffers"];
  for (size_t i = 0; i < buffers.size(); ++i) {
    const nlohmann::json& b = buffers[i];
    if (!b.is_object() || !b.contains("uri") || !b["uri"].is_string()) continue;
    const std::string uri = b["uri"];
    if (isDataUri(uri)) continue;
    const std::string what = name + ": buffer " + std::to_string(i) + " (" + uri + "): ";
    const fs::path path = dir / percentDecode(uri);
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(what + "no such file");
    try {
      requireRegularFile(path);
    } catch (const InputError& e) {
      throw InputError(what + e.what());
    }
    const uintmax_t size = fs::file_size(path, ec);
    if (!ec && b.contains("byteLength") && b["byteLength"].is_number_unsigned() &&
        size != b["byteLength"].get<uintmax_t>())
      throw InputError(what + "the file has " + std::to_string(size) + " bytes, byteLength is " +
                       std::to_string(b["byteLength"].get<uintmax_t>()));
  }
}

// "" where buffer view `index` lies inside its buffer, else what is wrong.
std::string bufferViewProblem(const tinygltf::Model& model, int index) {
  const std::string view = "buffer view " + std::to_string(index);
  if (index < 0 || static_cast<size_t>(index) >= model.bufferViews.size())
    return view + " does not exist (the file has " + std::to_string(model.bufferViews.size()) + ")";
  const tinygltf::BufferView& v = model.bufferViews[static_cast<size_t>(index)];
  if (v.buffer < 0 || static_cast<size_t>(v.buffer) >= model.buffers.size())
    return view + ": buffer " + std::to_string(v.buffer) + " does not exist (the file has " +
           std::to_string(model.buffers.size()) + ")";
  const size_t size = model.buffers[static_cast<size_t>(v.buffer)].data.size();
  const size_t end = rangeEnd(v.byteOffset, 0, 1, v.byteLength);
  if (end <= size) return "";
  return view + " reads bytes " + byteRange(v.byteOffset, end) + " of buffer " +
         std::to_string(v.buffer) + ", which has " + std::to_string(size);
}

// tinygltf's image loader (TinyGLTF::SetImageLoader; `model` is the model being loaded). Images
// are decoded later, by loadMapImage: an image in a buffer view is only checked to lie inside its
// buffer (tinygltf does not check), and image files are checked where a material names them
// (texturePath).
bool acceptImage(tinygltf::Image* image, int index, std::string* err, std::string*, int, int,
                 const unsigned char*, int, void* model) {
  if (image->bufferView < 0) return true;
  const std::string problem =
      bufferViewProblem(*static_cast<const tinygltf::Model*>(model), image->bufferView);
  if (problem.empty()) return true;
  *err += "image " + std::to_string(index) + ": " + problem + "\n";
  return false;
}

tinygltf::Model parseGltf(const std::string& bytes, const std::string& name, const fs::path& dir) {
  if (bytes.size() > std::numeric_limits<unsigned>::max())
    throw InputError(name + ": too large for tinygltf (" + std::to_string(bytes.size()) +
                     " bytes)");
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&acceptImage, &model);
  std::string err, warn;
  const auto size = static_cast<unsigned>(bytes.size());
  const bool ok =
      isGlb(bytes)
          ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                        reinterpret_cast<const unsigned char*>(bytes.data()), size,
                                        dir.string())
          : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), size, dir.string());
  if (!ok) throw InputError(name + ": " + oneLine(err));
  return model;
}

// --- glTF: accessors -----------------------------------------------------------------------

// A parsed model and the name its errors start with.
struct Gltf {
  const tinygltf::Model& model;
  std::string name;  // the file, as given
  fs::path dir;      // its folder, absolute

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(name + ": " + problem);
  }
};

std::string componentName(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT:
      return "INT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "FLOAT";
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return "DOUBLE";
  }
  return std::to_string(type);
}

std::string typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
  }
  return std::to_string(type);
}

std::string modeName(int mode) {
  static const char* const kNames[] = {"POINTS",    "LINES",          "LINE_LOOP",   "LINE_STRIP",
                                       "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  return mode >= 0 && mode < 7 ? kNames[mode] : std::to_string(mode);
}

// The component types glTF 2.0 allows for an attribute (3.7.2.1) or for indices (3.7.2.2).
enum class Components {
  kFloat,              // POSITION, NORMAL, TANGENT
  kFloatOrNormalized,  // TEXCOORD_n: also normalized UNSIGNED_BYTE and UNSIGNED_SHORT
  kIndex,              // UNSIGNED_BYTE, UNSIGNED_SHORT, UNSIGNED_INT
};

bool allows(Components allowed, const tinygltf::Accessor& a) {
  const int t = a.componentType;
  switch (allowed) {
    case Components::kFloat:
      return t == TINYGLTF_COMPONENT_TYPE_FLOAT;
    case Components::kFloatOrNormalized:
      return t == TINYGLTF_COMPONENT_TYPE_FLOAT ||
             (a.normalized && (t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                               t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
    case Components::kIndex:
      return t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
             t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
             t == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  }
  return false;
}

const char* requirement(Components allowed) {
  switch (allowed) {
    case Components::kFloat:
      return "FLOAT";
    case Components::kFloatOrNormalized:
      return "FLOAT, normalized UNSIGNED_BYTE or normalized UNSIGNED_SHORT";
    case Components::kIndex:
      return "UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT";
  }
  return "";
}

// The elements of an accessor, checked: of an allowed type, inside its buffer view and buffer.
struct AccessorView {
  std::string label;  // "accessor 3 (NORMAL of mesh 0 primitive 0)"
  const unsigned char* first = nullptr;
  size_t stride = 0, count = 0;
  int component_type = 0;
  bool normalized = false;

  // Component c of element i; normalized integers as [0, 1].
  double component(size_t i, int c) const {
    const unsigned char* p =
        first + i * stride +
        static_cast<size_t>(c) * tinygltf::GetComponentSizeInBytes(component_type);
    switch (component_type) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? *p / 255.0 : *p;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, sizeof v);
        return normalized ? v / 65535.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p, sizeof v);
        return v;
      }
      default: {  // FLOAT, the only other type `allows` lets through
        float v;
        std::memcpy(&v, p, sizeof v);
        return v;
      }
    }
  }

  template <int N>
  glm::vec<N, float> element(size_t i) const {
    glm::vec<N, float> e;
    for (int c = 0; c < N; ++c) e[c] = static_cast<float>(component(i, c));
    return e;
  }
};

// `usage` says what reads the accessor ("NORMAL of mesh 0 primitive 0").
AccessorView accessorView(const Gltf& g, int index, const std::string& usage, int type,
                          Components allowed) {
  AccessorView view;
  view.label = "accessor " + std::to_string(index) + " (" + usage + ")";
  if (index < 0 || static_cast<size_t>(index) >= g.model.accessors.size())
    g.fail(view.label + " does not exist (the file has " +
           std::to_string(g.model.accessors.size()) + ")");
  const tinygltf::Accessor& a = g.model.accessors[static_cast<size_t>(index)];
  if (a.sparse.isSparse) g.fail(view.label + ": sparse accessors are not supported");
  if (a.bufferView < 0) g.fail(view.label + ": no buffer view (all zeros), which is not supported");
  if (a.type != type)
    g.fail(view.label + ": type " + typeName(a.type) + ", glTF requires " + typeName(type));
  if (!allows(allowed, a))
    g.fail(view.label + ": component type " + (a.normalized ? "normalized " : "") +
           componentName(a.componentType) + ", glTF requires " + requirement(allowed));
  if (const std::string problem = bufferViewProblem(g.model, a.bufferView); !problem.empty())
    g.fail(problem);
  const tinygltf::BufferView& bv = g.model.bufferViews[static_cast<size_t>(a.bufferView)];
  const size_t size = static_cast<size_t>(tinygltf::GetComponentSizeInBytes(a.componentType)) *
                      tinygltf::GetNumComponentsInType(a.type);
  view.stride = bv.byteStride != 0 ? bv.byteStride : size;
  if (view.stride < size)
    g.fail(view.label + ": elements of " + std::to_string(size) + " bytes, but buffer view " +
           std::to_string(a.bufferView) + " has a byteStride of " + std::to_string(view.stride));
  const size_t end = rangeEnd(a.byteOffset, view.stride, a.count, size);
  if (end > bv.byteLength)
    g.fail(view.label + " reads bytes " + byteRange(a.byteOffset, end) + " of buffer view " +
           std::to_string(a.bufferView) + ", which has " + std::to_string(bv.byteLength));
  view.first =
      g.model.buffers[static_cast<size_t>(bv.buffer)].data.data() + bv.byteOffset + a.byteOffset;
  view.count = a.count;
  view.component_type = a.componentType;
  view.normalized = a.normalized;
  return view;
}

void requireCount(const Gltf& g, const AccessorView& a, size_t vertices) {
  if (a.count != vertices)
    g.fail(a.label + ": count " + std::to_string(a.count) + ", but POSITION has " +
           std::to_string(vertices));
}

// --- glTF: meshes --------------------------------------------------------------------------

// glTF 2.0, 3.7.2.1: without normals, flat normals, and tangents ignored. Each triangle gets
// vertices of its own, with its face's normal (the default normal where it has no area).
void makeFlat(MeshData& mesh) {
  std::vector<Vertex> flat;
  flat.reserve(mesh.indices.size());
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    Vertex v[3] = {mesh.vertices[mesh.indices[t]], mesh.vertices[mesh.indices[t + 1]],
                   mesh.vertices[mesh.indices[t + 2]]};
    const glm::dvec3 a(v[0].position), b(v[1].position), c(v[2].position);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    for (Vertex& x : v) {
      if (glm::length(n) > 0.0) x.normal = glm::normalize(n);
      flat.push_back(x);
    }
  }
  mesh.vertices = std::move(flat);
  for (size_t i = 0; i < mesh.indices.size(); ++i) mesh.indices[i] = static_cast<uint32_t>(i);
}

MeshData readPrimitive(const Gltf& g, size_t mesh_index, size_t primitive_index) {
  const tinygltf::Primitive& p = g.model.meshes[mesh_index].primitives[primitive_index];
  const std::string where =
      "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(primitive_index);
  if (p.mode != TINYGLTF_MODE_TRIANGLES)
    g.fail(where + ": mode " + modeName(p.mode) + ", only TRIANGLES are drawn");
  const auto accessorOf = [&](const char* attribute) {
    const auto it = p.attributes.find(attribute);
    return it == p.attributes.end() ? -1 : it->second;
  };
  const auto of = [&](const std::string& usage) { return usage + " of " + where; };
  if (accessorOf("POSITION") < 0) g.fail(where + ": no POSITION");

  MeshData mesh;
  const AccessorView position = accessorView(g, accessorOf("POSITION"), of("POSITION"),
                                             TINYGLTF_TYPE_VEC3, Components::kFloat);
  mesh.vertices.resize(position.count);
  for (size_t i = 0; i < position.count; ++i) mesh.vertices[i].position = position.element<3>(i);
  const bool has_normals = accessorOf("NORMAL") >= 0;
  if (has_normals) {
    const AccessorView normal =
        accessorView(g, accessorOf("NORMAL"), of("NORMAL"), TINYGLTF_TYPE_VEC3, Components::kFloat);
    requireCount(g, normal, position.count);
    for (size_t i = 0; i < normal.count; ++i) mesh.vertices[i].normal = normal.element<3>(i);
  }
  if (accessorOf("TEXCOORD_0") >= 0) {
    const AccessorView uv = accessorView(g, accessorOf("TEXCOORD_0"), of("TEXCOORD_0"),
                                         TINYGLTF_TYPE_VEC2, Components::kFloatOrNormalized);
    requireCount(g, uv, position.count);
    for (size_t i = 0; i < uv.count; ++i) mesh.vertices[i].uv = uv.element<2>(i);
  }
  if (has_normals && accessorOf("TANGENT") >= 0) {
    const AccessorView tangent = accessorView(g, accessorOf("TANGENT"), of("TANGENT"),
                                              TINYGLTF_TYPE_VEC4, Components::kFloat);
    requireCount(g, tangent, position.count);
    for (size_t i = 0; i < tangent.count; ++i) mesh.vertices[i].tangent = tangent.element<4>(i);
    mesh.has_tangents = true;
  }

  if (p.indices >= 0) {
    const AccessorView indices =
        accessorView(g, p.indices, of("indices"), TINYGLTF_TYPE_SCALAR, Components::kIndex);
    mesh.indices.resize(indices.count);
    for (size_t i = 0; i < indices.count; ++i) {
      mesh.indices[i] = static_cast<uint32_t>(indices.component(i, 0));
      if (mesh.indices[i] >= position.count)
        g.fail(where + ": index " + std::to_string(mesh.indices[i]) + " (number " +
               std::to_string(i) + ") is out of range: POSITION has " +
               std::to_string(position.count) + " vertices");
    }
  } else {
    mesh.indices.resize(position.count);
    for (size_t i = 0; i < position.count; ++i) mesh.indices[i] = static_cast<uint32_t>(i);
  }
  if (mesh.indices.size() % 3 != 0)
    g.fail(where + ": " + std::to_string(mesh.indices.size()) +
           (p.indices >= 0 ? " indices" : " vertices and no indices") +
           ", not a whole number of triangles");
  if (!has_normals) makeFlat(mesh);
  return mesh;
}

// --- glTF: the node hierarchy --------------------------------------------------------------

// `count` numbers, or none (the default): anything else is an error.
bool hasNumbers(const Gltf& g, int node, const char* what, const std::vector<double>& v,
                size_t count) {
  if (!v.empty() && v.size() != count)
    g.fail("node " + std::to_string(node) + ": " + what + " has " + std::to_string(v.size()) +
           " numbers, glTF requires " + std::to_string(count));
  return !v.empty();
}

// The node's matrix, or T * R * S (glTF 2.0, 3.5.3; matrices column-major, rotation a unit
// quaternion x, y, z, w).
glm::dmat4 localTransform(const Gltf& g, int index) {
  const tinygltf::Node& n = g.model.nodes[static_cast<size_t>(index)];
  if (hasNumbers(g, index, "matrix", n.matrix, 16)) return glm::make_mat4(n.matrix.data());
  glm::dmat4 m(1.0);
  if (hasNumbers(g, index, "translation", n.translation, 3))
    m = glm::translate(m, glm::make_vec3(n.translation.data()));
  if (hasNumbers(g, index, "rotation", n.rotation, 4))
    m *= glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  if (hasNumbers(g, index, "scale", n.scale, 3)) m = glm::scale(m, glm::make_vec3(n.scale.data()));
  return m;
}

// The nodes a scene draws: the default scene's, else scene 0's, else (no scenes) every node that
// is no other node's child.
std::vector<int> rootNodes(const Gltf& g) {
  const auto& scenes = g.model.scenes;
  if (g.model.defaultScene >= 0) {
    if (static_cast<size_t>(g.model.defaultScene) >= scenes.size())
      g.fail("scene " + std::to_string(g.model.defaultScene) + " does not exist (the file has " +
             std::to_string(scenes.size()) + ")");
    return scenes[static_cast<size_t>(g.model.defaultScene)].nodes;
  }
  if (!scenes.empty()) return scenes[0].nodes;
  std::vector<bool> child(g.model.nodes.size(), false);
  for (const tinygltf::Node& n : g.model.nodes)
    for (int c : n.children)
      if (c >= 0 && static_cast<size_t>(c) < child.size()) child[static_cast<size_t>(c)] = true;
  std::vector<int> roots;
  for (size_t i = 0; i < child.size(); ++i)
    if (!child[i]) roots.push_back(static_cast<int>(i));
  return roots;
}

// The primitives of mesh `mesh_index` of node `node` ("node 3"), placed by `world`.
void addMeshOfNode(const Gltf& g, const std::string& node, int mesh_index, const glm::dmat4& world,
                   GltfModel& out) {
  if (static_cast<size_t>(mesh_index) >= g.model.meshes.size())
    g.fail(node + ": mesh " + std::to_string(mesh_index) + " does not exist (the file has " +
           std::to_string(g.model.meshes.size()) + ")");
  const tinygltf::Mesh& mesh = g.model.meshes[static_cast<size_t>(mesh_index)];
  for (size_t k = 0; k < mesh.primitives.size(); ++k) {
    const int material = mesh.primitives[k].material;
    if (material >= 0 && static_cast<size_t>(material) >= out.materials.size())
      g.fail("mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(k) +
             ": material " + std::to_string(material) + " does not exist (the file has " +
             std::to_string(out.materials.size()) + ")");
    out.primitives.push_back(
        {readPrimitive(g, static_cast<size_t>(mesh_index), k), glm::mat4(world), material});
  }
}

// Adds the primitives of the tree under node `root`, depth first, children in their order. The
// walk keeps its own stack: a chain of 10,000 nested nodes (a 219 KB file) overflowed the call
// stack of a recursive one. `on_path` marks the ancestors of the node being entered, so that a
// cycle is an error, and `reached_from` names who referred to each node reached so far: a node
// reached twice is an error (glTF 2.0, 3.5.1: disjoint trees, each node with one parent at most),
// else nodes that list the next one twice would draw it 2^n times.
void addTree(const Gltf& g, int root, std::vector<bool>& on_path,
             std::vector<std::string>& reached_from, GltfModel& out) {
  const auto& nodes = g.model.nodes;
  struct Entered {
    int index;
    glm::dmat4 world;
    size_t next_child = 0;
  };
  std::vector<Entered> stack;
  const auto enter = [&](int index, const std::string& referrer, const glm::dmat4& parent) {
    if (index < 0 || static_cast<size_t>(index) >= nodes.size())
      g.fail(referrer + ": node " + std::to_string(index) + " does not exist (the file has " +
             std::to_string(nodes.size()) + ")");
    const std::string name = "node " + std::to_string(index);
    if (on_path[static_cast<size_t>(index)])
      g.fail(name + " is its own ancestor (the node hierarchy has a cycle)");
    std::string& first_referrer = reached_from[static_cast<size_t>(index)];
    if (!first_referrer.empty())
      g.fail(name + " is referred to twice (by " + first_referrer + " and by " + referrer +
             "): glTF requires each node to have one parent at most");
    first_referrer = referrer;
    const tinygltf::Node& node = nodes[static_cast<size_t>(index)];
    const glm::dmat4 world = parent * localTransform(g, index);
    if (node.mesh >= 0) addMeshOfNode(g, name, node.mesh, world, out);
    on_path[static_cast<size_t>(index)] = true;
    stack.push_back({index, world});
  };
  enter(root, "scene", glm::dmat4(1.0));
  while (!stack.empty()) {
    const Entered top = stack.back();
    const auto& children = nodes[static_cast<size_t>(top.index)].children;
    if (top.next_child == children.size()) {
      on_path[static_cast<size_t>(top.index)] = false;
      stack.pop_back();
      continue;
    }
    ++stack.back().next_child;
    enter(children[top.next_child], "node " + std::to_string(top.index), top.world);
  }
}

// --- glTF: materials -----------------------------------------------------------------------

// The absolute path of the image file behind texture `texture` of `slot` ("baseColorTexture")
// of material `material`, "" where it has none; the file must exist.
std::string texturePath(const Gltf& g, size_t material, const char* slot, int texture) {
  if (texture < 0) return "";
  const std::string what = "material " + std::to_string(material) + " (" + slot + "): ";
  const auto& textures = g.model.textures;
  const auto& images = g.model.images;
  if (static_cast<size_t>(texture) >= textures.size())
    g.fail(what + "texture " + std::to_string(texture) + " does not exist (the file has " +
           std::to_string(textures.size()) + ")");
  const int source = textures[static_cast<size_t>(texture)].source;
  if (source < 0) g.fail(what + "texture " + std::to_string(texture) + " has no source image");
  if (static_cast<size_t>(source) >= images.size())
    g.fail(what + "image " + std::to_string(source) + " does not exist (the file has " +
           std::to_string(images.size()) + ")");
  const std::string& uri = images[static_cast<size_t>(source)].uri;  // empty where embedded
  const std::string image = "image " + std::to_string(source);
  if (uri.empty())
    g.fail(what + image + " is embedded in the glTF; only image files beside it are supported");
  const fs::path path = (g.dir / percentDecode(uri)).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) g.fail(what + image + " (" + uri + "): no such file");
  return path.string();
}

GltfMaterial readMaterial(const Gltf& g, size_t index) {
  const tinygltf::Material& m = g.model.materials[index];
  const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
  GltfMaterial out;
  out.name = m.name;
  out.base_color_factor = glm::vec4(glm::make_vec4(pbr.baseColorFactor.data()));
  out.metallic_factor = static_cast<float>(pbr.metallicFactor);
  out.roughness_factor = static_cast<float>(pbr.roughnessFactor);
  out.emissive_factor = glm::vec3(glm::make_vec3(m.emissiveFactor.data()));
  out.normal_scale = static_cast<float>(m.normalTexture.scale);
  out.occlusion_strength = static_cast<float>(m.occlusionTexture.strength);
  out.base_color_texture = texturePath(g, index, "baseColorTexture", pbr.baseColorTexture.index);
  out.metallic_roughness_texture =
      texturePath(g, index, "metallicRoughnessTexture", pbr.metallicRoughnessTexture.index);
  out.normal_texture = texturePath(g, index, "normalTexture", m.normalTexture.index);
  out.occlusion_texture = texturePath(g, index, "occlusionTexture", m.occlusionTexture.index);
  out.emissive_texture = texturePath(g, index, "emissiveTexture", m.emissiveTexture.index);
  if (m.alphaMode != "OPAQUE" && m.alphaMode != "MASK" && m.alphaMode != "BLEND")
    g.fail("material " + std::to_string(index) + ": alphaMode " + m.alphaMode +
           ", glTF allows OPAQUE, MASK or BLEND");
  out.alpha_mode = m.alphaMode;
  out.alpha_cutoff = static_cast<float>(m.alphaCutoff);
  return out;
}

}  // namespace

MeshData uvSphere(int segments) {
  if (segments < 4 || segments > 4096)
    throw std::invalid_argument("uvSphere: segments " + std::to_string(segments) +
                                " is outside [4, 4096]");
  const int columns = segments, rows = segments / 2;
  // North pole (one vertex per column, at its middle), rings 1 .. rows - 1 (columns + 1 vertices,
  // the seam twice), south pole.
  const auto ring = [&](int i, int j) {
    return static_cast<uint32_t>(columns + (i - 1) * (columns + 1) + j);
  };
  const auto south = [&](int j) { return ring(rows, j); };
  MeshData mesh;
  mesh.has_tangents = true;
  mesh.vertices.reserve(static_cast<size_t>(rows - 1) * (columns + 1) + 2 * columns);
  mesh.indices.reserve(static_cast<size_t>(6) * columns * (rows - 1));
  for (int j = 0; j < columns; ++j)
    mesh.vertices.push_back(sphereVertex(0, rows, j + 0.5, columns));
  for (int i = 1; i < rows; ++i)
    for (int j = 0; j <= columns; ++j) mesh.vertices.push_back(sphereVertex(i, rows, j, columns));
  for (int j = 0; j < columns; ++j)
    mesh.vertices.push_back(sphereVertex(rows, rows, j + 0.5, columns));
  // Counter-clockwise seen from outside: down the column (+v), then east (+u).
  for (int j = 0; j < columns; ++j)
    addTriangle(mesh, static_cast<uint32_t>(j), ring(1, j), ring(1, j + 1));
  for (int i = 1; i + 1 < rows; ++i)
    for (int j = 0; j < columns; ++j) {
      addTriangle(mesh, ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
      addTriangle(mesh, ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
    }
  for (int j = 0; j < columns; ++j)
    addTriangle(mesh, ring(rows - 1, j), south(j), ring(rows - 1, j + 1));
  return mesh;
}

size_t GltfModel::triangles() const {
  size_t n = 0;
  for (const GltfPrimitive& p : primitives) n += p.mesh.indices.size() / 3;
  return n;
}

GltfModel loadGltf(const fs::path& file) {
  const std::string name = file.string();
  const std::string bytes = readTextFile(file);
  const fs::path dir = fs::absolute(file).parent_path();
  if (const std::string json = isGlb(bytes) ? glbJson(bytes) : bytes; !json.empty())
    checkBufferFiles(json, name, dir);
  const tinygltf::Model model = parseGltf(bytes, name, dir);
  const Gltf g{model, name, dir};
  for (const std::string& extension : model.extensionsRequired)
    g.fail("requires extension " + extension + ", which is not supported");

  GltfModel out;
  for (size_t i = 0; i < model.materials.size(); ++i) out.materials.push_back(readMaterial(g, i));
  std::vector<bool> on_path(model.nodes.size(), false);
  std::vector<std::string> reached_from(model.nodes.size());
  for (int root : rootNodes(g)) addTree(g, root, on_path, reached_from, out);
  if (out.triangles() == 0) g.fail("the scene draws no triangles");
  return out;
}

}  // namespace pbrcheck::scene
