// Accuracy of the real-time IBL against ground truth: measurements, each with a regression
// threshold, never mixed with the equivalence checks. The ground truth integrates the input image
// exactly over its pixels (reference/environment_integrals.h) or by deterministic quadrature.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "check/dfg_oracles.h"
#include "ibl/bake.h"
#include "io/image_io.h"
#include "reference/brdf_model.h"

namespace pbrcheck::check {

struct ErrorSummary {
  double max = 0.0, rms = 0.0, mean = 0.0;
  int64_t count = 0;
  std::string worst_where;
  double worst_value = 0.0, worst_truth = 0.0;
};

struct LevelAccuracy {
  int level = 0;
  double roughness = 0.0;
  ErrorSummary relative;  // |gpu - truth| / truth, per channel, over the texels measured
};

// The bake at its own parameters against the truth of its input.
struct BakeAccuracy {
  std::string environment;
  ErrorSummary dfg;  // |A - A_truth| and |B - B_truth| (absolute)
  std::vector<LevelAccuracy> prefiltered;
  ErrorSummary irradiance;     // relative, the GPU's irradiance cube
  ErrorSummary irradiance_sh;  // relative, 3-band spherical harmonics of the same image
};

struct AccuracyOptions {
  int texels_per_axis = 5;  // texels measured per face and axis, evenly spaced, edges included
};

BakeAccuracy measureBake(const ibl::BakeResult& bake, const Image& equirect,
                         const std::string& environment, const ref::BrdfModel& model,
                         const AccuracyOptions& options = {});

// The split-sum approximation itself: prefiltered(R) (A + B) against the full integral of a white
// metal's specular lobe, both in double over the same image.
struct SplitSumEntry {
  std::string environment, normal;
  double roughness = 0.0, NoV = 0.0;
  double truth = 0.0, split = 0.0, relative_error = 0.0;  // luminance-weighted (Rec. 709)
};
std::vector<SplitSumEntry> measureSplitSum(const Image& equirect, const std::string& environment,
                                           ref::DfgGeometry geometry, const ref::BrdfModel& model);

// The white furnace: the directional albedo E(mu) = A + B of a white metal by quadrature
// (single scattering), and what the GPU's computeIBL returns for a white metal in the baked
// white furnace, without and with energy compensation.
struct FurnaceEntry {
  double roughness = 0.0, NoV = 0.0;
  double albedo = 0.0;           // E(mu) by quadrature
  double gpu_single = 0.0;       // computeIBL, no compensation
  double gpu_compensated = 0.0;  // computeIBL with 1 + f0 (1 / (A + B) - 1)
};

class IblLookupKernel;
// `white` is a bake of builtin:white by `baker` (whose buffer is still on the GPU).
std::vector<FurnaceEntry> measureFurnace(IblLookupKernel& kernel, const ibl::Baker& baker,
                                         const ibl::BakeResult& white, const ref::BrdfModel& model);

// Regression thresholds (ibl/accuracy_thresholds.json): a measurement above one fails.
struct AccuracyThresholds {
  double dfg_max_abs = 0.0;
  double prefiltered_rms_rel = 0.0;
  double irradiance_rms_rel = 0.0;
  double irradiance_max_rel = 0.0;
  double split_sum_max_rel = 0.0;
  double furnace_compensated_max_dev = 0.0;
  double furnace_single_max_abs = 0.0;  // GPU against the quadrature albedo
  DfgOracleThresholds dfg_oracles;
};
AccuracyThresholds loadAccuracyThresholds();

}  // namespace pbrcheck::check
