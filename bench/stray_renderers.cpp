#include "bench/stray_renderers.h"

#include <cmath>

#include "bench/compare.h"

namespace pbrcheck::bench {

int strayInstance(const std::vector<Pair>& pairs, size_t instances, Clock clock, bool b_side) {
  std::vector<double> m(instances, NAN);
  for (size_t i = 0; i < instances; ++i) {
    std::vector<double> own;
    for (const Pair& p : pairs)
      if ((b_side ? p.ib : p.ia) == i) own.push_back(std::log(p.b[clock] / p.a[clock]));
    if (own.size() >= 5) m[i] = median(own);
  }
  // A slower A lowers b / a; a slower B raises it.
  const auto slowness = [&](size_t i) { return b_side ? m[i] : -m[i]; };
  int slowest = -1, fastest = -1;
  for (size_t i = 0; i < instances; ++i) {
    if (!std::isfinite(m[i])) continue;
    if (slowest < 0 || slowness(i) > slowness(size_t(slowest))) slowest = static_cast<int>(i);
    if (fastest < 0 || slowness(i) < slowness(size_t(fastest))) fastest = static_cast<int>(i);
  }
  if (slowest < 0 || slowest == fastest) return -1;
  return std::abs(m[size_t(slowest)] - m[size_t(fastest)]) > kApart ? slowest : -1;
}

StrayDecision strayDecision(const std::vector<Pair>& pairs, size_t instances, size_t live,
                            int replaced, Clock clock, bool b_side) {
  const int i = strayInstance(pairs, instances, clock, b_side);
  if (i < 0) return {};
  if (replaced < 2 * static_cast<int>(instances)) return {StrayAction::kReplace, i};
  if (live >= 2) return {StrayAction::kRetire, i};
  return {};
}

void dropPairsOf(std::vector<Pair>& pairs, size_t instance, bool b_side) {
  std::erase_if(pairs, [&](const Pair& p) { return (b_side ? p.ib : p.ia) == instance; });
}

}  // namespace pbrcheck::bench
