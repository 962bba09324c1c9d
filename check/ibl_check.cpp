#include "check/ibl_check.h"

#include <tbb/parallel_for.h>

#include <functional>

#include <cstdio>

#include "check/ibl_rows.h"
#include "gpu/buffer.h"
#include "gpu/gl_faults.h"
#include "gpu/shader_library.h"
#include "gpu/watchdog.h"
#include "reference/bake.h"
#include "reference/irradiance.h"
#include "reference/prefilter.h"

namespace pbrcheck::check {
namespace {

using namespace ibl_rows;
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
    accumulateInOrder(total, int64_t{6} * padded * padded, 64,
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
                      });
  }
}

// What every row of a bake reads.
struct BakeRows {
  const ibl::BakeResult& b;
  const ref::BrdfModel& model;
  IblReferenceCache* cache;
  const std::string& group;

  Row row(const TermAccumulator& acc) const { return makeRow(acc, group, describeTexelKey); }
  int64_t sourceTexels() const { return b.layout.source.texelCount(); }
};

// Equirect to cube: level 0 of the source pyramid.
Row cubeRow(const BakeRows& c) {
  const auto& env = c.b.env;
  const auto& L = c.b.layout;
  const int n = c.b.params.size;
  const int64_t count = int64_t{6} * n * n;
  const auto refs = referenceValues(
      c.cache,
      InputHash()
          .add(env, L.equirect.offset, int64_t{L.equirect.width} * L.equirect.height)
          .value(n)
          .key("cube"),
      count, 3, [&](int64_t k, G* r) {
        const auto t = levelTexel(k, n);
        store(r, ref::equirectToCubeTexel<G>(env, L.equirect, t.face, t.i, t.j, n));
      });
  return c.row(accumulate("equirectToCubeTexel", kRgb, count, [&](int64_t k, TermAccumulator& acc) {
    const auto t = levelTexel(k, n);
    addRgb(acc, texelKey(0, t.face, t.i, t.j),
           env[static_cast<size_t>(L.source.index(0, t.face, t.i, t.j))],
           &refs[static_cast<size_t>(3 * k)]);
  }));
}

// Downsampling: every level of the source from the GPU's level above.
Row downsampleRow(const BakeRows& c) {
  const auto& env = c.b.env;
  const auto& L = c.b.layout;
  TermAccumulator total("downsampleTexel", kRgb);
  for (int level = 1; level < L.source.levels; ++level) {
    const int n = L.source.levelSize(level);
    const int64_t count = int64_t{6} * n * n;
    const int64_t above = L.source.levelOffset(level - 1);
    const auto refs = referenceValues(
        c.cache,
        InputHash()
            .add(env, above, L.source.levelOffset(level) - above)
            .value(level)
            .key("downsample"),
        count, 3, [&](int64_t k, G* r) {
          const auto t = levelTexel(k, n);
          store(r, ref::downsampleTexel<G>(env, L.source, level - 1, t.face, t.i, t.j,
                                           L.solid_angles[static_cast<size_t>(level - 1)]));
        });
    accumulateInOrder(total, count, 64, [&](int64_t k, TermAccumulator& acc) {
      const auto t = levelTexel(k, n);
      addRgb(acc, texelKey(level, t.face, t.i, t.j),
             env[static_cast<size_t>(L.source.index(level, t.face, t.i, t.j))],
             &refs[static_cast<size_t>(3 * k)]);
    });
  }
  return c.row(total);
}

// Borders of every pyramid.
Row bordersRow(const BakeRows& c) {
  TermAccumulator total("cubeBorderSource", kRgb);
  addBorders(total, c.b.env, c.b.layout.source);
  addBorders(total, c.b.env, c.b.layout.prefiltered);
  addBorders(total, c.b.env, c.b.layout.irradiance);
  return c.row(total);
}

