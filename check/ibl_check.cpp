#include "check/ibl_check.h"

#include <tbb/parallel_for.h>

#include <cstdio>

#include "gpu/buffer.h"
#include "gpu/gl_faults.h"
#include "gpu/shader_library.h"
#include "gpu/watchdog.h"
#include "reference/bake.h"
#include "reference/irradiance.h"
#include "reference/prefilter.h"

namespace pbrcheck::check {
namespace {

using G = ref::GlslFloat;
using ref::Vec3;

constexpr const char* kFaceNames[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

// Where a compared value lies, packed into the accumulator's sample index.
int64_t texelKey(int level, int face, int i, int j) {
  return ((int64_t{level} * 8 + face) * 65536 + (j + 1)) * 65536 + (i + 1);
}
std::string describeTexelKey(int64_t key) {
  const int i = static_cast<int>(key % 65536) - 1;
  const int j = static_cast<int>((key / 65536) % 65536) - 1;
  const int face = static_cast<int>((key / 65536 / 65536) % 8);
  const int level = static_cast<int>(key / 65536 / 65536 / 8);
  char buf[96];
  std::snprintf(buf, sizeof buf, "level %d, face %s, texel (%d, %d)", level, kFaceNames[face], i,
                j);
  return buf;
}

// Runs add(k, acc) for k in [0, count) in parallel chunks, merged in order: deterministic.
template <class F>
TermAccumulator accumulate(const std::string& term, const std::vector<std::string>& components,
                           int64_t count, F&& add) {
  constexpr int64_t kChunk = 64;
  const int64_t chunks = (count + kChunk - 1) / kChunk;
  std::vector<TermAccumulator> parts(static_cast<size_t>(chunks),
                                     TermAccumulator(term, components));
  tbb::parallel_for(int64_t{0}, chunks, [&](int64_t c) {
    for (int64_t k = c * kChunk; k < std::min(count, (c + 1) * kChunk); ++k)
      add(k, parts[static_cast<size_t>(c)]);
  });
  TermAccumulator total(term, components);
  for (const auto& p : parts) total.merge(p);
  return total;
}

// FNV-1a over the bytes of the inputs of a stage.
struct InputHash {
  uint64_t h = 1469598103934665603ull;
  template <class T>
  InputHash& add(const T* data, size_t count) {
    const auto* b = reinterpret_cast<const unsigned char*>(data);
    for (size_t i = 0; i < count * sizeof(T); ++i) h = (h ^ b[i]) * 1099511628211ull;
    return *this;
  }
  InputHash& add(const ref::EnvTexels& env, int64_t first, int64_t count) {
    return add(env.data() + first, static_cast<size_t>(count));
  }
  template <class T>
  InputHash& value(const T& v) {
    return add(&v, 1);
  }
  std::string key(const std::string& row) const { return row + ":" + std::to_string(h); }
};

// The reference values of a row, `components` per item, from the cache or computed in parallel.
template <class F>
std::vector<G> referenceValues(IblReferenceCache* cache, const std::string& key, int64_t count,
                               int components, F&& compute) {
  if (cache)
    if (auto it = cache->values.find(key); it != cache->values.end()) return it->second;
  std::vector<G> v(static_cast<size_t>(count * components));
  tbb::parallel_for(int64_t{0}, count,
                    [&](int64_t k) { compute(k, &v[static_cast<size_t>(k * components)]); });
  if (cache) cache->values[key] = v;
  return v;
}

void store(G* out, const Vec3<G>& v) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

void addRgb(TermAccumulator& acc, int64_t key, const glm::vec4& gpu, const G* ref) {
  acc.add(key, 0, gpu.x, ref[0]);
  acc.add(key, 1, gpu.y, ref[1]);
  acc.add(key, 2, gpu.z, ref[2]);
}

void addRgb(TermAccumulator& acc, int64_t key, const glm::vec4& gpu, const Vec3<G>& ref) {
  acc.add(key, 0, gpu.x, ref.x);
  acc.add(key, 1, gpu.y, ref.y);
  acc.add(key, 2, gpu.z, ref.z);
}

const std::vector<std::string> kRgb = {"r", "g", "b"};

IblRow finish(const TermAccumulator& acc, const std::function<std::string(int64_t)>& where) {
  IblRow row{acc.finish(), ""};
  if (row.stats.worst.sample >= 0) row.worst_where = where(row.stats.worst.sample);
  return row;
}

// Interior texels of one level, as (face, i, j) from a flat index.
struct LevelTexel {
  int face, i, j;
};
LevelTexel levelTexel(int64_t k, int n) {
  const int64_t per_face = int64_t{n} * n;
  return {static_cast<int>(k / per_face), static_cast<int>(k % n), static_cast<int>((k / n) % n)};
}

Vec3<G> texelDirection(int face, int i, int j, int n) {
  return ref::normalize(ref::cubeFaceDirection(face, (G(double(i)) + G(0.5)) / G(double(n)),
                                               (G(double(j)) + G(0.5)) / G(double(n))));
}

// Every border texel of every level of `p`: a copy, or at a corner the mean of three.
void addBorders(TermAccumulator& total, const ref::EnvTexels& env, const ref::PyramidLayout& p) {
  for (int level = 0; level < p.levels; ++level) {
    const int n = p.levelSize(level);
    const int padded = n + 2;
    total.merge(accumulate(total.finish().term, kRgb, int64_t{6} * padded * padded,
                           [&](int64_t k, TermAccumulator& acc) {
                             const int face = static_cast<int>(k / (padded * padded));
                             const int i = static_cast<int>(k % padded) - 1;
                             const int j = static_cast<int>((k / padded) % padded) - 1;
                             const bool out_i = i < 0 || i >= n, out_j = j < 0 || j >= n;
                             if (!out_i && !out_j) return;
                             Vec3<G> expected;
                             if (out_i && out_j) {
                               ref::FaceTexel src[3];
                               ref::cubeCornerSources(face, i, j, n, src);
                               Vec3<G> sum = splat(G(0.0));
                               for (const auto& s : src)
                                 sum = sum + ref::texel3<G>(env, p.index(level, s.face, s.i, s.j));
                               expected = sum / G(3.0);
                             } else {
                               const auto s = ref::cubeBorderSource(face, i, j, n);
                               expected = ref::texel3<G>(env, p.index(level, s.face, s.i, s.j));
                             }
                             addRgb(acc, texelKey(level, face, i, j),
                                    env[static_cast<size_t>(p.index(level, face, i, j))], expected);
                           }));
  }
}

}  // namespace

bool IblComparison::pass() const {
  for (const auto& r : rows)
    if (!r.stats.pass()) return false;
  return true;
}

const IblRow* IblComparison::find(const std::string& term) const {
  for (const auto& r : rows)
    if (r.stats.term == term) return &r;
  return nullptr;
}

IblComparison compareBake(const ibl::BakeResult& b, const ref::BrdfModel& model,
                          IblReferenceCache* cache) {
  const ref::EnvTexels& env = b.env;
  const ibl::BakeLayout& L = b.layout;
  const ibl::BakeParams& P = b.params;
  const int64_t source_texels = L.source.texelCount();
  IblComparison out;

  {  // Equirect to cube: level 0 of the source pyramid.
    const int n = P.size;
    const int64_t count = int64_t{6} * n * n;
    const auto refs = referenceValues(
        cache,
        InputHash()
            .add(env, L.equirect.offset, int64_t{L.equirect.width} * L.equirect.height)
            .value(n)
            .key("cube"),
        count, 3, [&](int64_t k, G* r) {
          const auto t = levelTexel(k, n);
          store(r, ref::equirectToCubeTexel<G>(env, L.equirect, t.face, t.i, t.j, n));
        });
    out.rows.push_back(
        finish(accumulate("cube", kRgb, count,
                          [&](int64_t k, TermAccumulator& acc) {
                            const auto t = levelTexel(k, n);
                            addRgb(acc, texelKey(0, t.face, t.i, t.j),
                                   env[static_cast<size_t>(L.source.index(0, t.face, t.i, t.j))],
                                   &refs[static_cast<size_t>(3 * k)]);
                          }),
               describeTexelKey));
  }
  {  // Downsampling: every level of the source from the GPU's level above.
    TermAccumulator total("downsample", kRgb);
    for (int level = 1; level < L.source.levels; ++level) {
      const int n = L.source.levelSize(level);
      const int64_t count = int64_t{6} * n * n;
      const int64_t above = L.source.levelOffset(level - 1);
      const auto refs = referenceValues(
          cache,
          InputHash()
              .add(env, above, L.source.levelOffset(level) - above)
              .value(level)
              .key("downsample"),
          count, 3, [&](int64_t k, G* r) {
            const auto t = levelTexel(k, n);
            store(r, ref::downsampleTexel<G>(env, L.source, level - 1, t.face, t.i, t.j,
                                             L.solid_angles[static_cast<size_t>(level - 1)]));
          });
      total.merge(accumulate("downsample", kRgb, count, [&](int64_t k, TermAccumulator& acc) {
        const auto t = levelTexel(k, n);
        addRgb(acc, texelKey(level, t.face, t.i, t.j),
               env[static_cast<size_t>(L.source.index(level, t.face, t.i, t.j))],
               &refs[static_cast<size_t>(3 * k)]);
      }));
    }
    out.rows.push_back(finish(total, describeTexelKey));
  }
  {  // Borders of every pyramid.
    TermAccumulator total("borders", kRgb);
    addBorders(total, env, L.source);
    addBorders(total, env, L.prefiltered);
    addBorders(total, env, L.irradiance);
    out.rows.push_back(finish(total, describeTexelKey));
  }
  {  // Prefilter sample tables, before compaction.
    const std::vector<std::string> comps = {"L.x", "L.y", "L.z", "lod"};
    TermAccumulator total("prefilter-table", comps);
    for (int level = 1; level < P.levels; ++level) {
      const G roughness(double(static_cast<float>(P.levelRoughness(level))));
      const auto refs =
          referenceValues(cache,
                          InputHash()
                              .add(b.sequence.data(), b.sequence.size())
                              .value(level)
                              .value(P.levels)
                              .value(P.size)
                              .value(P.fis_k)
                              .value(static_cast<int>(P.lod_mapping))
                              .key("table"),
                          P.samples, 4, [&](int64_t i, G* r) {
                            const auto s = ref::prefilterSample(
                                ref::sequenceSample<G>(b.sequence[static_cast<size_t>(i)]),
                                roughness, G(double(P.samples)), G(double(P.size)),
                                G(double(static_cast<float>(P.fis_k))), model);
                            for (int c = 0; c < 4; ++c) r[c] = s[c];
                          });
      total.merge(
          accumulate("prefilter-table", comps, P.samples, [&](int64_t i, TermAccumulator& acc) {
            const glm::vec4& g = b.raw_tables[static_cast<size_t>(level * P.samples + i)];
            const int64_t key = int64_t{level} << 32 | i;
            for (int c = 0; c < 4; ++c) acc.add(key, c, g[c], refs[static_cast<size_t>(4 * i + c)]);
          }));
    }
    out.rows.push_back(finish(total, [](int64_t key) {
      return "level " + std::to_string(key >> 32) + ", sample " + std::to_string(key & 0xffffffff);
    }));
  }
  {  // Prefiltered level 0: the source's level 0, unchanged.
    const int padded = P.size + 2;
    out.rows.push_back(
        finish(accumulate("prefiltered-L0", kRgb, int64_t{6} * padded * padded,
                          [&](int64_t k, TermAccumulator& acc) {
                            const int face = static_cast<int>(k / (padded * padded));
                            const int i = static_cast<int>(k % padded) - 1;
                            const int j = static_cast<int>((k / padded) % padded) - 1;
                            const auto s = ref::texel3<G>(env, L.source.index(0, face, i, j));
                            addRgb(acc, texelKey(0, face, i, j),
                                   env[static_cast<size_t>(L.prefiltered.index(0, face, i, j))], s);
                          }),
               describeTexelKey));
  }
  for (int level = 1; level < P.levels; ++level) {  // GGX prefiltering, level by level
    const int n = L.prefiltered.levelSize(level);
    const int first = b.table_first[static_cast<size_t>(level)];
    const int count = b.table_count[static_cast<size_t>(level)];
    const std::string term = "prefiltered-L" + std::to_string(level);
    const int64_t texels = int64_t{6} * n * n;
    const auto refs = referenceValues(
        cache,
        InputHash()
            .add(env, L.source.offset, source_texels)
            .add(b.tables.data() + first, static_cast<size_t>(count))
            .value(level)
            .key(term),
        texels, 3, [&](int64_t k, G* r) {
          const auto t = levelTexel(k, n);
          store(r, ref::prefilterRadiance(env, L.source, texelDirection(t.face, t.i, t.j, n),
                                          b.tables, first, count));
        });
    out.rows.push_back(finish(
        accumulate(term, kRgb, texels,
                   [&](int64_t k, TermAccumulator& acc) {
                     const auto t = levelTexel(k, n);
                     addRgb(acc, texelKey(level, t.face, t.i, t.j),
                            env[static_cast<size_t>(L.prefiltered.index(level, t.face, t.i, t.j))],
                            &refs[static_cast<size_t>(3 * k)]);
                   }),
        describeTexelKey));
  }
  {  // Irradiance.
    const int n = P.irradiance_size;
    const int q = std::countr_zero(static_cast<unsigned>(P.size)) -
                  std::countr_zero(static_cast<unsigned>(P.irradiance_source_size));
    const int64_t texels = int64_t{6} * n * n;
    const int64_t solid = L.solid_angles[static_cast<size_t>(q)];
    const int sn = L.source.levelSize(q);
    const auto refs = referenceValues(
        cache,
        InputHash()
            .add(env, L.source.offset, source_texels)
            .add(env, solid, int64_t{sn} * sn)
            .value(n)
            .value(q)
            .key("irradiance"),
        texels, 3, [&](int64_t k, G* r) {
          const auto t = levelTexel(k, n);
          store(r, ref::irradianceOverPi(env, L.source, q, texelDirection(t.face, t.i, t.j, n),
                                         solid));
        });
    out.rows.push_back(finish(
        accumulate("irradiance", kRgb, texels,
                   [&](int64_t k, TermAccumulator& acc) {
                     const auto t = levelTexel(k, n);
                     addRgb(acc, texelKey(0, t.face, t.i, t.j),
                            env[static_cast<size_t>(L.irradiance.index(0, t.face, t.i, t.j))],
                            &refs[static_cast<size_t>(3 * k)]);
                   }),
        describeTexelKey));
  }
  {  // The DFG table.
    const int w = L.dfg.width, h = L.dfg.height;
    const bool ms = P.dfg_form == ref::DfgForm::kMultiscatter;
    const auto refs =
        referenceValues(cache,
                        InputHash()
                            .add(b.dfg_sequence.data(), b.dfg_sequence.size())
                            .value(w)
                            .value(h)
                            .value(static_cast<int>(P.dfg_geometry))
                            .value(ms)
                            .key("dfg"),
                        int64_t{w} * h, 2, [&](int64_t k, G* r) {
                          const int x = static_cast<int>(k % w), y = static_cast<int>(k / w);
                          const G NoV = (G(double(x)) + G(0.5)) / G(double(w));
                          const G roughness = (G(double(y)) + G(0.5)) / G(double(h));
                          const auto AB = ref::integrateDFG(NoV, roughness, b.dfg_sequence,
                                                            P.dfg_samples, P.dfg_geometry, model);
                          r[0] = ms ? AB.y : AB.x;
                          r[1] = ms ? AB.x + AB.y : AB.y;
                        });
    out.rows.push_back(
        finish(accumulate("dfg", {"x", "y"}, int64_t{w} * h,
                          [&](int64_t k, TermAccumulator& acc) {
                            const glm::vec4& g = env[static_cast<size_t>(L.dfg.offset + k)];
                            acc.add(k, 0, g.x, refs[static_cast<size_t>(2 * k)]);
                            acc.add(k, 1, g.y, refs[static_cast<size_t>(2 * k + 1)]);
                          }),
               [w](int64_t k) {
                 const int x = static_cast<int>(k % w), y = static_cast<int>(k / w);
                 return "texel (" + std::to_string(x) + ", " + std::to_string(y) + ")";
               }));
  }
  return out;
}

IblLookupKernel::IblLookupKernel(const gpu::IncludeOptions& overrides)
    : program_(gpu::Program::compute(
          gpu::loadProjectShader("check/kernels/ibl_terms.comp", overrides))) {}

std::vector<IblGpuResult> IblLookupKernel::run(const std::vector<BrdfSample>& samples,
                                               const ibl::BakeResult& bake, const ibl::Baker& baker,
                                               bool energy) {
  const gpu::WatchdogScope watchdog("ibl/ibl.glsl (the IBL lookup kernel)");
  const auto in = gpu::StorageBuffer::from(std::span<const BrdfSample>(samples));
  gpu::StorageBuffer out(samples.size() * sizeof(IblGpuResult));
  in.bindBase(0);
  out.bindBase(1);
  baker.bindEnvironment();
  const GLuint p = program_.id();
  auto set = [&](const char* name, int v) {
    glProgramUniform1i(p, glGetUniformLocation(p, name), v);
  };
  const auto& L = bake.layout;
  set("u_ibl.prefiltered.offset", static_cast<int>(L.prefiltered.offset));
  set("u_ibl.prefiltered.size", L.prefiltered.size);
  set("u_ibl.prefiltered.levels", L.prefiltered.levels);
  set("u_ibl.irradiance.offset", static_cast<int>(L.irradiance.offset));
  set("u_ibl.irradiance.size", L.irradiance.size);
  set("u_ibl.irradiance.levels", L.irradiance.levels);
  set("u_ibl.dfg.offset", static_cast<int>(L.dfg.offset));
  set("u_ibl.dfg.width", L.dfg.width);
  set("u_ibl.dfg.height", L.dfg.height);
  set("u_ibl.lodMapping", static_cast<int>(bake.params.lod_mapping));
  set("u_ibl.dfgForm", static_cast<int>(bake.params.dfg_form));
  set("u_ibl.energyCompensation", energy ? 1 : 0);
  glProgramUniform1ui(p, glGetUniformLocation(p, "u_count"), static_cast<GLuint>(samples.size()));
  glUseProgram(p);
  const GLuint groups = static_cast<GLuint>((samples.size() + 63) / 64);
  const GLuint x = std::max<GLuint>(1, std::min<GLuint>(groups, 65535u));
  glDispatchCompute(x, (groups + x - 1) / x, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glUseProgram(0);
  auto results = out.read<IblGpuResult>(samples.size());
  gpu::checkGlFaults("glDispatchCompute of the IBL lookup kernel (ibl/ibl.glsl)");
  return results;
}

IblComparison compareLookups(const std::vector<BrdfSample>& samples,
                             const std::vector<IblGpuResult>& gpu, const ibl::BakeResult& bake,
                             bool energy, const ref::BrdfModel& model) {
  const ref::EnvTexels& env = bake.env;
  ref::IblEnvironment e = bake.environment();
  e.energy_compensation = energy;
  const int64_t n = static_cast<int64_t>(samples.size());
  auto inputs = [&](int64_t i, ref::SceneVectors<G>& sv, ref::MatProps<G>& mat) {
    const BrdfSample& s = samples[static_cast<size_t>(i)];
    const IblGpuResult& g = gpu[static_cast<size_t>(i)];
    sv.N = ref::fromFloat<G>(glm::vec3(s.N));
    sv.R = ref::fromFloat<G>(glm::vec3(g.R_NoV));
    sv.NoV = G(double(g.R_NoV.w));
    mat.metalness = G(double(s.material.x));
    mat.ambient_occlusion = G(double(s.material.y));
    mat.roughness = G(double(s.color_roughness.w));
    mat.color = ref::fromFloat<G>(glm::vec3(s.color_roughness));
  };
  auto where = [](int64_t i) { return "sweep sample " + std::to_string(i); };
  IblComparison out;
  out.rows.push_back(finish(
      accumulate("dfg-lookup", {"A", "B", "lod"}, n,
                 [&](int64_t i, TermAccumulator& acc) {
                   ref::SceneVectors<G> sv;
                   ref::MatProps<G> mat;
                   inputs(i, sv, mat);
                   const auto AB = ref::sampleDFG(env, e, sv.NoV, mat.roughness);
                   const auto& g = gpu[static_cast<size_t>(i)].dfg;
                   acc.add(i, 0, g.x, AB.x);
                   acc.add(i, 1, g.y, AB.y);
                   acc.add(i, 2, g.z,
                           ref::roughnessToLod(mat.roughness, e.prefiltered.levels, e.lod_mapping));
                 }),
      where));
  out.rows.push_back(
      finish(accumulate("specular-color", kRgb, n,
                        [&](int64_t i, TermAccumulator& acc) {
                          ref::SceneVectors<G> sv;
                          ref::MatProps<G> mat;
                          inputs(i, sv, mat);
                          const auto AB = ref::sampleDFG(env, e, sv.NoV, mat.roughness);
                          addRgb(acc, i, gpu[static_cast<size_t>(i)].specular,
                                 ref::iblSpecularColor(e, ref::computeF0(mat, model), AB));
                        }),
             where));
  out.rows.push_back(finish(accumulate("prefiltered-lookup", kRgb, n,
                                       [&](int64_t i, TermAccumulator& acc) {
                                         ref::SceneVectors<G> sv;
                                         ref::MatProps<G> mat;
                                         inputs(i, sv, mat);
                                         addRgb(
                                             acc, i, gpu[static_cast<size_t>(i)].prefiltered,
                                             ref::samplePrefiltered(env, e, sv.R, mat.roughness));
                                       }),
                            where));
  out.rows.push_back(finish(accumulate("irradiance-lookup", kRgb, n,
                                       [&](int64_t i, TermAccumulator& acc) {
                                         ref::SceneVectors<G> sv;
                                         ref::MatProps<G> mat;
                                         inputs(i, sv, mat);
                                         addRgb(acc, i, gpu[static_cast<size_t>(i)].irradiance,
                                                ref::sampleIrradiance(env, e, sv.N));
                                       }),
                            where));
  out.rows.push_back(finish(accumulate("ibl", kRgb, n,
                                       [&](int64_t i, TermAccumulator& acc) {
                                         ref::SceneVectors<G> sv;
                                         ref::MatProps<G> mat;
                                         inputs(i, sv, mat);
                                         addRgb(acc, i, gpu[static_cast<size_t>(i)].ibl,
                                                ref::computeIBL(env, sv, mat, e, model));
                                       }),
                            where));
  return out;
}

}  // namespace pbrcheck::check
