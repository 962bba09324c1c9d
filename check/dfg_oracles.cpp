#include "check/dfg_oracles.h"

#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "reference/environment_integrals.h"

namespace pbrcheck::check {
namespace {

std::string texel(int x, int y) {
  return "texel (" + std::to_string(x) + ", " + std::to_string(y) + ")";
}

// The largest value seen and where.
struct Largest {
  double value = -INFINITY;
  std::string where;
  void see(double v, int x, int y) {
    if (v > value) {
      value = v;
      where = texel(x, y);
    }
  }
};

}  // namespace

std::vector<Measurement> dfgOracles(const Image& lut, const DfgOracleThresholds& t,
                                    const std::string& group) {
  Largest sum, negative, smooth_sum, smooth_schlick, karis;
  double karis_total = 0.0;
  int karis_count = 0;
  for (int y = 0; y < lut.height; ++y)
    for (int x = 0; x < lut.width; ++x) {
      const double A = lut.at(x, y, 0), B = lut.at(x, y, 1);
      const double NoV = (x + 0.5) / lut.width, roughness = (y + 0.5) / lut.height;
      sum.see(A + B, x, y);
      negative.see(std::max(0.0, -std::min(A, B)), x, y);
      if (y == 0) {
        smooth_sum.see(std::abs(A + B - 1.0), x, y);
        smooth_schlick.see(std::abs(A - (1.0 - std::pow(1.0 - NoV, 5.0))), x, y);
      }
      if (roughness >= 0.1 && NoV >= 0.1) {
        const glm::dvec2 fit = ref::dfgKarisMobileFit(NoV, roughness);
        const double d = std::max(std::abs(A - fit.x), std::abs(B - fit.y));
        karis.see(d, x, y);
        karis_total += d;
        ++karis_count;
      }
    }
  char smooth[64];
  std::snprintf(smooth, sizeof smooth, "at roughness %.3g (the smoothest row)",
                0.5 / std::max(lut.height, 1));
  return {
      {group, "DFG table: max A + B - 1 (energy: A + B at most 1)", sum.value - 1.0,
       t.max_sum_excess, sum.where},
      {group, "DFG table: largest negative A or B", negative.value, t.max_negative, negative.where},
      {group, std::string("DFG table: max |A + B - 1| ") + smooth, smooth_sum.value,
       t.smooth_sum_dev, smooth_sum.where},
      {group, std::string("DFG table: max |A - (1 - (1 - NoV)^5)| ") + smooth, smooth_schlick.value,
       t.smooth_schlick_dev, smooth_schlick.where},
      {group, "DFG table: mean |table - Karis 2014 mobile fit| (roughness, NoV >= 0.1)",
       karis_count ? karis_total / karis_count : INFINITY, t.karis_mean, ""},
      {group, "DFG table: max |table - Karis 2014 mobile fit| (the fit strays by up to 0.18)",
       karis.value, t.karis_max, karis.where},
  };
}

}  // namespace pbrcheck::check
