// Meshes (scene/mesh.h): the UV sphere's topology, frame and orientation and its area converging
// to 4 pi; glTF models written here (a quad: indexed or not, every index type, interleaved with
// byteStride, normalized uvs, flat normals, tangents, node transforms, scenes, textures, .glb),
// every error on a broken file, and the shared assets' DamagedHelmet and Lantern.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/error.h"
#include "io/image_io.h"
#include "scene/mesh.h"
#include "support/assets.h"
#include "support/errors.h"
#include "support/fixtures.h"

namespace pbrcheck::scene {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kPi = std::numbers::pi;

// --- UV sphere -----------------------------------------------------------------------------

double triangleArea(const MeshData& m, size_t t) {
  const glm::dvec3 a(m.vertices[m.indices[t]].position), b(m.vertices[m.indices[t + 1]].position),
      c(m.vertices[m.indices[t + 2]].position);
  return 0.5 * glm::length(glm::cross(b - a, c - a));
}

// segments columns around and segments / 2 rows: rings 1 .. rows - 1 of segments + 1 vertices
// (the seam twice) and one vertex per column at each pole; 2 triangles per cell but one at the
// poles.
TEST(UvSphere, VertexAndTriangleCounts) {
  for (int s : {4, 5, 16, 64, 1000}) {
    const MeshData m = uvSphere(s);
    const size_t rows = static_cast<size_t>(s / 2), columns = static_cast<size_t>(s);
    EXPECT_EQ(m.vertices.size(), (rows - 1) * (columns + 1) + 2 * columns) << s;
    EXPECT_EQ(m.indices.size(), 3 * 2 * columns * (rows - 1)) << s;
    EXPECT_TRUE(m.has_tangents);
    EXPECT_LT(*std::max_element(m.indices.begin(), m.indices.end()), m.vertices.size());
  }
  EXPECT_THROW(uvSphere(3), std::invalid_argument);
  EXPECT_THROW(uvSphere(4097), std::invalid_argument);
}

// The normal is the position, of unit length; u and v lie in [0, 1], v = 0 at the north pole
// (+Y) and 1 at the south pole, and v = (1 - y) / 2 at the equator and poles.
TEST(UvSphere, NormalsArePositionsAndUvsAreInTheUnitSquare) {
  const MeshData m = uvSphere(32);
  for (const Vertex& v : m.vertices) {
    ASSERT_EQ(v.normal, v.position);
    ASSERT_NEAR(glm::length(glm::dvec3(v.normal)), 1.0, 1e-6);
    ASSERT_GE(v.uv.x, 0.0f);
    ASSERT_LE(v.uv.x, 1.0f);
    ASSERT_GE(v.uv.y, 0.0f);
    ASSERT_LE(v.uv.y, 1.0f);
    if (v.uv.y == 0.0f || v.uv.y == 0.5f || v.uv.y == 1.0f) {
      ASSERT_NEAR(v.position.y, 1.0f - 2.0f * v.uv.y, 1e-7);
    }
  }
}

// The seam's two columns (u = 0 and u = 1) share positions, normals and tangents exactly.
TEST(UvSphere, SeamVerticesCoincide) {
  const MeshData m = uvSphere(16);
  int pairs = 0;
  for (const Vertex& a : m.vertices)
    for (const Vertex& b : m.vertices)
      if (a.uv.x == 0.0f && b.uv.x == 1.0f && a.uv.y == b.uv.y) {
        EXPECT_EQ(a.position, b.position);
        EXPECT_EQ(a.normal, b.normal);
        EXPECT_EQ(a.tangent, b.tangent);
        ++pairs;
      }
  EXPECT_EQ(pairs, 16 / 2 - 1);
}

// Triangles are counter-clockwise seen from outside: the face normal (b - a) x (c - a) points
// away from the centre. None is degenerate (the poles have one triangle per column).
TEST(UvSphere, TrianglesAreCounterClockwiseFromOutside) {
  for (int s : {4, 7, 64}) {
    const MeshData m = uvSphere(s);
    for (size_t t = 0; t < m.indices.size(); t += 3) {
      const glm::dvec3 a(m.vertices[m.indices[t]].position),
          b(m.vertices[m.indices[t + 1]].position), c(m.vertices[m.indices[t + 2]].position);
      ASSERT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0) << s << ": " << t / 3;
      ASSERT_GT(triangleArea(m, t), 0.0) << s << ": " << t / 3;
    }
  }
}

