#include "render/renderer.h"

#include <epoxy/gl.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "gpu/buffer.h"
#include "gpu/gl_faults.h"
#include "gpu/program.h"
#include "gpu/shader_library.h"
#include "gpu/watchdog.h"
#include "ibl/environments.h"
#include "io/error.h"
#include "scene/mesh.h"
#include "scene/textures.h"

namespace pbrcheck::render {
namespace {

using scene::MapKind;

// Unit 4 is the environment's: PBR_ENV_BINDING of ibl/cubemap.glsl, bound by ibl::Baker.
constexpr GLuint kHeightUnit = 7;                      // frame.vert
constexpr GLuint kMapUnits[] = {0, 1, 2, 3, 5, 6, 8};  // frame.frag, albedo .. opacity
constexpr GLuint kRecordBinding = 2, kSkyRecordBinding = 3;

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei count = 0;
  GpuMesh() = default;
  explicit GpuMesh(const scene::MeshData& m) {
    glCreateVertexArrays(1, &vao);
    glCreateBuffers(1, &vbo);
    glCreateBuffers(1, &ibo);
    glNamedBufferStorage(vbo, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(scene::Vertex)),
                         m.vertices.data(), 0);
    glNamedBufferStorage(ibo, static_cast<GLsizeiptr>(m.indices.size() * sizeof(uint32_t)),
                         m.indices.data(), 0);
    glVertexArrayVertexBuffer(vao, 0, vbo, 0, sizeof(scene::Vertex));
    glVertexArrayElementBuffer(vao, ibo);
    const GLuint offsets[] = {offsetof(scene::Vertex, position), offsetof(scene::Vertex, normal),
                              offsetof(scene::Vertex, uv), offsetof(scene::Vertex, tangent)};
    const GLint sizes[] = {3, 3, 2, 4};
    for (GLuint a = 0; a < 4; ++a) {
      glEnableVertexArrayAttrib(vao, a);
      glVertexArrayAttribFormat(vao, a, sizes[a], GL_FLOAT, GL_FALSE, offsets[a]);
      glVertexArrayAttribBinding(vao, a, 0);
    }
    count = static_cast<GLsizei>(m.indices.size());
  }
  ~GpuMesh() {
    if (vao) glDeleteVertexArrays(1, &vao);
    if (vbo) glDeleteBuffers(1, &vbo);
    if (ibo) glDeleteBuffers(1, &ibo);
  }
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
};

struct GpuTexture {
  GLuint id = 0;
  // Wrapping: repeat in u and v (glTF's default sampler, tiling texture sets), except that the
  // procedural maps of the UV sphere clamp v at the poles.
  // `name` (the map's file, or the procedural map) names the texture in errors.
  GpuTexture(const Image& img, bool exact, bool clamp_v, const std::string& name) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    const std::string size = std::to_string(img.width) + " x " + std::to_string(img.height);
    if (img.width > max_size || img.height > max_size)
      throw InputError(name + ": a map of " + size +
                       " is larger than this GPU's largest texture (" + std::to_string(max_size) +
                       " x " + std::to_string(max_size) + ")");
    // Maps in half float with mipmaps; the height map in 32-bit float, one level (the vertex
    // shader reads level 0).
    const GLenum internal = exact ? GL_R32F : (img.channels == 1 ? GL_R16F : GL_RGBA16F);
    const GLenum format = img.channels == 1 ? GL_RED : (img.channels == 3 ? GL_RGB : GL_RGBA);
    const int levels =
        exact ? 1 : 1 + static_cast<int>(std::floor(std::log2(std::max(img.width, img.height))));
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    glTextureStorage2D(id, levels, internal, img.width, img.height);
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
      glDeleteTextures(1, &id);
      if (e == GL_OUT_OF_MEMORY)
        throw InputError(name + ": out of GPU memory for a texture of " + size);
      throw gpu::GlFault("GL fault in glTextureStorage2D (" + name + ", " + size +
                         "): " + gpu::glErrorName(e));
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(id, 0, 0, 0, img.width, img.height, format, GL_FLOAT, img.pixels.data());
    if (!exact) glGenerateTextureMipmap(id);
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, exact ? GL_LINEAR : GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, clamp_v ? GL_CLAMP_TO_EDGE : GL_REPEAT);
  }
  ~GpuTexture() {
    if (id) glDeleteTextures(1, &id);
  }
  GpuTexture(const GpuTexture&) = delete;
  GpuTexture& operator=(const GpuTexture&) = delete;
};

