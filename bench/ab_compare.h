// `pbrcheck bench --ab OLD NEW` (issue 12, item 1): two shaders timed in one process, frame cases
// of the matrix (bench/frame_benchmarks.h) one at a time. Both sides are compiled, baked and
// warmed up before any timing; then samples of A and B alternate pair by pair, in an order drawn
// at random per pair (a fixed seed), so that the machine's drift hits both sides of a pair alike
// and cancels in the ratio B/A (bench/paired_ratio.h). Pairs are added sequentially: after
// `min_pairs`, every `check_every` pairs, the run of a case stops once its interval of the median
// ratio decides (wholly above 1 + min_change, wholly below 1 - min_change, or wholly within
// [1 - min_change, 1 + min_change]) or its share of `max_seconds` is spent. Each side is rendered
// by several renderers (`instances`), a pair drawing one of each at random.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/ab_side.h"
#include "bench/frame_benchmarks.h"
#include "bench/frame_clock.h"
#include "bench/median_interval.h"
#include "bench/paired_ratio.h"
#include "bench/stray_renderers.h"
#include "util/progress.h"

namespace pbrcheck::bench {

struct AbOptions {
  double min_change = 0.02;  // the smallest relative change that counts
  double confidence = 0.95;
  double max_seconds = 60.0;  // the time budget of the whole comparison, timing only
  int min_pairs = 20, max_pairs = 2000, check_every = 10;
  double sample_ms = 20.0;     // a sample: frames back to back until about this long, per side
  std::optional<Clock> clock;  // std::nullopt: defaultClock of the renderer
  uint64_t seed = 20261217;
  int bake_size = 256;
  int instances = 3;  // renderers per side, each pair drawing one of each at random
};

// How steady a clock was over a case: the coefficient of variation of each side's per-frame
// times, and the standard deviation of the paired log ratios (what the interval's width follows).
struct ClockSpread {
  double cv_a = NAN, cv_b = NAN, log_ratio_sd = NAN;
};

enum class AbStop { kDecided, kTimeBudget, kPairLimit };
const char* describe(AbStop s);

struct AbCaseResult {
  std::string name;
  int pairs = 0, frames_per_sample = 1;
  MedianInterval a_ms, b_ms;  // per frame, by the deciding clock
  RatioInterval ratio;        // B / A
  Change verdict = Change::kNone;
  AbStop stop = AbStop::kTimeBudget;
  double seconds = 0.0;
  std::array<ClockSpread, 3> spread;  // indexed by Clock
  // Renderers per side, and how far apart a side's ran: max / min - 1 of their medians.
  int instances = 1;
  double instance_spread_a = NAN, instance_spread_b = NAN;
  int replaced = 0;  // renderers made again for running apart from their twins
  int retired = 0;   // strays no longer drawn once the case's replacements were spent
  // The smallest change this case could have flagged: min_change plus the interval's larger
  // relative half-width (infinite while unbounded).
  double detectable_change = INFINITY;
};

struct AbResult {
  Clock clock = Clock::kCpu;
  bool clock_chosen = false;  // by --clock rather than for the renderer
  double min_change = 0.0, confidence = 0.0;
  std::vector<AbCaseResult> cases;
  int regressions() const;
  int improvements() const;
};

// Needs a current GL context. ShaderError for a side that does not compile, InputError for a
// side's bad file.
AbResult runAb(const AbSide& a, const AbSide& b, const std::vector<FrameCase>& cases,
               const gpu::GpuInfo& gpu, const AbOptions& options, util::Progress& progress);

void printAb(std::ostream& out, const AbSide& a, const AbSide& b, const AbResult& r);
nlohmann::json toJson(const AbSide& a, const AbSide& b, const AbResult& r);

}  // namespace pbrcheck::bench