// Prefilter sample tables, before compaction.
Row tablesRow(const BakeRows& c) {
  const auto& P = c.b.params;
  const std::vector<std::string> comps = {"L.x", "L.y", "L.z", "lod"};
  TermAccumulator total("prefilterSample", comps);
  for (int level = 1; level < P.levels; ++level) {
    const G roughness(double(static_cast<float>(P.levelRoughness(level))));
    const auto refs =
        referenceValues(c.cache,
                        InputHash()
                            .add(c.b.sequence.data(), c.b.sequence.size())
                            .value(level)
                            .value(P.levels)
                            .value(P.size)
                            .value(P.fis_k)
                            .value(static_cast<int>(P.lod_mapping))
                            .key("table"),
                        P.samples, 4, [&](int64_t i, G* r) {
                          const auto s = ref::prefilterSample(
                              ref::sequenceSample<G>(c.b.sequence[static_cast<size_t>(i)]),
                              roughness, G(double(P.samples)), G(double(P.size)),
                              G(double(static_cast<float>(P.fis_k))), c.model);
                          for (int k = 0; k < 4; ++k) r[k] = s[k];
                        });
    accumulateInOrder(total, P.samples, 64, [&](int64_t i, TermAccumulator& acc) {
      const glm::vec4& g = c.b.raw_tables[static_cast<size_t>(level * P.samples + i)];
      const int64_t key = int64_t{level} << 32 | i;
      for (int k = 0; k < 4; ++k) acc.add(key, k, g[k], refs[static_cast<size_t>(4 * i + k)]);
    });
  }
  return makeRow(total, c.group, [](int64_t key) {
    return "level " + std::to_string(key >> 32) + ", sample " + std::to_string(key & 0xffffffff);
  });
}

// Prefiltered level 0: the source's level 0, unchanged.
Row prefilteredL0Row(const BakeRows& c) {
  const auto& env = c.b.env;
  const auto& L = c.b.layout;
  const int padded = c.b.params.size + 2;
  return c.row(accumulate("prefilterRadiance L0", kRgb, int64_t{6} * padded * padded,
                          [&](int64_t k, TermAccumulator& acc) {
                            const int face = static_cast<int>(k / (padded * padded));
                            const int i = static_cast<int>(k % padded) - 1;
                            const int j = static_cast<int>((k / padded) % padded) - 1;
                            const auto s = ref::texel3<G>(env, L.source.index(0, face, i, j));
                            addRgb(acc, texelKey(0, face, i, j),
                                   env[static_cast<size_t>(L.prefiltered.index(0, face, i, j))], s);
                          }));
}

// GGX prefiltering of one level.
Row prefilteredRow(const BakeRows& c, int level) {
  const auto& env = c.b.env;
  const auto& L = c.b.layout;
  const int n = L.prefiltered.levelSize(level);
  const int first = c.b.table_first[static_cast<size_t>(level)];
  const int count = c.b.table_count[static_cast<size_t>(level)];
  const std::string term = "prefilterRadiance L" + std::to_string(level);
  const int64_t texels = int64_t{6} * n * n;
  const auto refs = referenceValues(
      c.cache,
      InputHash()
          .add(env, L.source.offset, c.sourceTexels())
          .add(c.b.tables.data() + first, static_cast<size_t>(count))
          .value(level)
          .key("prefiltered-L" + std::to_string(level)),
      texels, 3, [&](int64_t k, G* r) {
        const auto t = levelTexel(k, n);
        store(r, ref::prefilterRadiance(env, L.source, texelDirection(t.face, t.i, t.j, n),
                                        c.b.tables, first, count));
      });
  return c.row(accumulate(term, kRgb, texels, [&](int64_t k, TermAccumulator& acc) {
    const auto t = levelTexel(k, n);
    addRgb(acc, texelKey(level, t.face, t.i, t.j),
           env[static_cast<size_t>(L.prefiltered.index(level, t.face, t.i, t.j))],
           &refs[static_cast<size_t>(3 * k)]);
  }));
}