// What a glTF primitive brings to its entity's factors and transform (a sphere: nothing): kept,
// so that a change of the entity's factors or transform is applied without loading the model.
struct Primitive {
  bool gltf = false;          // a glTF primitive (else the entity's own sphere)
  glm::mat4 transform{1.0f};  // glTF: the node's, under the entity's
  bool material = false;      // glTF: it has a material (else the default one)
  glm::vec4 base_color{1.0f};
  float roughness = 1.0f, metallic = 1.0f, normal_scale = 1.0f;
  glm::vec3 emissive{0.0f};
  bool emissive_texture = false, blend = false;
};

Primitive primitiveOf(const scene::GltfPrimitive* primitive, const scene::GltfMaterial* g) {
  Primitive p;
  if (!primitive) return p;
  p.gltf = true;
  p.transform = primitive->transform;
  if (!g) return p;
  p.material = true;
  p.base_color = g->base_color_factor;
  p.roughness = g->roughness_factor;
  p.metallic = g->metallic_factor;
  p.normal_scale = g->normal_scale;
  p.emissive = g->emissive_factor;
  p.emissive_texture = !g->emissive_texture.empty();
  p.blend = g->alpha_mode == "BLEND";
  return p;
}

struct Draw {
  DrawInfo info;
  DrawInfo original;  // from the scene, before setMaterialOverride
  size_t entity = 0;  // its entity's index in the scene
  Primitive primitive;
  const GpuMesh* mesh = nullptr;
  const GpuTexture* maps[7] = {};  // albedo .. opacity
  const GpuTexture* height = nullptr;
  float displacement_scale = 0.0f;
  glm::vec3 center{0.0f};  // world-space centre, for sorting transparent draws
};

// The draw's transform and material factors from its entity (the maps it has are loaded already):
// what the constructor sets and Renderer::update sets again.
void applyEntity(Draw& d, const scene::Entity& e) {
  const scene::Material& m = e.material;
  const Primitive& g = d.primitive;
  DrawInfo& i = d.original;
  const glm::mat4 entity_model = e.transform.matrix();
  i.model = g.gltf ? entity_model * g.transform : entity_model;
  i.color = m.color * glm::vec3(g.base_color);
  i.roughness = m.roughness * g.roughness;
  i.metalness = m.metalness * g.metallic;
  // The model's emissive factor scales its emissive texture: with the scene's emissive map off,
  // the model's glow goes too (a colour the scene sets stays).
  glm::vec3 emissive = m.emissive;
  if (g.material && m.emissive == glm::vec3(0.0f) &&
      (!g.emissive_texture || m.map(MapKind::kEmissive).enabled))
    emissive = g.emissive;
  i.emissive = emissive * m.emissive_strength;
  i.opacity = m.opacity * g.base_color.a;
  i.normal_scale = m.normal_scale * g.normal_scale;
  d.displacement_scale = d.height ? m.displacement_scale : 0.0f;
  i.displaced = d.height && m.displacement_scale > 0.0f;
  i.transparent =
      (i.maps & (1 << static_cast<int>(MapKind::kOpacity))) || i.opacity < 1.0f || g.blend;
  d.center = glm::vec3(i.model * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
}

// The draw as drawn: its entity's values under the benchmark's override (setMaterialOverride).
DrawInfo overridden(const DrawInfo& original, std::optional<float> roughness,
                    std::optional<int> maps) {
  constexpr int kDisplacementBit = 1 << static_cast<int>(MapKind::kDisplacement);
  constexpr int kOpacityBit = 1 << static_cast<int>(MapKind::kOpacity);
  DrawInfo i = original;
  if (roughness) i.roughness = *roughness;
  if (maps) {
    i.maps = original.maps & *maps;
    i.displaced = original.displaced && (*maps & kDisplacementBit);
  }
  // Still transparent unless the opacity map, its only reason, was switched off.
  i.transparent =
      original.transparent &&
      ((i.maps & kOpacityBit) || !(original.maps & kOpacityBit) || original.opacity < 1.0f);
  return i;
}

struct Target {
  int width = 0, height = 0;
  GLuint fbo = 0, color = 0, depth = 0, post_fbo = 0, display = 0;
  void create(int w, int h) {
    release();
    width = w;
    height = h;
    glCreateTextures(GL_TEXTURE_2D, 1, &color);
    glTextureStorage2D(color, 1, GL_RGBA32F, w, h);
    glCreateTextures(GL_TEXTURE_2D, 1, &depth);
    glTextureStorage2D(depth, 1, GL_DEPTH_COMPONENT32F, w, h);
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, color, 0);
    glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, depth, 0);
    glCreateTextures(GL_TEXTURE_2D, 1, &display);
    glTextureStorage2D(display, 1, GL_RGBA32F, w, h);
    glCreateFramebuffers(1, &post_fbo);
    glNamedFramebufferTexture(post_fbo, GL_COLOR_ATTACHMENT0, display, 0);
    if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE ||
        glCheckNamedFramebufferStatus(post_fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw InputError("render: a " + std::to_string(w) + " x " + std::to_string(h) +
                       " float framebuffer is not supported by this GPU");
  }
  void release() {
    if (fbo) glDeleteFramebuffers(1, &fbo);
    if (post_fbo) glDeleteFramebuffers(1, &post_fbo);
    for (GLuint t : {color, depth, display})
      if (t) glDeleteTextures(1, &t);
    fbo = post_fbo = color = depth = display = 0;
  }
  ~Target() { release(); }
};

