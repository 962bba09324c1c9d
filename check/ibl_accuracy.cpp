#include "check/ibl_accuracy.h"

#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include <cmath>

#include "check/ibl_check.h"
#include "gpu/shader_library.h"
#include "io/json_reader.h"
#include "reference/cubemap.h"
#include "reference/environment_integrals.h"
#include "reference/irradiance.h"

namespace pbrcheck::check {
namespace {

constexpr const char* kFaceNames[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

double luminance(const glm::dvec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// `count` texel indices evenly spaced over [0, n - 1], both edges included.
std::vector<int> spaced(int n, int count) {
  std::vector<int> v;
  if (count >= n) {
    for (int i = 0; i < n; ++i) v.push_back(i);
    return v;
  }
  for (int k = 0; k < count; ++k)
    v.push_back(static_cast<int>(std::lround(k * (n - 1.0) / (count - 1))));
  return v;
}

struct Measured {
  std::string where;
  glm::dvec3 gpu, truth;
};

ErrorSummary summarize(const std::vector<Measured>& m, bool relative) {
  ErrorSummary s;
  double sum = 0.0, sum2 = 0.0;
  for (const auto& x : m)
    for (int c = 0; c < 3; ++c) {
      const double scale = relative ? std::max(std::abs(x.truth[c]), 1e-12) : 1.0;
      const double e = std::abs(x.gpu[c] - x.truth[c]) / scale;
      sum += e;
      sum2 += e * e;
      ++s.count;
      if (e > s.max) {
        s.max = e;
        s.worst_where = x.where;
        s.worst_value = x.gpu[c];
        s.worst_truth = x.truth[c];
      }
    }
  if (s.count) {
    s.mean = sum / s.count;
    s.rms = std::sqrt(sum2 / s.count);
  }
  return s;
}

std::string texelWhere(int level, int face, int i, int j) {
  return "level " + std::to_string(level) + ", face " + kFaceNames[face] + ", texel (" +
         std::to_string(i) + ", " + std::to_string(j) + ")";
}

glm::dvec3 texelOf(const ref::EnvTexels& env, const ref::PyramidLayout& p, int level, int face,
                   int i, int j) {
  const glm::vec4& t = env[static_cast<size_t>(p.index(level, face, i, j))];
  return {t.x, t.y, t.z};
}

// The texels of every face of a level of size n that are measured.
std::vector<std::array<int, 3>> measuredTexels(int n, int per_axis) {
  std::vector<std::array<int, 3>> out;
  const auto axis = spaced(n, per_axis);
  for (int f = 0; f < 6; ++f)
    for (int j : axis)
      for (int i : axis) out.push_back({f, i, j});
  return out;
}

// Luminance of each pixel's solid angle: the direction of the brightest part of the image.
glm::dvec3 brightestDirection(const ref::EquirectPixels& e) {
  size_t best = 0;
  for (size_t i = 0; i < e.radiance.size(); ++i)
    if (luminance(e.radiance[i]) > luminance(e.radiance[best])) best = i;
  return e.direction[best];
}

// A 2:1 downsample with solid-angle weights (keeps the integral of the image).
Image halve(const Image& img) {
  Image out;
  out.width = img.width / 2;
  out.height = img.height / 2;
  out.channels = 3;
  out.pixels.assign(static_cast<size_t>(out.width) * out.height * 3, 0.0f);
  for (int y = 0; y < out.height; ++y) {
    double w[2];
    for (int k = 0; k < 2; ++k) {
      const int yy = 2 * y + k;
      w[k] = std::cos(M_PI * yy / img.height) - std::cos(M_PI * (yy + 1) / img.height);
    }
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c) {
        double s = 0.0;
        for (int k = 0; k < 2; ++k)
          s += w[k] * (img.at(2 * x, 2 * y + k, c) + img.at(2 * x + 1, 2 * y + k, c)) / 2.0;
        out.at(x, y, c) = static_cast<float>(s / (w[0] + w[1]));
      }
  }
  return out;
}

ref::EquirectPixels pixelsOf(const Image& img) {
  return ref::equirectPixels(img.width, img.height, img.pixels);
}

}  // namespace

BakeAccuracy measureBake(const ibl::BakeResult& bake, const Image& equirect,
                         const std::string& environment, const ref::BrdfModel& model,
                         const AccuracyOptions& options) {
  BakeAccuracy a;
  a.environment = environment;
  const auto& P = bake.params;
  const auto& L = bake.layout;
  const ref::EquirectPixels pixels = pixelsOf(equirect);

  {  // DFG: the GPU table at its texel centres against quadrature.
    std::vector<Measured> m;
    const auto xs = spaced(L.dfg.width, 4 * options.texels_per_axis);
    const auto ys = spaced(L.dfg.height, 4 * options.texels_per_axis);
    m.resize(xs.size() * ys.size());
    tbb::parallel_for(size_t{0}, m.size(), [&](size_t k) {
      const int x = xs[k % xs.size()], y = ys[k / xs.size()];
      const double NoV = (x + 0.5) / L.dfg.width, r = (y + 0.5) / L.dfg.height;
      const glm::dvec2 truth = ref::dfgQuadrature(NoV, r, P.dfg_geometry, model);
      const glm::vec4& g =
          bake.env[static_cast<size_t>(L.dfg.offset + int64_t{y} * L.dfg.width + x)];
      const bool ms = P.dfg_form == ref::DfgForm::kMultiscatter;
      const glm::dvec2 gpu = ms ? glm::dvec2(g.y - g.x, g.x) : glm::dvec2(g.x, g.y);
      m[k] = {"texel (" + std::to_string(x) + ", " + std::to_string(y) + ")",
              {gpu.x, gpu.y, gpu.x + gpu.y},
              {truth.x, truth.y, truth.x + truth.y}};
    });
    a.dfg = summarize(m, false);
  }
  for (int level = 1; level < P.levels; ++level) {  // prefiltered levels
    const int n = L.prefiltered.levelSize(level);
    const auto texels = measuredTexels(n, options.texels_per_axis);
    std::vector<Measured> m(texels.size());
    const double r = static_cast<float>(P.levelRoughness(level));
    for (size_t k = 0; k < texels.size(); ++k) {
      const auto [f, i, j] = texels[k];
      const glm::dvec3 N = ref::cubeTexelDirection(f, i, j, n);
      m[k] = {texelWhere(level, f, i, j), texelOf(bake.env, L.prefiltered, level, f, i, j),
              ref::prefilteredTruth(pixels, N, r, model)};
    }
    a.prefiltered.push_back({level, r, summarize(m, true)});
  }
  {  // Irradiance: the GPU cube, and 3-band SH of the image, against the exact integral.
    const int n = P.irradiance_size;
    const auto texels = measuredTexels(n, options.texels_per_axis);
    std::array<glm::dvec3, 9> sh{};
    for (size_t p = 0; p < pixels.direction.size(); ++p) {
      const auto Y = ref::shBasis(pixels.direction[p]);
      for (int k = 0; k < 9; ++k) sh[k] += pixels.radiance[p] * (Y[k] * pixels.solid_angle[p]);
    }
    std::vector<Measured> gpu(texels.size()), shm(texels.size());
    for (size_t k = 0; k < texels.size(); ++k) {
      const auto [f, i, j] = texels[k];
      const glm::dvec3 N = ref::cubeTexelDirection(f, i, j, n);
      const glm::dvec3 truth = ref::irradianceOverPiTruth(pixels, N);
      gpu[k] = {texelWhere(0, f, i, j), texelOf(bake.env, L.irradiance, 0, f, i, j), truth};
      shm[k] = {texelWhere(0, f, i, j), ref::shIrradiance(sh, N) / M_PI, truth};
    }
    a.irradiance = summarize(gpu, true);
    a.irradiance_sh = summarize(shm, true);
  }
  return a;
}

std::vector<SplitSumEntry> measureSplitSum(const Image& equirect, const std::string& environment,
                                           ref::DfgGeometry geometry, const ref::BrdfModel& model) {
  Image img = equirect;
  while (img.width > 512) img = halve(img);  // the approximation, not the image's resolution
  const ref::EquirectPixels pixels = pixelsOf(img);
  struct Normal {
    const char* name;
    glm::dvec3 n;
  };
  const Normal normals[] = {
      {"up", {0, 1, 0}}, {"horizon", {1, 0, 0}}, {"brightest", brightestDirection(pixels)}};
  std::vector<SplitSumEntry> out;
  for (const auto& nrm : normals) {
    const glm::dvec3 N = glm::normalize(nrm.n);
    const glm::dvec3 helper = std::abs(N.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 T = glm::normalize(glm::cross(helper, N));
    for (double r : {0.25, 0.5, 0.75, 1.0})
      for (double NoV : {0.1, 0.3, 0.5, 0.7, 0.9, 1.0}) {
        const glm::dvec3 V = N * NoV + T * std::sqrt(1.0 - NoV * NoV);
        const glm::dvec3 R = N * (2.0 * glm::dot(N, V)) - V;
        const glm::dvec2 AB = ref::dfgQuadrature(NoV, r, geometry, model);
        const double truth = luminance(ref::specularTruth(pixels, N, V, r, geometry, model));
        const double split = luminance(ref::prefilteredTruth(pixels, R, r, model)) * (AB.x + AB.y);
        out.push_back(
            {environment, nrm.name, r, NoV, truth, split, truth > 0.0 ? split / truth - 1.0 : 0.0});
      }
  }
  return out;
}

std::vector<FurnaceEntry> measureFurnace(IblLookupKernel& kernel, const ibl::Baker& baker,
                                         const ibl::BakeResult& white,
                                         const ref::BrdfModel& model) {
  std::vector<FurnaceEntry> out;
  std::vector<BrdfSample> samples;
  for (int ri = 0; ri <= 10; ++ri)
    for (double NoV : {0.05, 0.25, 0.5, 0.75, 1.0}) {
      const double r = ri / 10.0;
      BrdfSample s{};
      s.N = {0.0f, 0.0f, 1.0f, 0.0f};
      const double sin_v = std::sqrt(1.0 - NoV * NoV);
      s.V = {static_cast<float>(sin_v), 0.0f, static_cast<float>(NoV), 0.0f};
      s.L = s.N;
      s.color_roughness = {1.0f, 1.0f, 1.0f, static_cast<float>(r)};
      s.material = {1.0f, 1.0f, 1.0f, 0.0f};  // metal, no occlusion
      samples.push_back(s);
      const glm::dvec2 AB = ref::dfgQuadrature(glm::dot(glm::vec3(s.N), glm::vec3(s.V)), r,
                                               white.params.dfg_geometry, model);
      out.push_back({r, NoV, AB.x + AB.y, 0.0, 0.0});
    }
  const auto single = kernel.run(samples, white, baker, false);
  const auto compensated = kernel.run(samples, white, baker, true);
  for (size_t k = 0; k < out.size(); ++k) {
    out[k].gpu_single = single[k].ibl.x;
    out[k].gpu_compensated = compensated[k].ibl.x;
  }
  return out;
}

AccuracyThresholds loadAccuracyThresholds() {
  const auto path = gpu::shaderRoot() / "ibl/accuracy_thresholds.json";
  const auto j = parseJsonFile(path);
  const JsonReader r(j, path.string());
  r.requireObject({"about", "dfg_max_abs", "prefiltered_rms_rel", "irradiance_rms_rel",
                   "irradiance_max_rel", "split_sum_max_rel", "furnace_compensated_max_dev",
                   "furnace_single_max_abs", "dfg_oracle_max_sum_excess", "dfg_oracle_max_negative",
                   "dfg_oracle_smooth_sum_dev", "dfg_oracle_smooth_schlick_dev",
                   "dfg_oracle_karis_mean", "dfg_oracle_karis_max"});
  AccuracyThresholds t;
  t.dfg_max_abs = r["dfg_max_abs"].number(0.0, 1.0);
  t.prefiltered_rms_rel = r["prefiltered_rms_rel"].number(0.0, 10.0);
  t.irradiance_rms_rel = r["irradiance_rms_rel"].number(0.0, 10.0);
  t.irradiance_max_rel = r["irradiance_max_rel"].number(0.0, 10.0);
  t.split_sum_max_rel = r["split_sum_max_rel"].number(0.0, 10.0);
  t.furnace_compensated_max_dev = r["furnace_compensated_max_dev"].number(0.0, 1.0);
  t.furnace_single_max_abs = r["furnace_single_max_abs"].number(0.0, 1.0);
  auto& o = t.dfg_oracles;
  o.max_sum_excess = r["dfg_oracle_max_sum_excess"].number(0.0, 1.0);
  o.max_negative = r["dfg_oracle_max_negative"].number(0.0, 1.0);
  o.smooth_sum_dev = r["dfg_oracle_smooth_sum_dev"].number(0.0, 1.0);
  o.smooth_schlick_dev = r["dfg_oracle_smooth_schlick_dev"].number(0.0, 1.0);
  o.karis_mean = r["dfg_oracle_karis_mean"].number(0.0, 1.0);
  o.karis_max = r["dfg_oracle_karis_max"].number(0.0, 1.0);
  return t;
}

}  // namespace pbrcheck::check
