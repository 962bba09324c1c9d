// The renderers of one side of `bench --ab` that run apart from their twins (docs/BENCHMARKS.md,
// "Renderers"): a renderer that drew a bad place in memory runs slower for its whole life, and a
// bad place only adds time, so the fastest twin is the truest. What the run does about the slowest
// renderer of a side, from the pairs alone.
#pragma once

#include <cstddef>
#include <vector>

#include "bench/frame_clock.h"

namespace pbrcheck::bench {

// One pair: the renderers it drew (indices into each side's instances) and both sides' per-frame
// times by every clock.
struct Pair {
  size_t ia, ib;
  FrameTimes a, b;
};

// How far (in log B/A) a side's slowest renderer may run behind its fastest.
inline constexpr double kApart = 0.04;

// The slowest renderer of a side (by the median log ratio of its pairs: the lowest for A, the
// highest for B) when it is more than kApart from the fastest, each over at least 5 pairs: its
// index, or -1. Slow twins in the majority are found one by one.
int strayInstance(const std::vector<Pair>& pairs, size_t instances, Clock clock, bool b_side);

// What to do about a side's stray: make it again while the case has replacements left (at most 2
// per instance, `replaced` so far over both sides), then retire it (draw it no more) while the
// side has another renderer to draw (`live`); its pairs are dropped either way.
enum class StrayAction { kNone, kReplace, kRetire };
struct StrayDecision {
  StrayAction action = StrayAction::kNone;
  int instance = -1;
};
StrayDecision strayDecision(const std::vector<Pair>& pairs, size_t instances, size_t live,
                            int replaced, Clock clock, bool b_side);

// Removes the pairs that drew `instance` on the given side.
void dropPairsOf(std::vector<Pair>& pairs, size_t instance, bool b_side);

}  // namespace pbrcheck::bench