void setInt(GLuint p, const char* n, int v) {
  glProgramUniform1i(p, glGetUniformLocation(p, n), v);
}
void setFloat(GLuint p, const char* n, float v) {
  glProgramUniform1f(p, glGetUniformLocation(p, n), v);
}
void setVec2(GLuint p, const char* n, glm::vec2 v) {
  glProgramUniform2fv(p, glGetUniformLocation(p, n), 1, glm::value_ptr(v));
}
void setVec3(GLuint p, const char* n, glm::vec3 v) {
  glProgramUniform3fv(p, glGetUniformLocation(p, n), 1, glm::value_ptr(v));
}
void setIvec4(GLuint p, const char* n, glm::ivec4 v) {
  glProgramUniform4iv(p, glGetUniformLocation(p, n), 1, glm::value_ptr(v));
}
void setMat3(GLuint p, const char* n, const glm::mat3& m) {
  glProgramUniformMatrix3fv(p, glGetUniformLocation(p, n), 1, GL_FALSE, glm::value_ptr(m));
}
void setMat4(GLuint p, const char* n, const glm::mat4& m) {
  glProgramUniformMatrix4fv(p, glGetUniformLocation(p, n), 1, GL_FALSE, glm::value_ptr(m));
}

void setIbl(GLuint p, const ibl::BakeResult& bake) {
  const auto& L = bake.layout;
  setInt(p, "u_ibl.prefiltered.offset", static_cast<int>(L.prefiltered.offset));
  setInt(p, "u_ibl.prefiltered.size", L.prefiltered.size);
  setInt(p, "u_ibl.prefiltered.levels", L.prefiltered.levels);
  setInt(p, "u_ibl.irradiance.offset", static_cast<int>(L.irradiance.offset));
  setInt(p, "u_ibl.irradiance.size", L.irradiance.size);
  setInt(p, "u_ibl.irradiance.levels", L.irradiance.levels);
  setInt(p, "u_ibl.dfg.offset", static_cast<int>(L.dfg.offset));
  setInt(p, "u_ibl.dfg.width", L.dfg.width);
  setInt(p, "u_ibl.dfg.height", L.dfg.height);
  setInt(p, "u_ibl.lodMapping", static_cast<int>(bake.params.lod_mapping));
  setInt(p, "u_ibl.dfgForm", static_cast<int>(bake.params.dfg_form));
  setInt(p, "u_ibl.energyCompensation", 0);
}

