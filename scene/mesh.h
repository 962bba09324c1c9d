// Triangle meshes: the UV sphere, and glTF 2.0 models (through tinygltf).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace pbrcheck::scene {

struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec2 uv{0.0f};
  glm::vec4 tangent{0.0f};  // xyz along +u, w = handedness (+1 or -1); all 0 where absent
};

struct MeshData {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise seen from outside
  bool has_tangents = false;
};

// A sphere of radius 1 about the origin: `segments` columns around (longitude) and segments / 2
// rows (latitude), the seam and the poles' vertices duplicated so that u runs 0 -> 1 across the
// texture. u = longitude / (2 pi) increasing eastward seen from +Y, v = 0 at the north pole (+Y)
// and 1 at the south pole; the normal is the position; the tangent is d position / du normalised
// (at the poles the limit along the column), handedness +1. Each pole has one vertex per column,
// at the column's middle u. segments in [4, 4096] (std::invalid_argument otherwise).
MeshData uvSphere(int segments);

struct GltfMaterial {
  std::string name;
  glm::vec4 base_color_factor{1.0f};
  float metallic_factor = 1.0f, roughness_factor = 1.0f;
  glm::vec3 emissive_factor{0.0f};
  float normal_scale = 1.0f, occlusion_strength = 1.0f;
  // Absolute paths of the images, empty where the material has none. As glTF defines them, the
  // metallicRoughness texture holds roughness in G (channel 1) and metalness in B (channel 2), and
  // the occlusion texture occlusion in R (channel 0).
  std::string base_color_texture, metallic_roughness_texture, normal_texture, occlusion_texture,
      emissive_texture;
  std::string alpha_mode = "OPAQUE";  // OPAQUE, MASK or BLEND
  float alpha_cutoff = 0.5f;
};

struct GltfPrimitive {
  MeshData mesh;
  glm::mat4 transform{1.0f};  // the node's world transform
  int material = -1;          // index into GltfModel::materials, -1 for the default material
};

struct GltfModel {
  std::vector<GltfPrimitive> primitives;  // every triangle primitive of the default scene
  std::vector<GltfMaterial> materials;
  size_t triangles() const;
};

// Loads a .gltf (with its .bin and images beside it) or a .glb. InputError naming the file and
// the problem: unreadable or malformed glTF, a missing buffer or image file, an accessor out of its
// buffer's range, a component type or accessor type glTF does not allow for the attribute, a
// primitive that is not a triangle list, no POSITION. Images are not decoded here (only checked
// to exist); texture coordinates set 0 is used. Also an error: an index out of range, a required
// extension, an image embedded in the file (a buffer view or data URI: materials name files), a
// sparse accessor. A primitive without NORMAL gets flat normals, its vertices unshared, and its
// TANGENT ignored (glTF 2.0, 3.7.2.1); one without indices draws its vertices in order.
GltfModel loadGltf(const std::filesystem::path& file);

}  // namespace pbrcheck::scene
