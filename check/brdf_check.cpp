#include "check/brdf_check.h"

#include <tbb/parallel_for.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>
#include <regex>
#include <sstream>

#include "check/sweep.h"
#include "gpu/gl_faults.h"
#include "gpu/shader_library.h"
#include "gpu/watchdog.h"
#include "io/error.h"
#include "io/files.h"
#include "reference/cook_torrance.h"
#include "reference/point_light.h"

namespace pbrcheck::check {
namespace {

using G = ref::GlslFloat;
using ref::Vec3;

constexpr const char* kBrdfInclude = "brdf/brdf.glsl";
constexpr GLuint kWorkgroupSize = 64;  // local_size_x of brdf_terms.comp

struct EntryPoint {
  const char* prototype;
  const char* pattern;
};

const std::vector<EntryPoint>& entryPointTable() {
  static const std::vector<EntryPoint> table = {
      {"struct SceneVectors { vec3 V, L, N, H, R; float NoL, NoV, NoH, LoH; }",
       R"(\bstruct\s+SceneVectors\b)"},
      {"struct MatProps { float ambient_occlusion, opacity, metalness, roughness; vec3 emissive, "
       "color; }",
       R"(\bstruct\s+MatProps\b)"},
      {"struct PointLight { vec3 position, color; float intensity, range; }",
       R"(\bstruct\s+PointLight\b)"},
      {"SceneVectors computeSceneVectors(vec3 N, vec3 V, vec3 L)",
       R"(\bSceneVectors\s+computeSceneVectors\s*\()"},
      {"vec3 computeF0(MatProps mat)", R"(\bvec3\s+computeF0\s*\()"},
      {"vec3 computeDiffuseColor(MatProps mat)", R"(\bvec3\s+computeDiffuseColor\s*\()"},
      {"float D_GGX(float NoH, float roughness)", R"(\bfloat\s+D_GGX\s*\()"},
      {"float G_Smith(float NoV, float NoL, float roughness)", R"(\bfloat\s+G_Smith\s*\()"},
      {"vec3 F_Schlick(float LoH, vec3 f0)", R"(\bvec3\s+F_Schlick\s*\()"},
      {"vec3 specularBRDF(SceneVectors sv, MatProps mat)", R"(\bvec3\s+specularBRDF\s*\()"},
      {"vec3 diffuseBRDF(SceneVectors sv, MatProps mat)", R"(\bvec3\s+diffuseBRDF\s*\()"},
      {"vec3 computeDirect(SceneVectors sv, MatProps mat, vec3 lightIn)",
       R"(\bvec3\s+computeDirect\s*\()"},
      {"float pointLightAttenuation(float distance, float range)",
       R"(\bfloat\s+pointLightAttenuation\s*\()"},
      {"vec3 shadePointLight(vec3 P, vec3 N, vec3 V, MatProps mat, PointLight light)",
       R"(\bvec3\s+shadePointLight\s*\()"},
  };
  return table;
}

std::string stripComments(const std::string& s) {
  static const std::regex comments(R"(//[^\n]*|/\*[\s\S]*?\*/)");
  return std::regex_replace(s, comments, " ");
}

ref::MatProps<G> materialOf(const BrdfSample& s) {
  ref::MatProps<G> m;
  m.metalness = G(s.material.x);
  m.ambient_occlusion = G(s.material.y);
  m.opacity = G(s.material.z);
  m.roughness = G(s.color_roughness.w);
  m.emissive = ref::splat(G(0.0));
  m.color = ref::fromFloat<G>(glm::vec3(s.color_roughness));
  return m;
}

ref::PointLight<G> lightOf(const BrdfSample& s) {
  ref::PointLight<G> l;
  l.position = ref::fromFloat<G>(glm::vec3(s.light_position_range));
  l.range = G(s.light_position_range.w);
  l.color = ref::fromFloat<G>(glm::vec3(s.light_color_intensity));
  l.intensity = G(s.light_color_intensity.w);
  return l;
}

Vec3<G> v3(const glm::vec4& v) { return ref::fromFloat<G>(glm::vec3(v)); }

enum Term { kVectors, kMaterial, kD, kG, kF, kSpecular, kDiffuse, kLight, kDirect, kRadiance };

std::vector<TermAccumulator> makeAccumulators() {
  return {
      TermAccumulator("vectors",
                      {"NoL", "NoV", "NoH", "LoH", "H.x", "H.y", "H.z", "R.x", "R.y", "R.z"}),
      TermAccumulator("material", {"f0.r", "f0.g", "f0.b", "diffuse_color.r", "diffuse_color.g",
                                   "diffuse_color.b"}),
      TermAccumulator("D", {"D"}),
      TermAccumulator("G", {"G"}),
      TermAccumulator("F", {"F.r", "F.g", "F.b"}),
      TermAccumulator("specular", {"r", "g", "b"}),
      TermAccumulator("diffuse", {"r", "g", "b"}),
      TermAccumulator("light",
                      {"distance", "attenuation", "light_in.r", "light_in.g", "light_in.b"}),
      TermAccumulator("direct", {"r", "g", "b"}),
      TermAccumulator("radiance", {"r", "g", "b"}),
  };
}

void addVec(TermAccumulator& acc, int64_t i, int first, const glm::vec4& gpu, const Vec3<G>& r) {
  acc.add(i, first + 0, gpu.x, r.x);
  acc.add(i, first + 1, gpu.y, r.y);
  acc.add(i, first + 2, gpu.z, r.z);
}

// Every term of sample i. Each term after the scene vectors is evaluated on the GPU's own float
// inputs (its NoH for D, its f0 for F, its scene vectors and incident light for computeDirect),
// so that a term's error is its own arithmetic; the end-to-end radiance starts from the raw
// sample.
void compareSample(int64_t i, const BrdfSample& s, const BrdfGpuResult& g,
                   const ref::BrdfModel& model, std::vector<TermAccumulator>& acc) {
  const Vec3<G> N = v3(s.N), V = v3(s.V), L = v3(s.L), P = v3(s.P);
  const ref::MatProps<G> mat = materialOf(s);
  const double NoV = std::clamp(glm::dot(glm::dvec3(s.N), glm::dvec3(s.V)), 0.0, 1.0);
  for (auto& a : acc) a.setProfileContext(s.color_roughness.w, NoV);

  const auto sv = ref::computeSceneVectors(N, V, L, model);
  auto& vec = acc[kVectors];
  vec.add(i, 0, g.dots.x, sv.NoL);
  vec.add(i, 1, g.dots.y, sv.NoV);
  vec.add(i, 2, g.dots.z, sv.NoH);
  vec.add(i, 3, g.dots.w, sv.LoH);
  addVec(vec, i, 4, g.H, sv.H);
  addVec(vec, i, 7, g.R, sv.R);

  addVec(acc[kMaterial], i, 0, g.f0, ref::computeF0(mat, model));
  addVec(acc[kMaterial], i, 3, g.diffuse_color, ref::computeDiffuseColor(mat));

  ref::SceneVectors<G> gsv;  // the GPU's scene vectors, exact as inputs
  gsv.N = N;
  gsv.V = V;
  gsv.L = L;
  gsv.H = v3(g.H);
  gsv.R = v3(g.R);
  gsv.NoL = G(g.dots.x);
  gsv.NoV = G(g.dots.y);
  gsv.NoH = G(g.dots.z);
  gsv.LoH = G(g.dots.w);

  acc[kD].add(i, 0, g.D_G.x, ref::D_GGX(gsv.NoH, mat.roughness, model));
  acc[kG].add(i, 0, g.D_G.y, ref::G_Smith(gsv.NoV, gsv.NoL, mat.roughness, model));
  addVec(acc[kF], i, 0, g.F, ref::F_Schlick(gsv.LoH, v3(g.f0)));
  // The BRDF terms are compared on their domain, NoL > 0: below the horizon a shader may return
  // anything for f (Filament's D V F form does not vanish there), since only f NoL = 0 is seen,
  // and that the radiance row checks.
  if (g.dots.x > 0.0f) {
    addVec(acc[kSpecular], i, 0, g.specular, ref::specularBRDF(gsv, mat, model));
    addVec(acc[kDiffuse], i, 0, g.diffuse, ref::diffuseBRDF(gsv, mat, model));
  }

  const ref::PointLight<G> light = lightOf(s);
  acc[kLight].add(i, 0, g.light.x, ref::length(light.position - P));
  acc[kLight].add(i, 1, g.light.y, ref::pointLightAttenuation(G(g.light.x), light.range));
  addVec(acc[kLight], i, 2, g.light_in, light.color * (light.intensity * G(g.light.y)));
  // computeDirect on the GPU's own scene vectors and incident light: well-conditioned even where
  // the end-to-end radiance is not (a light within float error of the horizon).
  addVec(acc[kDirect], i, 0, g.direct, ref::computeDirect(gsv, mat, v3(g.light_in), model));
  addVec(acc[kRadiance], i, 0, g.radiance, ref::shadePointLight(P, N, V, mat, light, model));
}

std::string fmt(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string fmt(const glm::vec4& v, int n) {
  std::string s = "(";
  for (int k = 0; k < n; ++k) s += (k ? ", " : "") + fmt(v[k]);
  return s + ")";
}

}  // namespace

BrdfUnderTest shippedBrdf() {
  const auto root = gpu::shaderRoot();
  return {kBrdfInclude, readTextFile(root / kBrdfInclude), root / "brdf"};
}

BrdfUnderTest userBrdf(const std::filesystem::path& file) {
  BrdfUnderTest b{file.string(), readTextFile(file), std::filesystem::absolute(file).parent_path()};
  // Entry points are looked for after includes are resolved, so a file may split itself up.
  gpu::IncludeOptions options;
  options.include_dirs = {gpu::shaderRoot()};
  const auto resolved = gpu::loadShaderSourceText(b.display_name, b.text, b.directory, options);
  const auto missing = missingEntryPoints(resolved.text);
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += "\n  " + m;
    throw InputError(file.string() + ": missing entry point" + (missing.size() > 1 ? "s" : "") +
                     " (see README, \"Bring your own shader\"):" + list);
  }
  return b;
}

const std::vector<std::string>& brdfEntryPoints() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& e : entryPointTable()) v.push_back(e.prototype);
    return v;
  }();
  return names;
}