// Reads back an RGBA float texture with row 0 at the top.
Image readTexture(GLuint tex, int w, int h, int channels_out) {
  std::vector<float> rgba(static_cast<size_t>(w) * h * 4);
  glGetTextureImage(tex, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(rgba.size() * sizeof(float)),
                    rgba.data());
  Image img;
  img.width = w;
  img.height = h;
  img.channels = channels_out;
  img.pixels.resize(static_cast<size_t>(w) * h * channels_out);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels_out; ++c)
        img.at(x, y, c) = rgba[(static_cast<size_t>(h - 1 - y) * w + x) * 4 + c];
  return img;
}

}  // namespace

struct Renderer::Impl {
  ibl::Baker baker;
  std::shared_ptr<const ibl::KeyedBake> bake;  // the environment's
  std::vector<std::unique_ptr<GpuMesh>> meshes;
  std::map<std::string, std::unique_ptr<GpuTexture>> textures;
  std::vector<Draw> draws;
  std::vector<DrawInfo> infos;
  GpuMesh* light_mesh = nullptr;
  bool skybox = false;
  std::optional<float> roughness_override;  // setMaterialOverride's
  std::optional<int> maps_override;
  gpu::Program frame, frame_record, depth_only, skybox_program, skybox_record, post, unlit;
  GLuint empty_vao = 0;
  Target target;

  explicit Impl(const RendererOptions& o)
      : baker(o.bake, o.bake_with_overrides ? o.overrides : gpu::IncludeOptions{}) {
    for (const auto& [name, file] : o.overrides.overrides)
      shaders += (shaders.empty() ? "" : ", ") + file.display_name + " (for " + name + ")";
    if (shaders.empty()) shaders = "render/shaders/frame.frag";
  }
  std::string shaders;  // what the watchdog names: the stand-ins, else the frame shader
  ~Impl() {
    if (empty_vao) glDeleteVertexArrays(1, &empty_vao);
  }

  const GpuTexture* texture(const std::string& key, const std::function<Image()>& make, bool exact,
                            bool clamp_v) {
    auto it = textures.find(key);
    if (it == textures.end())
      it = textures.emplace(key, std::make_unique<GpuTexture>(make(), exact, clamp_v, key)).first;
    return it->second.get();
  }

  // Every draw as drawn from its entity's values and the override.
  void applyOverride() {
    for (size_t k = 0; k < draws.size(); ++k) {
      draws[k].info = overridden(draws[k].original, roughness_override, maps_override);
      infos[k] = draws[k].info;
    }
  }
};

