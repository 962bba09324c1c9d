#include "check/sweep.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <pcg_random.hpp>

#include <tbb/parallel_for.h>

#include "io/files.h"
#include "io/json_reader.h"

namespace pbrcheck::check {
namespace {

using nlohmann::json;

// Each sample draws from its own PCG stream (O'Neill 2014): the sweep seed selects the state, the
// sample index the stream, so that any sample can be regenerated alone and batches drawn in any
// order. PCG's output sequence is fixed by its definition; the conversion to [0, 1) is ours
// (std::uniform_real_distribution differs between standard libraries).
class Random {
 public:
  Random(uint64_t seed, uint64_t index) : engine_(seed, index) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  double logUniform(double a, double b) { return std::exp(uniform(std::log(a), std::log(b))); }
  size_t index(size_t n) { return static_cast<size_t>(uniform() * static_cast<double>(n)) % n; }

 private:
  pcg64 engine_;
};

double draw(const ScalarSpec& s, Random& rng) {
  const double u = rng.uniform();
  if (u < s.exact_fraction && !s.exact.empty()) return s.exact[rng.index(s.exact.size())];
  if (u < s.exact_fraction + s.log_fraction) return rng.logUniform(s.log_min, s.log_max);
  return rng.uniform(s.min, s.max);
}

// cos(theta) of V or L: grazing, below the horizon, or uniform over the upper hemisphere's
// solid angle.
double drawCosTheta(const DirectionSpec& d, double below_fraction, Random& rng) {
  const double u = rng.uniform();
  if (u < below_fraction) return -rng.uniform();  // [-1, 0)
  if (u < below_fraction + d.grazing_fraction) return rng.logUniform(1e-6, d.grazing_max);
  return 1.0 - rng.uniform();  // (0, 1]
}

glm::dvec3 uniformSphere(Random& rng) {
  const double z = 1.0 - 2.0 * rng.uniform();
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = 2.0 * std::numbers::pi * rng.uniform();
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// Orthonormal basis around n: Duff et al. 2017, "Building an Orthonormal Basis, Revisited".
void basis(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  t = {1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

glm::dvec3 direction(const glm::dvec3& n, double cos_theta, double phi) {
  glm::dvec3 t, b;
  basis(n, t, b);
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  return glm::normalize(t * (sin_theta * std::cos(phi)) + b * (sin_theta * std::sin(phi)) +
                        n * cos_theta);
}

// Configurations with exact dot products, in the frame N = +z: (V, L).
constexpr std::array<std::array<double, 6>, 10> kSpecial = {{
    {0, 0, 1, 0, 0, 1},            // V = L = N: NoH = NoL = NoV = LoH = 1
    {0, 0, 1, 1, 0, 0},            // light exactly on the horizon: NoL = 0
    {0, 0, 1, 0, 0, -1},           // L = -V: V + L = 0
    {1, 0, 0, 0, 0, 1},            // view exactly on the horizon: NoV = 0
    {1, 0, 0, 1, 0, 0},            // both on the horizon, L = V
    {0.6, 0, 0.8, -0.6, 0, 0.8},   // mirror configuration: H = N
    {0.6, 0, 0.8, 0.6, 0, 0.8},    // retro-reflection: L = V
    {0, 0.6, 0.8, 0, -0.6, -0.8},  // L = -V off the normal
    {0.6, 0, 0.8, 0, 0, -1},       // light straight below
    {0, 0, -1, 0, 0, 1},           // viewed from below
}};

// The six axis-aligned normals, as exact permutations and sign flips of (x, y, z).
glm::dvec3 axisFrame(int axis, const glm::dvec3& v) {
  switch (axis) {
    case 0:
      return {v.x, v.y, v.z};  // N = +z
    case 1:
      return {v.x, v.y, -v.z};  // N = -z
    case 2:
      return {v.z, v.x, v.y};  // N = +x
    case 3:
      return {-v.z, v.x, v.y};  // N = -x
    case 4:
      return {v.y, v.z, v.x};  // N = +y
    default:
      return {v.y, -v.z, v.x};  // N = -y
  }
}

glm::vec4 toFloat4(const glm::dvec3& v, double w = 0.0) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z),
          static_cast<float>(w)};
}

// --- JSON -------------------------------------------------------------------------------------

json toJson(const ScalarSpec& s) {
  return json{{"min", s.min},
              {"max", s.max},
              {"log_fraction", s.log_fraction},
              {"log_min", s.log_min},
              {"log_max", s.log_max},
              {"exact", s.exact},
              {"exact_fraction", s.exact_fraction}};
}

ScalarSpec readScalar(const JsonReader& r, ScalarSpec s, double lo, double hi) {
  r.requireObject({"min", "max", "log_fraction", "log_min", "log_max", "exact", "exact_fraction"});
  if (auto v = r.optional("min")) s.min = v->number(lo, hi);
  if (auto v = r.optional("max")) s.max = v->number(lo, hi);
  if (s.min > s.max)
    r.fail("min (" + std::to_string(s.min) + ") is above max (" + std::to_string(s.max) + ")");
  if (auto v = r.optional("log_fraction")) s.log_fraction = v->number(0.0, 1.0);
  if (auto v = r.optional("log_min")) s.log_min = v->number(std::max(lo, 1e-300), hi);
  if (auto v = r.optional("log_max")) s.log_max = v->number(std::max(lo, 1e-300), hi);
  if (s.log_min <= 0.0) r.fail("log_min must be positive");
  if (s.log_min > s.log_max) r.fail("log_min is above log_max");
  if (auto v = r.optional("exact")) {
    s.exact.clear();
    for (size_t i = 0; i < v->arraySize(); ++i) s.exact.push_back(v->at(i).number(lo, hi));
  }
  if (auto v = r.optional("exact_fraction")) s.exact_fraction = v->number(0.0, 1.0);
  if (s.exact_fraction + s.log_fraction > 1.0) r.fail("exact_fraction + log_fraction exceeds 1");
  if (s.exact_fraction > 0.0 && s.exact.empty()) r.fail("exact_fraction > 0 but exact is empty");
  return s;
}

}  // namespace

SweepSpec defaultSweep() {
  SweepSpec s;
  // Roughness: uniform over [0, 1], 30% log-uniform in the near-singular region [1e-4, 0.1],
  // and the exact values 0, the clamp 0.045, 0.5 and 1.
  s.roughness = {0.0, 1.0, 0.3, 1e-4, 0.1, {0.0, 0.045, 0.5, 1.0}, 0.05};
  s.metalness = {0.0, 1.0, 0.0, 1e-4, 0.1, {0.0, 1.0}, 0.5};
  s.base_color = {0.0, 1.0, 0.0, 1e-4, 0.1, {0.0, 1.0}, 0.1};
  s.ambient_occlusion = {0.0, 1.0, 0.0, 1e-4, 0.1, {1.0}, 0.3};
  s.light_distance = {1e-3, 30.0, 1.0, 1e-3, 30.0, {}, 0.0};  // log-uniform
  s.light_range = {0.5, 20.0, 0.0, 1e-4, 0.1, {}, 0.0};
  s.light_intensity = {1e-2, 1e3, 1.0, 1e-2, 1e3, {}, 0.0};  // log-uniform
  return s;
}

std::string toJson(const SweepSpec& s) {
  json j{{"seed", s.seed},
         {"count", s.count},
         {"roughness", toJson(s.roughness)},
         {"metalness", toJson(s.metalness)},
         {"base_color", toJson(s.base_color)},
         {"ambient_occlusion", toJson(s.ambient_occlusion)},
         {"directions",
          {{"grazing_fraction", s.directions.grazing_fraction},
           {"grazing_max", s.directions.grazing_max},
           {"light_below_fraction", s.directions.light_below_fraction},
           {"view_below_fraction", s.directions.view_below_fraction},
           {"special_fraction", s.directions.special_fraction}}},
         {"light",
          {{"distance", toJson(s.light_distance)},
           {"range", toJson(s.light_range)},
           {"intensity", toJson(s.light_intensity)}}},
         {"position_extent", s.position_extent}};
  return j.dump(2) + "\n";
}

std::string defaultSweepJson() { return toJson(defaultSweep()); }

SweepSpec parseSweep(const std::string& text, const std::string& file) {
  const json j = parseJson(text, file);
  const JsonReader r(j, file);
  r.requireObject({"seed", "count", "roughness", "metalness", "base_color", "ambient_occlusion",
                   "directions", "light", "position_extent"});
  SweepSpec s = defaultSweep();
  if (auto v = r.optional("seed")) s.seed = static_cast<uint64_t>(v->integer(0, INT64_MAX));
  if (auto v = r.optional("count")) s.count = v->integer(1, 100'000'000);
  if (auto v = r.optional("roughness")) s.roughness = readScalar(*v, s.roughness, 0.0, 1.0);
  if (auto v = r.optional("metalness")) s.metalness = readScalar(*v, s.metalness, 0.0, 1.0);
  if (auto v = r.optional("base_color")) s.base_color = readScalar(*v, s.base_color, 0.0, 1.0);
  if (auto v = r.optional("ambient_occlusion"))
    s.ambient_occlusion = readScalar(*v, s.ambient_occlusion, 0.0, 1.0);
  if (auto d = r.optional("directions")) {
    d->requireObject({"grazing_fraction", "grazing_max", "light_below_fraction",
                      "view_below_fraction", "special_fraction"});
    auto& o = s.directions;
    if (auto v = d->optional("grazing_fraction")) o.grazing_fraction = v->number(0.0, 1.0);
    if (auto v = d->optional("grazing_max")) o.grazing_max = v->number(1e-6, 1.0);
    if (auto v = d->optional("light_below_fraction")) o.light_below_fraction = v->number(0.0, 1.0);
    if (auto v = d->optional("view_below_fraction")) o.view_below_fraction = v->number(0.0, 1.0);
    if (auto v = d->optional("special_fraction")) o.special_fraction = v->number(0.0, 1.0);
    if (o.grazing_fraction + o.light_below_fraction > 1.0 ||
        o.grazing_fraction + o.view_below_fraction > 1.0)
      d->fail("grazing_fraction plus a below-horizon fraction exceeds 1");
  }
  if (auto l = r.optional("light")) {
    l->requireObject({"distance", "range", "intensity"});
    if (auto v = l->optional("distance"))
      s.light_distance = readScalar(*v, s.light_distance, 1e-6, 1e6);
    if (auto v = l->optional("range")) s.light_range = readScalar(*v, s.light_range, 1e-6, 1e6);
    if (auto v = l->optional("intensity"))
      s.light_intensity = readScalar(*v, s.light_intensity, 0.0, 1e9);
  }
  if (auto v = r.optional("position_extent")) s.position_extent = v->number(0.0, 1e4);
  return s;
}

SweepSpec loadSweep(const std::filesystem::path& path) {
  return parseSweep(readTextFile(path), path.string());
}

BrdfSample generateSample(const SweepSpec& spec, int64_t index) {
  Random rng(spec.seed, static_cast<uint64_t>(index));
  const auto& d = spec.directions;
  {
    glm::dvec3 N, V, L;
    if (rng.uniform() < d.special_fraction) {
      const auto& c = kSpecial[rng.index(kSpecial.size())];
      const int axis = static_cast<int>(rng.index(6));
      N = axisFrame(axis, {0, 0, 1});
      V = axisFrame(axis, {c[0], c[1], c[2]});
      L = axisFrame(axis, {c[3], c[4], c[5]});
    } else {
      N = uniformSphere(rng);
      V = direction(N, drawCosTheta(d, d.view_below_fraction, rng),
                    2.0 * std::numbers::pi * rng.uniform());
      L = direction(N, drawCosTheta(d, d.light_below_fraction, rng),
                    2.0 * std::numbers::pi * rng.uniform());
    }
    BrdfSample s{};
    s.N = toFloat4(N);
    s.V = toFloat4(V);
    s.L = toFloat4(L);
    const glm::dvec3 color{draw(spec.base_color, rng), draw(spec.base_color, rng),
                           draw(spec.base_color, rng)};
    s.color_roughness = toFloat4(color, draw(spec.roughness, rng));
    s.material = {static_cast<float>(draw(spec.metalness, rng)),
                  static_cast<float>(draw(spec.ambient_occlusion, rng)), 1.0f, 0.0f};
    const double e = spec.position_extent;
    const glm::dvec3 P{rng.uniform(-e, e), rng.uniform(-e, e), rng.uniform(-e, e)};
    s.P = toFloat4(P);
    const double distance = draw(spec.light_distance, rng);
    s.light_position_range = toFloat4(P + L * distance, draw(spec.light_range, rng));
    const glm::dvec3 light_color{rng.uniform(), rng.uniform(), rng.uniform()};
    s.light_color_intensity = toFloat4(light_color, draw(spec.light_intensity, rng));
    return s;
  }
}

void generateSamples(const SweepSpec& spec, int64_t first, int64_t count,
                     std::vector<BrdfSample>& out) {
  out.resize(static_cast<size_t>(count));
  tbb::parallel_for(int64_t{0}, count, [&](int64_t k) {
    out[static_cast<size_t>(k)] = generateSample(spec, first + k);
  });
}

std::vector<BrdfSample> generateSamples(const SweepSpec& spec, int64_t first, int64_t count) {
  std::vector<BrdfSample> samples;
  generateSamples(spec, first, count, samples);
  return samples;
}

}  // namespace pbrcheck::check