// The tangent is unit, orthogonal to the normal, handedness +1, along each triangle's d p / d u
// (from its edges and uvs, as MikkTSpace derives it); the bitangent cross(N, T) w points along
// -d p / d v, up the image: the direction of a normal map's +Y (textures.h, OpenGL convention).
TEST(UvSphere, TangentFrameFollowsTheUvs) {
  const MeshData m = uvSphere(64);
  for (const Vertex& v : m.vertices) {
    ASSERT_NEAR(glm::length(glm::dvec3(glm::vec3(v.tangent))), 1.0, 1e-6);
    ASSERT_NEAR(glm::dot(glm::dvec3(glm::vec3(v.tangent)), glm::dvec3(v.normal)), 0.0, 1e-6);
    ASSERT_EQ(v.tangent.w, 1.0f);
  }
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const Vertex& a = m.vertices[m.indices[t]];
    const Vertex& b = m.vertices[m.indices[t + 1]];
    const Vertex& c = m.vertices[m.indices[t + 2]];
    const glm::dvec3 e1 = glm::dvec3(b.position - a.position),
                     e2 = glm::dvec3(c.position - a.position);
    const glm::dvec2 d1 = glm::dvec2(b.uv - a.uv), d2 = glm::dvec2(c.uv - a.uv);
    const double det = d1.x * d2.y - d2.x * d1.y;
    const glm::dvec3 dpdu = (e1 * d2.y - e2 * d1.y) / det, dpdv = (e2 * d1.x - e1 * d2.x) / det;
    for (const Vertex* v : {&a, &b, &c}) {
      const glm::dvec3 tangent(glm::vec3(v->tangent)), normal(v->normal);
      ASSERT_GT(glm::dot(tangent, glm::normalize(dpdu)), 0.99) << t / 3;
      const glm::dvec3 bitangent = glm::cross(normal, tangent) * static_cast<double>(v->tangent.w);
      ASSERT_LT(glm::dot(bitangent, glm::normalize(dpdv)), -0.99) << t / 3;
    }
  }
}

// The area of the inscribed mesh converges to 4 pi from below, with second-order error (the
// error shrinks about 16-fold each time the segments quadruple).
TEST(UvSphere, AreaConvergesToFourPi) {
  double previous_error = 0.0;
  for (int s : {8, 32, 128, 512}) {
    const MeshData m = uvSphere(s);
    double area = 0.0;
    for (size_t t = 0; t < m.indices.size(); t += 3) area += triangleArea(m, t);
    const double error = 4.0 * kPi - area;
    EXPECT_GT(error, 0.0) << s;
    if (previous_error > 0.0) {
      EXPECT_GT(previous_error / error, 12.0) << s;
    }
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-4 * 4.0 * kPi);
}

// --- glTF files ----------------------------------------------------------------------------

template <class T>
void append(std::string& bin, const std::vector<T>& values) {
  bin.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

json view(size_t offset, size_t length) {
  return {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}};
}

json accessor(int view_index, int component_type, int count, const char* type) {
  return {{"bufferView", view_index},
          {"componentType", component_type},
          {"count", count},
          {"type", type}};
}

constexpr int kUnsignedByte = 5121, kUnsignedShort = 5123, kUnsignedInt = 5125, kFloat = 5126;

// A glTF document, its buffer, and the image files to create beside it.
struct GltfFiles {
  json doc;
  std::string bin;
  bool write_bin = true;
  std::vector<std::string> images;
};

// The unit quad (0, 0, 0) .. (1, 1, 0) facing +z: two triangles. Accessors 0 POSITION, 1 NORMAL,
// 2 TEXCOORD_0, 3 indices of `index_type`, each in buffer view 0 .. 3 of buffer 0 (quad.bin);
// material 0 has factors only.
GltfFiles quad(int index_type = kUnsignedShort) {
  GltfFiles f;
  append(f.bin, std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  append(f.bin, std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1});
  append(f.bin, std::vector<float>{0, 1, 1, 1, 1, 0, 0, 0});
  const std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3};
  if (index_type == kUnsignedByte)
    append(f.bin, std::vector<uint8_t>(indices.begin(), indices.end()));
  if (index_type == kUnsignedShort)
    append(f.bin, std::vector<uint16_t>(indices.begin(), indices.end()));
  if (index_type == kUnsignedInt) append(f.bin, indices);
  f.doc = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", json::array({{{"nodes", {0}}}})},
      {"nodes", json::array({{{"mesh", 0}}})},
      {"meshes",
       json::array(
           {{{"primitives",
              json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}},
                            {"indices", 3},
                            {"material", 0}}})}}})},
      {"materials", json::array({{{"name", "quad"},
                                  {"pbrMetallicRoughness",
                                   {{"baseColorFactor", {0.5, 0.25, 1.0, 0.75}},
                                    {"metallicFactor", 0.25},
                                    {"roughnessFactor", 0.75}}}}})},
      {"buffers", json::array({{{"uri", "quad.bin"}, {"byteLength", f.bin.size()}}})},
      {"bufferViews",
       json::array({view(0, 48), view(48, 48), view(96, 32), view(128, f.bin.size() - 128)})},
      {"accessors",
       json::array({accessor(0, kFloat, 4, "VEC3"), accessor(1, kFloat, 4, "VEC3"),
                    accessor(2, kFloat, 4, "VEC2"), accessor(3, index_type, 6, "SCALAR")})},
  };
  return f;
}