Renderer::Renderer(const scene::Scene& s, const RendererOptions& o)
    : scene_(s), impl_(std::make_unique<Impl>(o)) {
  Impl& I = *impl_;
  // Shaders first: a file that does not compile should not wait for the bake.
  auto program = [&](const char* vs, const char* fs, bool record) {
    gpu::IncludeOptions options = o.overrides;
    if (record) options.defines.push_back("PBRCHECK_RECORD 1");
    return gpu::Program::graphics(gpu::loadProjectShader(vs, options),
                                  gpu::loadProjectShader(fs, options));
  };
  I.frame = program("render/shaders/frame.vert", "render/shaders/frame.frag", false);
  I.frame_record = program("render/shaders/frame.vert", "render/shaders/frame.frag", true);
  I.depth_only = program("render/shaders/frame.vert", "render/shaders/unlit.frag", false);
  I.unlit = program("render/shaders/frame.vert", "render/shaders/unlit.frag", false);
  I.skybox_program = program("render/shaders/fullscreen.vert", "render/shaders/skybox.frag", false);
  I.skybox_record = program("render/shaders/fullscreen.vert", "render/shaders/skybox.frag", true);
  I.post = program("render/shaders/fullscreen.vert", "render/shaders/post.frag", false);
  glCreateVertexArrays(1, &I.empty_vao);

  // The input files next, the environment first: a bad file should not wait for the bake either.
  const Image environment = ibl::loadEnvironment(s.environment.source);
  for (size_t entity = 0; entity < s.entities.size(); ++entity) {
    const scene::Entity& e = s.entities[entity];
    if (!e.enabled) continue;
    if (e.mesh.kind == scene::MeshKind::kSkybox) {
      I.skybox = true;
      continue;
    }
    const auto& m = e.material;
    auto addDraw = [&](const scene::MeshData& data, const scene::GltfPrimitive* primitive,
                       const scene::GltfMaterial* g) {
      I.meshes.push_back(std::make_unique<GpuMesh>(data));
      Draw d;
      d.mesh = I.meshes.back().get();
      d.entity = entity;
      d.primitive = primitiveOf(primitive, g);
      d.original.entity = e.name;
      d.original.triangles = data.indices.size() / 3;
      for (int k = 0; k < scene::kMapKinds; ++k) {
        const auto kind = static_cast<MapKind>(k);
        const scene::MapSlot& slot = m.map(kind);
        if (!slot.enabled) continue;
        // The map's image: the scene's file, else the model's own texture, else (a sphere) the
        // procedural map; a map with none of these stays off.
        std::string file = slot.file;
        int channel = slot.channel;
        if (file.empty() && g) {
          switch (kind) {
            case MapKind::kAlbedo:
              file = g->base_color_texture;
              break;
            case MapKind::kNormal:
              file = g->normal_texture;
              break;
            case MapKind::kRoughness:
              file = g->metallic_roughness_texture, channel = 1;
              break;
            case MapKind::kMetalness:
              file = g->metallic_roughness_texture, channel = 2;
              break;
            case MapKind::kAo:
              file = g->occlusion_texture, channel = 0;
              break;
            case MapKind::kEmissive:
              file = g->emissive_texture;
              break;
            default:
              break;
          }
          if (file.empty()) continue;
        }
        const bool exact = kind == MapKind::kDisplacement;
        const std::string key = (file.empty() ? "procedural" : file) + "#" + scene::mapName(kind) +
                                "#" + std::to_string(channel);
        const GpuTexture* tex = I.texture(
            key,
            [&] {
              return file.empty() ? scene::proceduralMap(kind)
                                  : scene::loadMapImage(file, kind, channel);
            },
            exact, file.empty());
        if (kind == MapKind::kDisplacement) {
          d.height = tex;
        } else {
          d.maps[k] = tex;
          d.original.maps |= 1 << k;
        }
      }
      applyEntity(d, e);
      d.info = d.original;
      I.draws.push_back(d);
      I.infos.push_back(d.info);
    };
    if (e.mesh.kind == scene::MeshKind::kUvSphere) {
      addDraw(scene::uvSphere(e.mesh.segments), nullptr, nullptr);
    } else {
      const scene::GltfModel model = scene::loadGltf(e.mesh.file);
      for (const auto& p : model.primitives)
        addDraw(p.mesh, &p,
                p.material >= 0 ? &model.materials[static_cast<size_t>(p.material)] : nullptr);
    }
  }
  if (o.reuse_bake && ibl::isBakeOf(*o.reuse_bake, I.baker.key(), environment)) {
    I.baker.adopt(o.reuse_bake->result);
    I.bake = o.reuse_bake;
  } else {
    I.bake = std::make_shared<const ibl::KeyedBake>(
        ibl::KeyedBake{I.baker.key(), I.baker.bake(environment)});
  }
  if (s.light.show_mesh) {
    I.meshes.push_back(std::make_unique<GpuMesh>(scene::uvSphere(16)));
    I.light_mesh = I.meshes.back().get();
  }
  glUseProgram(0);
}

Renderer::~Renderer() = default;

const std::vector<DrawInfo>& Renderer::draws() const { return impl_->infos; }

void Renderer::setFrameSize(int width, int height) {
  scene_.width = width;
  scene_.height = height;
}

void Renderer::setMaterialOverride(std::optional<float> roughness, std::optional<int> maps) {
  impl_->roughness_override = roughness;
  impl_->maps_override = maps;
  impl_->applyOverride();
}
const ibl::BakeResult& Renderer::environment() const { return impl_->bake->result; }
std::shared_ptr<const ibl::KeyedBake> Renderer::keyedBake() const { return impl_->bake; }

namespace {

// The part of a scene that only a new Renderer can show: the environment's file (the bake), every
// entity's name, enabled flag and mesh, every map's switch, file and channel, the light's mesh.
nlohmann::json structuralJson(const scene::Scene& s) {
  nlohmann::json j = scene::toJson(s);
  for (const char* key : {"width", "height", "camera", "post"}) j.erase(key);
  j["environment"].erase("intensity");
  j["light"] = {{"show_mesh", s.light.show_mesh}};
  for (auto& e : j["entities"]) {
    e.erase("transform");
    nlohmann::json maps = std::move(e["material"]["maps"]);
    e["material"] = {{"maps", std::move(maps)}};
  }
  return j;
}

}  // namespace