Row irradianceRow(const BakeRows& c) {
  const auto& env = c.b.env;
  const auto& L = c.b.layout;
  const auto& P = c.b.params;
  const int n = P.irradiance_size;
  const int q = std::countr_zero(static_cast<unsigned>(P.size)) -
                std::countr_zero(static_cast<unsigned>(P.irradiance_source_size));
  const int64_t texels = int64_t{6} * n * n;
  const int64_t solid = L.solid_angles[static_cast<size_t>(q)];
  const int sn = L.source.levelSize(q);
  const auto refs = referenceValues(
      c.cache,
      InputHash()
          .add(env, L.source.offset, c.sourceTexels())
          .add(env, solid, int64_t{sn} * sn)
          .value(n)
          .value(q)
          .key("irradiance"),
      texels, 3, [&](int64_t k, G* r) {
        const auto t = levelTexel(k, n);
        store(r,
              ref::irradianceOverPi(env, L.source, q, texelDirection(t.face, t.i, t.j, n), solid));
      });
  return c.row(accumulate("irradianceOverPi", kRgb, texels, [&](int64_t k, TermAccumulator& acc) {
    const auto t = levelTexel(k, n);
    addRgb(acc, texelKey(0, t.face, t.i, t.j),
           env[static_cast<size_t>(L.irradiance.index(0, t.face, t.i, t.j))],
           &refs[static_cast<size_t>(3 * k)]);
  }));
}

// The DFG table, with the reference table and the per-texel error as images.
Row dfgRow(const BakeRows& c, BakeComparison& out) {
  const auto& env = c.b.env;
  const auto& L = c.b.layout;
  const auto& P = c.b.params;
  const int w = L.dfg.width, h = L.dfg.height;
  const bool ms = P.dfg_form == ref::DfgForm::kMultiscatter;
  const auto refs =
      referenceValues(c.cache,
                      InputHash()
                          .add(c.b.dfg_sequence.data(), c.b.dfg_sequence.size())
                          .value(w)
                          .value(h)
                          .value(static_cast<int>(P.dfg_geometry))
                          .value(ms)
                          .key("dfg"),
                      int64_t{w} * h, 2, [&](int64_t k, G* r) {
                        const int x = static_cast<int>(k % w), y = static_cast<int>(k / w);
                        const G NoV = (G(double(x)) + G(0.5)) / G(double(w));
                        const G roughness = (G(double(y)) + G(0.5)) / G(double(h));
                        const auto AB = ref::integrateDFG(NoV, roughness, c.b.dfg_sequence,
                                                          P.dfg_samples, P.dfg_geometry, c.model);
                        r[0] = ms ? AB.y : AB.x;
                        r[1] = ms ? AB.x + AB.y : AB.y;
                      });
  out.dfg_reference = Image::zeros(w, h, 3);
  out.dfg_error = Image::zeros(w, h, 1);
  const TermAccumulator acc =
      accumulate("integrateDFG", {"x", "y"}, int64_t{w} * h, [&](int64_t k, TermAccumulator& a) {
        const glm::vec4& g = env[static_cast<size_t>(L.dfg.offset + k)];
        const auto u = static_cast<size_t>(k);
        const double ex = a.add(k, 0, g.x, refs[2 * u]);
        const double e = std::max(ex, a.add(k, 1, g.y, refs[2 * u + 1]));
        out.dfg_error.pixels[u] = static_cast<float>(std::min(e, 1e30));
        out.dfg_reference.pixels[3 * u] = static_cast<float>(refs[2 * u].value);
        out.dfg_reference.pixels[3 * u + 1] = static_cast<float>(refs[2 * u + 1].value);
      });
  return makeRow(acc, c.group, [w](int64_t k) {
    const int x = static_cast<int>(k % w), y = static_cast<int>(k / w);
    return "texel (" + std::to_string(x) + ", " + std::to_string(y) + ")";
  });
}

}  // namespace

BakeComparison compareBake(const ibl::BakeResult& b, const ref::BrdfModel& model,
                           IblReferenceCache* cache, const std::string& group) {
  const BakeRows c{b, model, cache, group};
  BakeComparison out;
  out.rows.push_back(cubeRow(c));
  out.rows.push_back(downsampleRow(c));
  out.rows.push_back(bordersRow(c));
  out.rows.push_back(tablesRow(c));
  out.rows.push_back(prefilteredL0Row(c));
  for (int level = 1; level < b.params.levels; ++level)
    out.rows.push_back(prefilteredRow(c, level));
  out.rows.push_back(irradianceRow(c));
  out.rows.push_back(dfgRow(c, out));
  return out;
}

}  // namespace pbrcheck::check