std::vector<std::string> missingEntryPoints(const std::string& source) {
  const std::string code = stripComments(source);
  std::vector<std::string> missing;
  for (const auto& e : entryPointTable())
    if (!std::regex_search(code, std::regex(e.pattern))) missing.push_back(e.prototype);
  return missing;
}

BrdfKernel::BrdfKernel(const BrdfUnderTest& brdf) : name_(brdf.display_name) {
  gpu::IncludeOptions options;
  options.overrides[kBrdfInclude] = {brdf.display_name, brdf.text, brdf.directory};
  program_ =
      gpu::Program::compute(gpu::loadProjectShader("check/kernels/brdf_terms.comp", options));
}

const std::vector<BrdfGpuResult>& BrdfKernel::run(const std::vector<BrdfSample>& samples) {
  const gpu::WatchdogScope watchdog(name_ + " (the BRDF kernel)");
  const size_t n = samples.size();
  if (n > capacity_) {
    in_ = gpu::StorageBuffer(n * sizeof(BrdfSample));
    out_ = gpu::StorageBuffer(n * sizeof(BrdfGpuResult));
    capacity_ = n;
  }
  in_.upload(samples.data(), n * sizeof(BrdfSample));
  in_.bindBase(0);
  out_.bindBase(1);
  glUseProgram(program_.id());
  glUniform1ui(program_.uniform("u_count"), static_cast<GLuint>(n));
  // At most 65535 groups per dimension (the GL 4.3 minimum): larger batches spread along y, and
  // the kernel folds (x, y) back into one index.
  const GLuint groups = static_cast<GLuint>((n + kWorkgroupSize - 1) / kWorkgroupSize);
  const GLuint x = std::max<GLuint>(1, std::min<GLuint>(groups, 65535u));
  glDispatchCompute(x, (groups + x - 1) / x, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  results_.resize(n);
  out_.readInto(results_.data(), n * sizeof(BrdfGpuResult));
  glUseProgram(0);
  gpu::checkGlFaults("glDispatchCompute of the BRDF kernel (" + name_ + ")");
  return results_;
}

bool BrdfComparison::pass() const {
  for (const auto& t : terms)
    if (!t.pass()) return false;
  return true;
}

const TermStats* BrdfComparison::find(const std::string& term) const {
  for (const auto& t : terms)
    if (t.term == term) return &t;
  return nullptr;
}

BrdfComparer::BrdfComparer(const ref::BrdfModel& model)
    : model_(model), total_(makeAccumulators()) {}
BrdfComparer::~BrdfComparer() = default;

void BrdfComparer::add(int64_t first, const std::vector<BrdfSample>& samples,
                       const std::vector<BrdfGpuResult>& gpu) {
  constexpr int64_t kChunk = 4096;
  const int64_t n = static_cast<int64_t>(samples.size());
  const int64_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<std::vector<TermAccumulator>> partial(static_cast<size_t>(chunks));
  tbb::parallel_for(int64_t{0}, chunks, [&](int64_t c) {
    auto acc = makeAccumulators();
    for (int64_t k = c * kChunk; k < std::min(n, (c + 1) * kChunk); ++k)
      compareSample(first + k, samples[static_cast<size_t>(k)], gpu[static_cast<size_t>(k)], model_,
                    acc);
    partial[static_cast<size_t>(c)] = std::move(acc);
  });
  for (const auto& p : partial)
    for (size_t t = 0; t < total_.size(); ++t) total_[t].merge(p[t]);
}

BrdfComparison BrdfComparer::finish() const {
  BrdfComparison out;
  for (const auto& t : total_) out.terms.push_back(t.finish());
  return out;
}

BrdfComparison checkBrdf(BrdfKernel& kernel, const SweepSpec& sweep, const ref::BrdfModel& model,
                         int64_t batch, const std::function<void(int64_t, int64_t)>& progress) {
  BrdfComparer comparer(model);
  std::vector<BrdfSample> samples;
  for (int64_t first = 0; first < sweep.count; first += batch) {
    const int64_t n = std::min(batch, sweep.count - first);
    generateSamples(sweep, first, n, samples);
    comparer.add(first, samples, kernel.run(samples));
    if (progress) progress(first + n, sweep.count);
  }
  return comparer.finish();
}

std::string describeSample(const BrdfSample& s) {
  std::ostringstream o;
  o << "N = " << fmt(s.N, 3) << ", V = " << fmt(s.V, 3) << ", L = " << fmt(s.L, 3)
    << ", base color = " << fmt(s.color_roughness, 3)
    << ", roughness = " << fmt(s.color_roughness.w) << ", metalness = " << fmt(s.material.x)
    << ", P = " << fmt(s.P, 3) << ", light position = " << fmt(s.light_position_range, 3)
    << ", range = " << fmt(s.light_position_range.w)
    << ", light color = " << fmt(s.light_color_intensity, 3)
    << ", intensity = " << fmt(s.light_color_intensity.w);
  return o.str();
}

}  // namespace pbrcheck::check