bool needsRebuild(const scene::Scene& drawn, const scene::Scene& next) {
  return structuralJson(drawn) != structuralJson(next);
}

bool Renderer::update(const scene::Scene& s) {
  if (needsRebuild(scene_, s)) return false;
  Impl& I = *impl_;
  for (Draw& d : I.draws) applyEntity(d, s.entities[d.entity]);
  I.applyOverride();
  scene_ = s;
  return true;
}

unsigned Renderer::displayTexture() const { return impl_->target.display; }

size_t Renderer::triangles() const {
  size_t n = 0;
  for (const auto& d : impl_->infos) n += d.triangles;
  return n;
}

glm::mat4 Renderer::viewProjection() const {
  const auto& c = scene_.camera;
  const float aspect = static_cast<float>(scene_.width) / static_cast<float>(scene_.height);
  const glm::mat4 view = glm::lookAt(c.position, c.target, c.up);
  const glm::mat4 proj = c.perspective
                             ? glm::perspective(glm::radians(c.fovy_degrees), aspect, c.near, c.far)
                             : glm::ortho(-0.5f * c.height * aspect, 0.5f * c.height * aspect,
                                          -0.5f * c.height, 0.5f * c.height, c.near, c.far);
  return proj * view;
}

namespace {

// Uniforms of frame.frag / frame.vert that are the same for every draw.
void setFrameUniforms(GLuint p, const scene::Scene& s, const glm::mat4& vp,
                      const ibl::BakeResult& env) {
  setMat4(p, "u_viewProjection", vp);
  setVec3(p, "u_cameraPosition", s.camera.position);
  setInt(p, "u_orthographic", s.camera.perspective ? 0 : 1);
  setVec3(p, "u_viewDirection", glm::normalize(s.camera.target - s.camera.position));
  setInt(p, "u_lightEnabled", s.light.enabled ? 1 : 0);
  setVec3(p, "u_light.position", s.light.position);
  setVec3(p, "u_light.color", s.light.color);
  setFloat(p, "u_light.intensity", s.light.intensity);
  setFloat(p, "u_light.range", s.light.range);
  setIbl(p, env);
  setFloat(p, "u_envIntensity", s.environment.intensity);
}

void setDrawUniforms(GLuint p, const Draw& d, int index) {
  const DrawInfo& i = d.info;
  setMat4(p, "u_model", i.model);
  setMat3(p, "u_normalMatrix", glm::inverseTranspose(glm::mat3(i.model)));
  setInt(p, "u_displacement", d.height && i.displaced ? 1 : 0);
  setFloat(p, "u_displacementScale", d.displacement_scale);
  setInt(p, "u_maps", i.maps);
  setIvec4(p, "u_channels", i.channels);
  setVec3(p, "u_factors.color", i.color);
  setFloat(p, "u_factors.roughness", i.roughness);
  setFloat(p, "u_factors.metalness", i.metalness);
  setVec3(p, "u_factors.emissive", i.emissive);
  setFloat(p, "u_factors.opacity", i.opacity);
  setFloat(p, "u_factors.normal_scale", i.normal_scale);
  setInt(p, "u_drawIndex", index);
  // A mirroring transform turns the winding around: front faces stay the outside.
  glFrontFace(glm::determinant(glm::mat3(i.model)) < 0.0f ? GL_CW : GL_CCW);
  for (int k = 0; k < 7; ++k)
    if (d.maps[k]) glBindTextureUnit(kMapUnits[k], d.maps[k]->id);
  if (d.height) glBindTextureUnit(kHeightUnit, d.height->id);
}

void drawMesh(const GpuMesh& m) {
  glBindVertexArray(m.vao);
  glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
}

}  // namespace

