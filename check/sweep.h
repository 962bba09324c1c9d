// A material and direction sweep: its JSON description (with a built-in default) and the
// deterministic generator of BrdfSamples from it. Inputs are drawn in double, rounded to float
// once, and the same floats are fed to the GPU and to the reference.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "check/brdf_sample.h"

namespace pbrcheck::check {

// A scalar: uniform in [min, max], or log-uniform in [log_min, log_max] with probability
// log_fraction, or one of `exact` with probability exact_fraction.
struct ScalarSpec {
  double min = 0.0, max = 1.0;
  double log_fraction = 0.0, log_min = 1e-4, log_max = 1e-1;
  std::vector<double> exact;
  double exact_fraction = 0.0;
};

struct DirectionSpec {
  // Of V and of L: the fraction within grazing_max of the horizon (cos theta log-uniform in
  // [1e-6, grazing_max]) and the fraction below it (cos theta uniform in [-1, 0)).
  double grazing_fraction = 0.1;
  double grazing_max = 1e-2;
  double light_below_fraction = 0.15;
  double view_below_fraction = 0.03;
  // Axis-aligned configurations with exact dot products (NoH = 1, NoL = 0, L = -V, ...).
  double special_fraction = 0.02;
};

struct SweepSpec {
  uint64_t seed = 20261213;
  int64_t count = 100000;  // configurations; every term is evaluated on each
  ScalarSpec roughness, metalness, base_color, ambient_occlusion, light_distance, light_range,
      light_intensity;
  DirectionSpec directions;
  double position_extent = 10.0;  // P uniform in [-extent, extent]^3
};

SweepSpec defaultSweep();
std::string defaultSweepJson();  // the default, as a file a user can start from

// Strict parse: unknown keys, wrong types and out-of-range values are InputErrors naming the
// JSON path. Keys that are absent keep their defaults.
SweepSpec parseSweep(const std::string& json_text, const std::string& file_name);
SweepSpec loadSweep(const std::filesystem::path& path);

std::string toJson(const SweepSpec& spec);

// Sample `index` of the sweep: a pure function of (spec, index).
BrdfSample generateSample(const SweepSpec& spec, int64_t index);
std::vector<BrdfSample> generateSamples(const SweepSpec& spec, int64_t first, int64_t count);
// The same into `out`, whose memory is reused from one batch to the next.
void generateSamples(const SweepSpec& spec, int64_t first, int64_t count,
                     std::vector<BrdfSample>& out);

}  // namespace pbrcheck::check