json& primitive(GltfFiles& f) { return f.doc["meshes"][0]["primitives"][0]; }

void setBin(GltfFiles& f, std::string bin) {
  f.bin = std::move(bin);
  f.doc["buffers"][0]["byteLength"] = f.bin.size();
}

// A GLB 2.0 container: header, the JSON chunk (padded with spaces), the BIN chunk (zeros).
std::string glb(json doc, std::string bin) {
  doc["buffers"][0].erase("uri");
  std::string text = doc.dump();
  text.resize((text.size() + 3) / 4 * 4, ' ');
  bin.resize((bin.size() + 3) / 4 * 4, '\0');
  std::string out;
  const auto word = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  out += "glTF";
  word(2);
  word(static_cast<uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  word(static_cast<uint32_t>(text.size()));
  word(0x4E4F534A);  // JSON
  out += text;
  word(static_cast<uint32_t>(bin.size()));
  word(0x004E4942);  // BIN
  out += bin;
  return out;
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

using test::errorOf;

class GltfFilesTest : public test::TempDirTest {
 protected:
  // Writes quad.gltf (and its buffer and images) and loads it.
  std::string write(const GltfFiles& f) {
    writeBytes(path("quad.gltf"), f.doc.dump(2));
    if (f.write_bin) writeBytes(path("quad.bin"), f.bin);
    Image pixel{1, 1, 3, {0.5f, 0.5f, 0.5f}};
    for (const std::string& image : f.images) writePng(path(image), pixel);
    return path("quad.gltf");
  }
  GltfModel load(const GltfFiles& f) { return loadGltf(write(f)); }
};

void expectQuad(const MeshData& m) {
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(m.vertices[2].position, glm::vec3(1, 1, 0));
  EXPECT_EQ(m.vertices[3].uv, glm::vec2(0, 0));
  EXPECT_EQ(m.vertices[1].uv, glm::vec2(1, 1));
  for (const Vertex& v : m.vertices) EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
}

// The quad: its vertices, indices, material factors, an identity transform, no tangents.
TEST_F(GltfFilesTest, LoadsAQuad) {
  const GltfModel model = load(quad());
  ASSERT_EQ(model.primitives.size(), 1u);
  const GltfPrimitive& p = model.primitives[0];
  expectQuad(p.mesh);
  EXPECT_FALSE(p.mesh.has_tangents);
  EXPECT_EQ(p.mesh.vertices[0].tangent, glm::vec4(0.0f));
  EXPECT_EQ(p.transform, glm::mat4(1.0f));
  EXPECT_EQ(p.material, 0);
  EXPECT_EQ(model.triangles(), 2u);
  ASSERT_EQ(model.materials.size(), 1u);
  const GltfMaterial& m = model.materials[0];
  EXPECT_EQ(m.name, "quad");
  EXPECT_EQ(m.base_color_factor, glm::vec4(0.5f, 0.25f, 1.0f, 0.75f));
  EXPECT_EQ(m.metallic_factor, 0.25f);
  EXPECT_EQ(m.roughness_factor, 0.75f);
  EXPECT_EQ(m.emissive_factor, glm::vec3(0.0f));
  EXPECT_EQ(m.alpha_mode, "OPAQUE");
  EXPECT_TRUE(m.base_color_texture.empty());
}

// Indices of every type glTF allows read the same.
TEST_F(GltfFilesTest, ReadsEveryIndexType) {
  for (int type : {kUnsignedByte, kUnsignedShort, kUnsignedInt}) {
    const GltfModel model = load(quad(type));
    expectQuad(model.primitives.at(0).mesh);
  }
}

// Without indices the vertices are drawn in order: 0 .. n - 1.
TEST_F(GltfFilesTest, GeneratesIndicesWhereThereAreNone) {
  GltfFiles f = quad();
  primitive(f).erase("indices");
  f.doc["accessors"][0]["count"] = 3;
  f.doc["accessors"][1]["count"] = 3;
  f.doc["accessors"][2]["count"] = 3;
  const MeshData m = load(f).primitives.at(0).mesh;
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(m.vertices.size(), 3u);
}

// One interleaved buffer view (byteStride 32): position, normal and uv as normalized
// UNSIGNED_SHORT at offsets 0, 12, 24, 4 bytes of padding. 65535 reads 1, 32768 reads 32768 /
// 65535.
TEST_F(GltfFilesTest, ReadsInterleavedAttributesAndNormalizedUvs) {
  GltfFiles f = quad();
  std::string bin;
  const float positions[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const uint16_t uvs[4][2] = {{0, 65535}, {65535, 65535}, {65535, 0}, {0, 32768}};
  for (int i = 0; i < 4; ++i) {
    append(bin, std::vector<float>(positions[i], positions[i] + 3));
    append(bin, std::vector<float>{0, 0, 1});
    append(bin, std::vector<uint16_t>(uvs[i], uvs[i] + 2));
    append(bin, std::vector<uint8_t>(4, 0xEE));
  }
  append(bin, std::vector<uint16_t>{0, 1, 2, 0, 2, 3});
  setBin(f, bin);
  json interleaved = view(0, 128);
  interleaved["byteStride"] = 32;
  f.doc["bufferViews"] = json::array({interleaved, view(128, 12)});
  f.doc["accessors"] = json::array({accessor(0, kFloat, 4, "VEC3"), accessor(0, kFloat, 4, "VEC3"),
                                    accessor(0, kUnsignedShort, 4, "VEC2"),
                                    accessor(1, kUnsignedShort, 6, "SCALAR")});
  f.doc["accessors"][1]["byteOffset"] = 12;
  f.doc["accessors"][2]["byteOffset"] = 24;
  f.doc["accessors"][2]["normalized"] = true;
  const MeshData m = load(f).primitives.at(0).mesh;
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[2].position, glm::vec3(1, 1, 0));
  EXPECT_EQ(m.vertices[3].normal, glm::vec3(0, 0, 1));
  EXPECT_EQ(m.vertices[1].uv, glm::vec2(1, 1));
  EXPECT_EQ(m.vertices[3].uv, glm::vec2(0.0f, static_cast<float>(32768 / 65535.0)));
}

// Normalized UNSIGNED_BYTE uvs: 255 reads 1, 51 reads 0.2.
TEST_F(GltfFilesTest, ReadsNormalizedByteUvs) {
  GltfFiles f = quad();
  std::string bin = f.bin.substr(0, 96);
  append(bin, std::vector<uint8_t>{0, 255, 255, 255, 255, 0, 0, 51});
  append(bin, std::vector<uint16_t>{0, 1, 2, 0, 2, 3});
  setBin(f, bin);
  f.doc["bufferViews"][2] = view(96, 8);
  f.doc["bufferViews"][3] = view(104, 12);
  f.doc["accessors"][2]["componentType"] = kUnsignedByte;
  f.doc["accessors"][2]["normalized"] = true;
  const MeshData m = load(f).primitives.at(0).mesh;
  EXPECT_EQ(m.vertices[1].uv, glm::vec2(1, 1));
  EXPECT_EQ(m.vertices[3].uv, glm::vec2(0.0f, static_cast<float>(51 / 255.0)));
}

// Without NORMAL (glTF 3.7.2.1): flat normals, each triangle with vertices of its own. A roof of
// two triangles folded along x = y: each gets its own face's normal.
TEST_F(GltfFilesTest, ComputesFlatNormalsWhereThereAreNone) {
  GltfFiles f = quad();
  primitive(f)["attributes"].erase("NORMAL");
  std::string bin;
  append(bin, std::vector<float>{0, 0, 0, 1, 0, 1, 1, 1, 0, 0, 1, 1});  // (1, 0) and (0, 1) lifted
  bin += f.bin.substr(48);
  setBin(f, bin);
  const MeshData m = load(f).primitives.at(0).mesh;
  ASSERT_EQ(m.vertices.size(), 6u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
  const glm::vec3 first = glm::normalize(glm::vec3(-1, 1, 1)),
                  second = glm::normalize(glm::vec3(1, -1, 1));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(glm::distance(m.vertices[i].normal, first), 0.0f, 1e-6f) << i;
    EXPECT_NEAR(glm::distance(m.vertices[3 + i].normal, second), 0.0f, 1e-6f) << i;
  }
  EXPECT_EQ(m.vertices[4].position, glm::vec3(1, 1, 0));
  EXPECT_EQ(m.vertices[4].uv, glm::vec2(1, 0));
  EXPECT_FALSE(m.has_tangents);
}

// TANGENT (VEC4 float) is read with its handedness, and has_tangents set.
TEST_F(GltfFilesTest, ReadsTangents) {
  GltfFiles f = quad();
  std::string bin = f.bin;
  append(bin, std::vector<float>{1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, -1, 1, 0, 0, -1});
  setBin(f, bin);
  f.doc["bufferViews"].push_back(view(140, 64));
  f.doc["accessors"].push_back(accessor(4, kFloat, 4, "VEC4"));
  primitive(f)["attributes"]["TANGENT"] = 4;
  const MeshData m = load(f).primitives.at(0).mesh;
  EXPECT_TRUE(m.has_tangents);
  EXPECT_EQ(m.vertices[0].tangent, glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(m.vertices[3].tangent, glm::vec4(1, 0, 0, -1));
}

// World transforms compose down the hierarchy: parent * child, each its matrix or T * R * S.
TEST_F(GltfFilesTest, ComposesNodeTransforms) {
  GltfFiles f = quad();
  const double s = std::sqrt(0.5);
  f.doc["nodes"] = json::array({
      {{"translation", {1, 2, 3}}, {"children", {1, 2}}},
      {{"mesh", 0}, {"translation", {0, 0, 1}}, {"rotation", {0, 0, s, s}}, {"scale", {2, 2, 2}}},
      {{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1}}},
  });
  const GltfModel model = load(f);
  ASSERT_EQ(model.primitives.size(), 2u);
  const glm::mat4& rotated = model.primitives[0].transform;
  // x scaled to 2 x, turned 90 degrees about z to 2 y, moved by (0, 0, 1), then by the parent's.
  const glm::vec4 x = rotated * glm::vec4(1, 0, 0, 1);
  EXPECT_NEAR(glm::distance(x, glm::vec4(1, 4, 4, 1)), 0.0f, 1e-6f);
  EXPECT_EQ(model.primitives[1].transform * glm::vec4(0, 0, 0, 1), glm::vec4(6, 8, 10, 1));
  EXPECT_EQ(model.triangles(), 4u);
}

// A chain of 10,000 nested nodes (issue 13: it overflowed the stack of a recursive walk) loads,
// and the translations of all of them add up; a cycle at that depth is still found.
TEST_F(GltfFilesTest, ATreeTenThousandNodesDeepLoads) {
  constexpr int kDepth = 10000;
  GltfFiles f = quad();
  json nodes = json::array();
  for (int k = 0; k < kDepth; ++k) {
    json node = {{"translation", {0.001, 0, 0}}};
    if (k + 1 < kDepth)
      node["children"] = {k + 1};
    else
      node["mesh"] = 0;
    nodes.push_back(node);
  }
  f.doc["nodes"] = nodes;
  const GltfModel model = load(f);
  ASSERT_EQ(model.primitives.size(), 1u);
  EXPECT_NEAR((model.primitives[0].transform * glm::vec4(0, 0, 0, 1)).x, 10.0f, 1e-3f);
  f.doc["nodes"][kDepth - 1]["children"] = {0};
  EXPECT_EQ(errorOf([&] { load(f); }).find("node 0 is its own ancestor"), write(f).size() + 2);
}

// The default scene ("scene"), else scene 0, else every root node (a node nobody's child).
TEST_F(GltfFilesTest, DrawsTheDefaultSceneElseSceneZeroElseTheRoots) {
  GltfFiles f = quad();
  f.doc["nodes"] = json::array({{{"mesh", 0}, {"translation", {1, 0, 0}}},
                                {{"mesh", 0}, {"translation", {2, 0, 0}}, {"children", {0}}}});
  f.doc["scenes"] = json::array({{{"nodes", {0}}}, {{"nodes", {1}}}});
  const auto translations = [&](const GltfModel& model) {
    std::vector<float> out;
    for (const GltfPrimitive& p : model.primitives) out.push_back(p.transform[3].x);
    return out;
  };
  f.doc["scene"] = 1;
  EXPECT_EQ(translations(load(f)), (std::vector<float>{2, 3}));
  f.doc.erase("scene");
  EXPECT_EQ(translations(load(f)), (std::vector<float>{1}));
  f.doc.erase("scenes");
  EXPECT_EQ(translations(load(f)), (std::vector<float>{2, 3}));
}

// Texture paths are absolute, beside the .gltf, percent-decoded; the factors of every texture
// slot are read.
TEST_F(GltfFilesTest, ResolvesTexturePathsBesideTheFile) {
  GltfFiles f = quad();
  f.images = {"albedo map.png", "mr.png", "normal.png", "ao.png", "emissive.png"};
  f.doc["images"] = json::array({{{"uri", "albedo%20map.png"}},
                                 {{"uri", "mr.png"}},
                                 {{"uri", "normal.png"}},
                                 {{"uri", "./ao.png"}},
                                 {{"uri", "emissive.png"}}});
  f.doc["textures"] = json::array(
      {{{"source", 0}}, {{"source", 1}}, {{"source", 2}}, {{"source", 3}}, {{"source", 4}}});
  json& m = f.doc["materials"][0];
  m["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  m["pbrMetallicRoughness"]["metallicRoughnessTexture"] = {{"index", 1}};
  m["normalTexture"] = {{"index", 2}, {"scale", 0.5}};
  m["occlusionTexture"] = {{"index", 3}, {"strength", 0.25}};
  m["emissiveTexture"] = {{"index", 4}};
  m["emissiveFactor"] = {1, 0.5, 0};
  m["alphaMode"] = "MASK";
  m["alphaCutoff"] = 0.3;
  const GltfMaterial g = load(f).materials.at(0);
  EXPECT_EQ(g.base_color_texture, path("albedo map.png"));
  EXPECT_EQ(g.metallic_roughness_texture, path("mr.png"));
  EXPECT_EQ(g.normal_texture, path("normal.png"));
  EXPECT_EQ(g.occlusion_texture, path("ao.png"));
  EXPECT_EQ(g.emissive_texture, path("emissive.png"));
  EXPECT_TRUE(fs::path(g.base_color_texture).is_absolute());
  EXPECT_EQ(g.normal_scale, 0.5f);
  EXPECT_EQ(g.occlusion_strength, 0.25f);
  EXPECT_EQ(g.emissive_factor, glm::vec3(1, 0.5, 0));
  EXPECT_EQ(g.alpha_mode, "MASK");
  EXPECT_EQ(g.alpha_cutoff, 0.3f);
}

// A .glb (binary container, the buffer in its BIN chunk) loads like the .gltf.
TEST_F(GltfFilesTest, LoadsABinaryGlb) {
  const GltfFiles f = quad();
  writeBytes(path("quad.glb"), glb(f.doc, f.bin));
  const GltfModel model = loadGltf(path("quad.glb"));
  ASSERT_EQ(model.primitives.size(), 1u);
  expectQuad(model.primitives[0].mesh);
}

// A broken file and the error it gives, after "PATH/quad.gltf: ".
struct Broken {
  const char* name;
  std::function<void(GltfFiles&)> breakIt;
  std::string error;
};

void addTexture(GltfFiles& f, json image) {
  f.doc["images"] = json::array({std::move(image)});
  f.doc["textures"] = json::array({{{"source", 0}}});
  f.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
}

const Broken kBroken[] = {
    {"MissingBuffer", [](GltfFiles& f) { f.write_bin = false; },
     "buffer 0 (quad.bin): no such file"},
    {"ShortBuffer", [](GltfFiles& f) { f.bin.resize(100); },
     "buffer 0 (quad.bin): the file has 100 bytes, byteLength is 140"},
    {"AccessorBeyondItsView", [](GltfFiles& f) { f.doc["accessors"][1]["count"] = 8; },
     "accessor 1 (NORMAL of mesh 0 primitive 0) reads bytes 0..96 of buffer view 1, which has 48"},
    {"ViewBeyondItsBuffer", [](GltfFiles& f) { f.doc["bufferViews"][3]["byteLength"] = 40; },
     "buffer view 3 reads bytes 128..168 of buffer 0, which has 140"},
    {"StrideBelowTheElement", [](GltfFiles& f) { f.doc["bufferViews"][0]["byteStride"] = 8; },
     "accessor 0 (POSITION of mesh 0 primitive 0): elements of 12 bytes, but buffer view 0 has a "
     "byteStride of 8"},
    {"PositionNotFloat",
     [](GltfFiles& f) { f.doc["accessors"][0]["componentType"] = kUnsignedByte; },
     "accessor 0 (POSITION of mesh 0 primitive 0): component type UNSIGNED_BYTE, glTF requires "
     "FLOAT"},
    {"NormalNotVec3", [](GltfFiles& f) { f.doc["accessors"][1]["type"] = "VEC2"; },
     "accessor 1 (NORMAL of mesh 0 primitive 0): type VEC2, glTF requires VEC3"},
    {"UvShort",
     [](GltfFiles& f) {
       f.doc["accessors"][2]["componentType"] = 5122;
       f.doc["accessors"][2]["normalized"] = true;
     },
     "accessor 2 (TEXCOORD_0 of mesh 0 primitive 0): component type normalized SHORT, glTF "
     "requires FLOAT, normalized UNSIGNED_BYTE or normalized UNSIGNED_SHORT"},
    {"UvIntegersNotNormalized",
     [](GltfFiles& f) { f.doc["accessors"][2]["componentType"] = kUnsignedShort; },
     "accessor 2 (TEXCOORD_0 of mesh 0 primitive 0): component type UNSIGNED_SHORT, glTF "
     "requires FLOAT, normalized UNSIGNED_BYTE or normalized UNSIGNED_SHORT"},
    {"FloatIndices", [](GltfFiles& f) { f.doc["accessors"][3]["componentType"] = kFloat; },
     "accessor 3 (indices of mesh 0 primitive 0): component type FLOAT, glTF requires "
     "UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT"},
    {"Lines", [](GltfFiles& f) { primitive(f)["mode"] = 1; },
     "mesh 0 primitive 0: mode LINES, only TRIANGLES are drawn"},
    {"NoPosition", [](GltfFiles& f) { primitive(f)["attributes"].erase("POSITION"); },
     "mesh 0 primitive 0: no POSITION"},
    {"IndexOutOfRange", [](GltfFiles& f) { f.bin[128 + 2 * 5] = 9; },
     "mesh 0 primitive 0: index 9 (number 5) is out of range: POSITION has 4 vertices"},
    {"CountsDiffer", [](GltfFiles& f) { f.doc["accessors"][2]["count"] = 3; },
     "accessor 2 (TEXCOORD_0 of mesh 0 primitive 0): count 3, but POSITION has 4"},
    {"PartTriangle", [](GltfFiles& f) { f.doc["accessors"][3]["count"] = 5; },
     "mesh 0 primitive 0: 5 indices, not a whole number of triangles"},
    {"SparseAccessor",
     [](GltfFiles& f) {
       f.doc["accessors"][0]["sparse"] = {
           {"count", 1},
           {"indices", {{"bufferView", 3}, {"componentType", kUnsignedShort}}},
           {"values", {{"bufferView", 0}}}};
     },
     "accessor 0 (POSITION of mesh 0 primitive 0): sparse accessors are not supported"},
    {"MissingAccessor", [](GltfFiles& f) { primitive(f)["attributes"]["NORMAL"] = 7; },
     "accessor 7 (NORMAL of mesh 0 primitive 0) does not exist (the file has 4)"},
    {"MissingMaterial", [](GltfFiles& f) { primitive(f)["material"] = 3; },
     "mesh 0 primitive 0: material 3 does not exist (the file has 1)"},
    {"MissingImageFile",
     [](GltfFiles& f) {
       addTexture(f, {{"uri", "albedo.png"}});
     },
     "material 0 (baseColorTexture): image 0 (albedo.png): no such file"},
    {"MissingTexture",
     [](GltfFiles& f) {
       f.doc["materials"][0]["normalTexture"] = {{"index", 2}};
     },
     "material 0 (normalTexture): texture 2 does not exist (the file has 0)"},
    {"EmbeddedImage",
     [](GltfFiles& f) {
       addTexture(f, {{"bufferView", 0}, {"mimeType", "image/png"}});
     },
     "material 0 (baseColorTexture): image 0 is embedded in the glTF; only image files beside it "
     "are supported"},
    {"EmbeddedImageBeyondItsBuffer",
     [](GltfFiles& f) {
       f.doc["bufferViews"].push_back(view(100, 100));
       addTexture(f, {{"bufferView", 4}, {"mimeType", "image/png"}});
     },
     "image 0: buffer view 4 reads bytes 100..200 of buffer 0, which has 140"},
    {"BadAlphaMode", [](GltfFiles& f) { f.doc["materials"][0]["alphaMode"] = "CLIP"; },
     "material 0: alphaMode CLIP, glTF allows OPAQUE, MASK or BLEND"},
    {"RequiredExtension",
     [](GltfFiles& f) {
       f.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
       f.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
     },
     "requires extension KHR_draco_mesh_compression, which is not supported"},
    {"NodeCycle",
     [](GltfFiles& f) {
       f.doc["nodes"] = json::array({{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}});
     },
     "node 0 is its own ancestor (the node hierarchy has a cycle)"},
    // A node listing the next one twice, n deep, drew it 2^n times (hung on a 1.5 kB file).
    {"NodeWithTwoParents",
     [](GltfFiles& f) {
       f.doc["nodes"] = json::array({{{"children", {1, 1}}}, {{"mesh", 0}}});
     },
     "node 1 is referred to twice (by node 0 and by node 0): glTF requires each node to have one "
     "parent at most"},
    {"MissingChild", [](GltfFiles& f) { f.doc["nodes"][0]["children"] = {5}; },
     "node 0: node 5 does not exist (the file has 1)"},
    {"MissingMesh", [](GltfFiles& f) { f.doc["nodes"][0]["mesh"] = 2; },
     "node 0: mesh 2 does not exist (the file has 1)"},
    {"MissingScene", [](GltfFiles& f) { f.doc["scene"] = 4; },
     "scene 4 does not exist (the file has 1)"},
    {"ShortMatrix",
     [](GltfFiles& f) {
       f.doc["nodes"][0]["matrix"] = {1, 0, 0};
     },
     "node 0: matrix has 3 numbers, glTF requires 16"},
    {"NothingToDraw", [](GltfFiles& f) { f.doc["nodes"][0].erase("mesh"); },
     "the scene draws no triangles"},
};

class GltfErrors : public GltfFilesTest, public ::testing::WithParamInterface<Broken> {};

// Each broken file gives one error that names the file and the problem.
TEST_P(GltfErrors, NameTheFileAndTheProblem) {
  GltfFiles f = quad();
  GetParam().breakIt(f);
  const std::string file = write(f);
  EXPECT_EQ(errorOf([&] { loadGltf(file); }), file + ": " + GetParam().error);
}

std::string brokenName(const ::testing::TestParamInfo<Broken>& p) { return p.param.name; }

INSTANTIATE_TEST_SUITE_P(Broken, GltfErrors, ::testing::ValuesIn(kBroken), brokenName);

// What tinygltf or the JSON parser finds is reported after the file's name too: a file that does
// not exist, JSON that does not parse (with its line and column), glTF without "asset".
TEST_F(GltfFilesTest, ReadAndParseErrorsNameTheFile) {
  EXPECT_EQ(errorOf([&] { loadGltf(path("none.gltf")); }),
            path("none.gltf") + ": cannot read: No such file or directory");
  writeBytes(path("bad.gltf"), "{\n  \"asset\": {\"version\": \"2.0\"},,\n}");
  EXPECT_EQ(errorOf([&] { loadGltf(path("bad.gltf")); }).rfind(path("bad.gltf") + ":2:", 0), 0u);
  GltfFiles f = quad();
  f.doc.erase("asset");
  const std::string file = write(f);
  EXPECT_EQ(errorOf([&] { loadGltf(file); }).rfind(file + ": \"asset\" object not found", 0), 0u);
}

// --- Shared assets -------------------------------------------------------------------------

void expectUnitNormals(const MeshData& m) {
  for (const Vertex& v : m.vertices) ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f);
}

// DamagedHelmet: one primitive of 46356 indices (15452 triangles) over 14556 vertices, its node
// rotated 90 degrees about x (+y to +z), five textures beside the file.
TEST(GltfAssets, DamagedHelmet) {
  PBRCHECK_REQUIRE_ASSET(file, "models/DamagedHelmet/glTF/DamagedHelmet.gltf");
  const GltfModel model = loadGltf(file);
  ASSERT_EQ(model.primitives.size(), 1u);
  const GltfPrimitive& p = model.primitives[0];
  EXPECT_EQ(p.mesh.indices.size(), 46356u);
  EXPECT_EQ(model.triangles(), 15452u);
  EXPECT_EQ(p.mesh.vertices.size(), 14556u);
  EXPECT_FALSE(p.mesh.has_tangents);
  expectUnitNormals(p.mesh);
  EXPECT_NEAR(glm::distance(p.transform * glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0)), 0.0f,
              1e-6f);
  ASSERT_EQ(model.materials.size(), 1u);
  const GltfMaterial& m = model.materials[0];
  const fs::path dir = fs::absolute(file).parent_path().lexically_normal();
  EXPECT_EQ(m.base_color_texture, (dir / "Default_albedo.jpg").string());
  EXPECT_EQ(m.metallic_roughness_texture, (dir / "Default_metalRoughness.jpg").string());
  EXPECT_EQ(m.normal_texture, (dir / "Default_normal.jpg").string());
  EXPECT_EQ(m.occlusion_texture, (dir / "Default_AO.jpg").string());
  EXPECT_EQ(m.emissive_texture, (dir / "Default_emissive.jpg").string());
  EXPECT_EQ(m.emissive_factor, glm::vec3(1.0f));
}

// Lantern: three primitives (2616 + 3744 + 9822 indices, 5394 triangles) with tangents, under a
// parent rotated 180 degrees about y: the body's translation (-3.82, 13.02, 0) ends at
// (3.82, 13.02, 0).
TEST(GltfAssets, Lantern) {
  PBRCHECK_REQUIRE_ASSET(file, "models/Lantern/glTF/Lantern.gltf");
  const GltfModel model = loadGltf(file);
  ASSERT_EQ(model.primitives.size(), 3u);
  EXPECT_EQ(model.primitives[0].mesh.indices.size(), 2616u);
  EXPECT_EQ(model.primitives[2].mesh.indices.size(), 9822u);
  EXPECT_EQ(model.triangles(), 5394u);
  for (const GltfPrimitive& p : model.primitives) {
    EXPECT_TRUE(p.mesh.has_tangents);
    EXPECT_EQ(p.material, 0);
    expectUnitNormals(p.mesh);
  }
  const glm::vec4 origin = model.primitives[0].transform * glm::vec4(0, 0, 0, 1);
  EXPECT_NEAR(glm::distance(origin, glm::vec4(3.82315421f, 13.01603f, 0.0f, 1.0f)), 0.0f, 1e-5f);
  ASSERT_EQ(model.materials.size(), 1u);
  EXPECT_EQ(model.materials[0].name, "LanternPost_Mat");
  EXPECT_EQ(fs::path(model.materials[0].metallic_roughness_texture).filename(),
            "Lantern_roughnessMetallic.png");
  EXPECT_TRUE(model.materials[0].occlusion_texture.empty());
}

}  // namespace
}  // namespace pbrcheck::scene