// The passes of a frame into the target's linear image, then post into its display image.
static void drawFrame(Renderer::Impl& I, const scene::Scene& s, const glm::mat4& vp, bool record,
                      glm::ivec4 rect) {
  const auto inverse_vp = glm::inverse(vp);
  I.baker.bindEnvironment();
  glBindFramebuffer(GL_FRAMEBUFFER, I.target.fbo);
  glViewport(0, 0, s.width, s.height);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  const float black[] = {0.0f, 0.0f, 0.0f, 1.0f};
  glClearNamedFramebufferfv(I.target.fbo, GL_COLOR, 0, black);
  const float far = 1.0f;
  glClearNamedFramebufferfv(I.target.fbo, GL_DEPTH, 0, &far);

  if (I.skybox) {
    const gpu::Program& p = record ? I.skybox_record : I.skybox_program;
    setMat4(p.id(), "u_inverseViewProjection", inverse_vp);
    setIbl(p.id(), I.bake->result);
    setFloat(p.id(), "u_envIntensity", s.environment.intensity);
    setVec2(p.id(), "u_viewport", glm::vec2(s.width, s.height));
    if (record) setIvec4(p.id(), "u_recordRect", rect);
    glDisable(GL_DEPTH_TEST);
    glUseProgram(p.id());
    glBindVertexArray(I.empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  glEnable(GL_DEPTH_TEST);

  if (record) {
    // Depth of every entity first, then each pixel's front-most fragment alone is shaded.
    const GLuint z = I.depth_only.id();
    setMat4(z, "u_viewProjection", vp);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthFunc(GL_LESS);
    glUseProgram(z);
    for (const auto& d : I.draws) {
      setDrawUniforms(z, d, 0);
      drawMesh(*d.mesh);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_EQUAL);
    const GLuint p = I.frame_record.id();
    setFrameUniforms(p, s, vp, I.bake->result);
    setIvec4(p, "u_recordRect", rect);
    glUseProgram(p);
    for (size_t k = 0; k < I.draws.size(); ++k) {
      setDrawUniforms(p, I.draws[k], static_cast<int>(k));
      drawMesh(*I.draws[k].mesh);
    }
    glDepthFunc(GL_LESS);
  } else {
    const GLuint p = I.frame.id();
    setFrameUniforms(p, s, vp, I.bake->result);
    glUseProgram(p);
    glDepthFunc(GL_LESS);
    for (size_t k = 0; k < I.draws.size(); ++k)
      if (!I.draws[k].info.transparent) {
        setDrawUniforms(p, I.draws[k], static_cast<int>(k));
        drawMesh(*I.draws[k].mesh);
      }
    if (I.light_mesh) {
      const GLuint u = I.unlit.id();
      setMat4(u, "u_viewProjection", vp);
      setMat4(u, "u_model",
              glm::scale(glm::translate(glm::mat4(1.0f), s.light.position), glm::vec3(0.05f)));
      setMat3(u, "u_normalMatrix", glm::mat3(1.0f));
      setInt(u, "u_displacement", 0);
      setVec3(u, "u_color", s.light.color * 4.0f);
      glUseProgram(u);
      drawMesh(*I.light_mesh);
    }
    // Transparent entities after the opaque ones, back to front, blended over them.
    std::vector<size_t> order;
    for (size_t k = 0; k < I.draws.size(); ++k)
      if (I.draws[k].info.transparent) order.push_back(k);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return glm::distance(I.draws[a].center, s.camera.position) >
             glm::distance(I.draws[b].center, s.camera.position);
    });
    if (!order.empty()) {
      glEnable(GL_BLEND);
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
      glUseProgram(p);
      // Each one's far side first, then its near side (back faces, then front faces), so that a
      // closed surface blends over itself in order.
      glEnable(GL_CULL_FACE);
      for (size_t k : order) {
        setDrawUniforms(p, I.draws[k], static_cast<int>(k));
        for (GLenum culled : {GL_FRONT, GL_BACK}) {
          glCullFace(culled);
          drawMesh(*I.draws[k].mesh);
        }
      }
      glDisable(GL_CULL_FACE);
      glDisable(GL_BLEND);
      glDepthMask(GL_TRUE);
    }
  }

  // Post: the display image from the linear one, pixel for pixel.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
  glBindFramebuffer(GL_FRAMEBUFFER, I.target.post_fbo);
  glDisable(GL_DEPTH_TEST);
  const GLuint post = I.post.id();
  setFloat(post, "u_exposure", s.post.exposure);
  setInt(post, "u_toneMapping", static_cast<int>(s.post.tone_mapping));
  setInt(post, "u_gamma", static_cast<int>(s.post.gamma));
  glBindTextureUnit(0, I.target.color);
  glUseProgram(post);
  glBindVertexArray(I.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glUseProgram(0);
  glBindVertexArray(0);
  glFrontFace(GL_CCW);
}

double Renderer::renderTimed() {
  Impl& I = *impl_;
  const gpu::WatchdogScope watchdog(I.shaders);
  if (I.target.width != scene_.width || I.target.height != scene_.height)
    I.target.create(scene_.width, scene_.height);
  glFinish();
  const auto t0 = std::chrono::steady_clock::now();
  drawFrame(I, scene_, viewProjection(), false, {});
  glFinish();
  gpu::checkGlFaults("the frame's draws (" + I.shaders + ")");
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Frame Renderer::render() {
  Impl& I = *impl_;
  Frame f;
  f.width = scene_.width;
  f.height = scene_.height;
  f.gpu_ms = renderTimed();
  f.linear = readTexture(I.target.color, f.width, f.height, 4);
  f.display = readTexture(I.target.display, f.width, f.height, 3);
  return f;
}

Frame Renderer::renderRecorded(int64_t strip_pixels) {
  Impl& I = *impl_;
  const gpu::WatchdogScope watchdog(I.shaders);
  const int w = scene_.width, h = scene_.height;
  if (I.target.width != w || I.target.height != h) I.target.create(w, h);
  const int rows = static_cast<int>(std::clamp<int64_t>(strip_pixels / w, 1, h));
  gpu::StorageBuffer records(static_cast<size_t>(rows) * w * sizeof(PixelRecord));
  gpu::StorageBuffer sky(static_cast<size_t>(rows) * w * sizeof(SkyRecord));
  Frame f;
  f.width = w;
  f.height = h;
  f.records.resize(static_cast<size_t>(w) * h);
  f.sky.resize(static_cast<size_t>(w) * h);
  const glm::mat4 vp = viewProjection();
  const auto t0 = std::chrono::steady_clock::now();
  for (int y0 = 0; y0 < h; y0 += rows) {  // GL rows, bottom up
    const int n = std::min(rows, h - y0);
    glClearNamedBufferData(records.id(), GL_R32F, GL_RED, GL_FLOAT, nullptr);
    glClearNamedBufferData(sky.id(), GL_R32F, GL_RED, GL_FLOAT, nullptr);
    records.bindBase(kRecordBinding);
    sky.bindBase(kSkyRecordBinding);
    drawFrame(I, scene_, vp, true, {0, y0, w, n});
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<PixelRecord> r(static_cast<size_t>(n) * w);
    std::vector<SkyRecord> s(static_cast<size_t>(n) * w);
    records.readInto(r.data(), r.size() * sizeof(PixelRecord));
    sky.readInto(s.data(), s.size() * sizeof(SkyRecord));
    for (int y = 0; y < n; ++y) {
      const size_t image_row = static_cast<size_t>(h - 1 - (y0 + y));
      std::copy_n(r.begin() + static_cast<ptrdiff_t>(y) * w, w,
                  f.records.begin() + static_cast<ptrdiff_t>(image_row * w));
      std::copy_n(s.begin() + static_cast<ptrdiff_t>(y) * w, w,
                  f.sky.begin() + static_cast<ptrdiff_t>(image_row * w));
    }
  }
  glFinish();
  f.gpu_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  f.linear = readTexture(I.target.color, w, h, 4);
  f.display = readTexture(I.target.display, w, h, 3);
  std::vector<float> depth(static_cast<size_t>(w) * h);
  glGetTextureImage(I.target.depth, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                    static_cast<GLsizei>(depth.size() * sizeof(float)), depth.data());
  f.depth.resize(depth.size());
  for (int y = 0; y < h; ++y)
    std::copy_n(depth.begin() + static_cast<ptrdiff_t>(h - 1 - y) * w, w,
                f.depth.begin() + static_cast<ptrdiff_t>(y) * w);
  gpu::checkGlFaults("the recorded frame's draws and readback (" + I.shaders + ")");
  return f;
}

}  // namespace pbrcheck::render
