// Properties every split-sum DFG table must have, measured on the GPU's table: accuracy
// measurements of the IBL stage with thresholds in ibl/accuracy_thresholds.json.
//   A + B <= 1 (a white surface reflects at most what it receives: measured as the excess over 1,
//   which the GPU's fp32 estimate may have) and A, B >= 0;
//   at the smallest roughness A + B -> 1 and A -> 1 - (1 - NoV)^5 (Schlick's Fresnel of a mirror);
//   Karis 2014's mobile fit agrees to its own accuracy (it strays by up to 0.18 at high
//   roughness: tests/dfg_test.cpp).
#pragma once

#include <vector>

#include "check/stage.h"
#include "io/image_io.h"

namespace pbrcheck::check {

struct DfgOracleThresholds {
  double max_sum_excess = 0.0;      // max A + B - 1
  double max_negative = 0.0;        // max(0, -min(A, B))
  double smooth_sum_dev = 0.0;      // max |A + B - 1| in the smoothest row
  double smooth_schlick_dev = 0.0;  // max |A - (1 - (1 - NoV)^5)| in the smoothest row
  double karis_mean = 0.0, karis_max = 0.0;
};

// `table` holds A and B in its first two channels, NoV along x, roughness along y (texel
// centres); the measurements are named "DFG table: ..." with `group` as their group.
std::vector<Measurement> dfgOracles(const Image& table, const DfgOracleThresholds& thresholds,
                                    const std::string& group = "");

}  // namespace pbrcheck::check
