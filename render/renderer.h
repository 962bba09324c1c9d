// Headless frames of a scene with the production GLSL (render/shaders/, which includes brdf/ and
// ibl/): skybox, opaque entities, the light's mesh, transparent entities back to front, then
// exposure, tone mapping and gamma. A recorded frame also stores every pixel's shading inputs and
// intermediate values for the pixel check (check/frame_check.h).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gpu/shader_source.h"
#include "ibl/bake.h"
#include "io/image_io.h"
#include "reference/ibl.h"
#include "scene/scene.h"

namespace pbrcheck::render {

// What frame.frag stores per pixel (std430, every member a vec4); see its PixelRecord.
struct PixelRecord {
  glm::vec4 position, normal, uv, duvdy, dpdx, dpdy, tangent;
  glm::vec4 albedo, normal_map, emissive_map, opacity_map;
  glm::vec4 shading_normal, mat_color, mat_scalars, mat_emissive;
  glm::vec4 direct, ibl, color;
};
static_assert(sizeof(PixelRecord) == 18 * 16);

struct SkyRecord {
  glm::vec4 direction, color;
};

// One draw: a UV sphere, or one primitive of a glTF model, with its material as drawn.
struct DrawInfo {
  std::string entity;
  glm::mat4 model{1.0f};
  glm::vec3 color{1.0f};  // MaterialFactors
  float roughness = 0.5f, metalness = 0.0f;
  glm::vec3 emissive{0.0f};
  float opacity = 1.0f, normal_scale = 1.0f;
  int maps = 0;  // bit k: map kind k enabled and present
  glm::ivec4 channels{0};
  bool transparent = false;
  bool displaced = false;
  size_t triangles = 0;
};

struct RendererOptions {
  ibl::BakeParams bake;           // the environment's bake
  gpu::IncludeOptions overrides;  // stand-ins for shader files (mutants, slowed shaders)
  // Whether the bake's shaders take the stand-ins too; a mapped BRDF (check/brdf_mapping.h)
  // defines the contract the frame needs, not the helpers the DFG bake includes.
  bool bake_with_overrides = true;
  // A bake to take instead of baking where it is this renderer's bake (ibl::isBakeOf: the same
  // environment, parameters and bake kernel sources), e.g. the checked shader's for its mutants.
  std::shared_ptr<const ibl::KeyedBake> reuse_bake;
};

struct Frame {
  int width = 0, height = 0;
  Image linear;                      // RGBA float, row 0 at the top
  Image display;                     // RGB float in [0, 1] (before 8-bit quantisation)
  std::vector<PixelRecord> records;  // recorded frames: row 0 at the top
  std::vector<SkyRecord> sky;
  std::vector<float> depth;  // [0, 1], row 0 at the top
  double gpu_ms = 0.0;       // wall time of the passes, glFinish after
};

// Whether a Renderer of `drawn` can show `next` only as a new Renderer: another environment file,
// another entity (its name, enabled flag, mesh) or map (its switch, file or channel), the light's
// mesh shown or hidden. Everything else (factors, transforms, the view) goes through update().
bool needsRebuild(const scene::Scene& drawn, const scene::Scene& next);

class Renderer {
 public:
  // Loads meshes and map images, uploads them, bakes the environment. InputError for a bad file;
  // ShaderError for a shader that does not compile.
  Renderer(const scene::Scene& scene, const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Frame render();
  // The check frame: every entity opaque (no blending), the light's mesh left out, each pixel's
  // front-most fragment recorded; width x height pixels in strips of at most `strip_pixels`.
  Frame renderRecorded(int64_t strip_pixels = int64_t{1} << 18);
  // Draws the frame without reading it back: wall time after glFinish, in ms.
  double renderTimed();

  // Changes that need no reload (the benchmark's matrix): the frame size; every draw's roughness
  // factor; the maps drawn, as bits of scene::MapKind over what each draw has; the camera. The
  // override stays over the scene's values until it is set again (std::nullopt: none).
  void setFrameSize(int width, int height);
  void setMaterialOverride(std::optional<float> roughness, std::optional<int> maps);
  // The viewer's changes in place: when `s` differs from scene() only where needsRebuild allows,
  // scene() becomes `s` (the frame size, the camera, the light, the post-processing, the
  // environment's intensity, every entity's transform and material factors: uniforms, nothing
  // uploaded, transparency decided again from the opacity) and true is returned; otherwise
  // nothing changes and false says that `s` needs a new Renderer.
  bool update(const scene::Scene& s);
  // The display image of the last frame (RGBA32F, GL orientation: row 0 at the bottom), for a
  // window to show; 0 before the first frame.
  unsigned displayTexture() const;

  const scene::Scene& scene() const { return scene_; }
  const std::vector<DrawInfo>& draws() const;
  const ibl::BakeResult& environment() const;
  std::shared_ptr<const ibl::KeyedBake> keyedBake() const;  // for RendererOptions::reuse_bake
  glm::mat4 viewProjection() const;
  size_t triangles() const;

  struct Impl;

 private:
  scene::Scene scene_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pbrcheck::render
