#include "bench/ab_compare.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <random>

#include "io/error.h"

namespace pbrcheck::bench {
namespace {

using Seconds = std::chrono::duration<double>;
using SteadyClock = std::chrono::steady_clock;

// Renderers of one side per tessellation, kept over the cases: each bakes its environment once. Two
// renderers of one shader can differ by tens of percent for the whole of their life on llvmpipe
// (where their memory landed: measured, docs/BENCHMARKS.md), so each pair draws its two renderers
// at random among a side's instances and the median over pairs is that of the typical instance, not
// of whichever one the run happened to make.
class SideRenderers {
 public:
  SideRenderers(const AbSide& side, int bake_size) : side_(side), bake_size_(bake_size) {}
  // Instance `i` for case `c`, made on first use.
  render::Renderer& instance(const FrameCase& c, int i) {
    auto& all = renderers_[c.segments];
    while (static_cast<int>(all.size()) <= i) all.push_back(make(c));
    return prepared(*all[static_cast<size_t>(i)], c);
  }
  // Instance `i` made again: the new one first, so that it does not take the old one's memory.
  render::Renderer& replace(const FrameCase& c, int i) {
    auto fresh = make(c);
    renderers_[c.segments][static_cast<size_t>(i)] = std::move(fresh);
    return prepared(*renderers_[c.segments][static_cast<size_t>(i)], c);
  }

 private:
  std::unique_ptr<render::Renderer> make(const FrameCase& c) const {
    render::RendererOptions ro = frameRendererOptions(bake_size_, side_.overrides);
    ro.bake_with_overrides = side_.kind != "mapping file";
    return std::make_unique<render::Renderer>(matrixScene(c.segments), ro);
  }
  static render::Renderer& prepared(render::Renderer& r, const FrameCase& c) {
    if (c.segments == 0) r.setMaterialOverride(c.roughness, c.maps);
    r.setFrameSize(c.width, c.height);
    return r;
  }
  const AbSide& side_;
  int bake_size_;
  std::map<int, std::vector<std::unique_ptr<render::Renderer>>> renderers_;
};

// The instances of both sides, made in the order A0 B0 B1 A1 A2 B2 ...: the process's first
// renderer ran about 1% slower than the others in every run measured, and this order gives
// neither side the early ones.
void instancesOf(const FrameCase& c, SideRenderers& ra, SideRenderers& rb, int n,
                 std::vector<render::Renderer*>& as, std::vector<render::Renderer*>& bs) {
  for (int i = 0; i < n; ++i) {
    if (i % 2 == 0) {
      as.push_back(&ra.instance(c, i));
      bs.push_back(&rb.instance(c, i));
    } else {
      bs.push_back(&rb.instance(c, i));
      as.push_back(&ra.instance(c, i));
    }
  }
}

std::vector<double> timesOf(const std::vector<Pair>& pairs, Clock c, bool b_side) {
  std::vector<double> x;
  for (const Pair& p : pairs) x.push_back(b_side ? p.b[c] : p.a[c]);
  return x;
}

double coefficientOfVariation(const std::vector<double>& x) {
  if (x.size() < 2) return NAN;
  double mean = 0.0, m2 = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  for (double v : x) m2 += (v - mean) * (v - mean);
  return mean > 0.0 ? std::sqrt(m2 / static_cast<double>(x.size() - 1)) / mean : NAN;
}

ClockSpread spreadOf(const std::vector<double>& a, const std::vector<double>& b) {
  ClockSpread s{coefficientOfVariation(a), coefficientOfVariation(b), NAN};
  std::vector<double> logs;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i] > 0.0 && b[i] > 0.0) logs.push_back(std::log(b[i] / a[i]));
  if (logs.size() == a.size() && logs.size() >= 2) {
    double mean = 0.0, m2 = 0.0;
    for (double v : logs) mean += v;
    mean /= static_cast<double>(logs.size());
    for (double v : logs) m2 += (v - mean) * (v - mean);
    s.log_ratio_sd = std::sqrt(m2 / static_cast<double>(logs.size() - 1));
  }
  return s;
}

RatioInterval ratioOf(const std::vector<Pair>& pairs, Clock clock, double confidence) {
  for (const Pair& p : pairs)
    if (!(p.a[clock] > 0.0) || !(p.b[clock] > 0.0))
      throw InputError(std::string("--clock ") + name(clock) +
                       ": this renderer's clock gave a frame time of 0; choose another clock");
  return pairedRatio(timesOf(pairs, clock, false), timesOf(pairs, clock, true), confidence);
}

// Whether more pairs could change the verdict: the interval lies wholly above 1 + m, wholly
// below 1 - m, or wholly within [1 - m, 1 + m] (no change of m or more, shown).
bool decided(const RatioInterval& r, double m) {
  if (!r.bounded()) return false;
  return r.low > 1.0 + m || r.high < 1.0 - m || (r.low >= 1.0 - m && r.high <= 1.0 + m);
}

// Warm-up, the sides' instances alternating: the first frames of a variant compile its shaders
// (llvmpipe compiles a pipeline's variants lazily), size the targets and touch the textures. At
// least 5 frames an instance and half a second in all; then the frames a sample takes to last
// about `sample_ms` (one frame of the slowest instance or more).
int warmUp(const std::vector<render::Renderer*>& all, FrameTimer& timer, double sample_ms) {
  const auto t0 = SteadyClock::now();
  double ms = 0.0;
  for (int k = 0; k < 5 || Seconds(SteadyClock::now() - t0).count() < 0.5; ++k) {
    ms = 0.0;
    for (render::Renderer* r : all) ms = std::max(ms, timer.time(*r, 1)[Clock::kWall]);
    if (k >= 200) break;
  }
  return static_cast<int>(std::clamp(std::ceil(sample_ms / std::max(ms, 1e-3)), 1.0, 64.0));
}

// max / min - 1 of a side's renderers' median frame times (3 pairs or more each).
double instanceSpread(const std::vector<Pair>& pairs, size_t instances, Clock clock, bool b_side) {
  double lo = INFINITY, hi = 0.0;
  for (size_t i = 0; i < instances; ++i) {
    std::vector<double> x;
    for (const Pair& p : pairs)
      if ((b_side ? p.ib : p.ia) == i) x.push_back(b_side ? p.b[clock] : p.a[clock]);
    if (x.size() < 3) continue;
    lo = std::min(lo, median(x));
    hi = std::max(hi, median(x));
  }
  return hi > 0.0 && std::isfinite(lo) ? hi / lo - 1.0 : NAN;
}

// A side's renderers: each made (`side`, indexed as the pairs' ia or ib), and those a pair may
// draw (`live`: all of them until a stray is retired).
struct SideInstances {
  SideRenderers& renderers;
  std::vector<render::Renderer*> side;
  std::vector<size_t> live;
  bool b_side;
};

// A side's stray renderer (bench/stray_renderers.h) made again or retired, its pairs dropped; true
// when one was. Retiring matters where a place stays bad for every renderer made again: once, one
// of B's three ran 50% behind its twins to the end of an A/A run, and the Hodges-Lehmann estimate
// of that mixture of ratios, 1.20, called it REGRESSION.
bool handleStray(const FrameCase& c, std::vector<Pair>& pairs, SideInstances& s, Clock clock,
                 FrameTimer& timer, AbCaseResult& result) {
  const StrayDecision d =
      strayDecision(pairs, s.side.size(), s.live.size(), result.replaced, clock, s.b_side);
  if (d.action == StrayAction::kNone) return false;
  const auto i = static_cast<size_t>(d.instance);
  dropPairsOf(pairs, i, s.b_side);
  if (d.action == StrayAction::kRetire) {
    std::erase(s.live, i);
    ++result.retired;
    return true;
  }
  ++result.replaced;
  s.side[i] = &s.renderers.replace(c, d.instance);
  for (int k = 0; k < 5; ++k) timer.time(*s.side[i], 1);  // its warm-up
  return true;
}

void summarise(AbCaseResult& result, const std::vector<Pair>& pairs, size_t instances, Clock clock,
               const AbOptions& o) {
  result.pairs = static_cast<int>(pairs.size());
  result.ratio = ratioOf(pairs, clock, o.confidence);
  result.verdict = changeOf(result.ratio, o.min_change);
  result.a_ms = medianInterval(timesOf(pairs, clock, false), o.confidence);
  result.b_ms = medianInterval(timesOf(pairs, clock, true), o.confidence);
  for (Clock ck : kClocks)
    result.spread[static_cast<int>(ck)] =
        spreadOf(timesOf(pairs, ck, false), timesOf(pairs, ck, true));
  result.instances = static_cast<int>(instances);
  result.instance_spread_a = instanceSpread(pairs, instances, clock, false);
  result.instance_spread_b = instanceSpread(pairs, instances, clock, true);
  if (result.ratio.bounded()) {
    const double e = result.ratio.estimate;
    result.detectable_change =
        o.min_change + std::max(result.ratio.high / e - 1.0, 1.0 - result.ratio.low / e);
  }
}

AbCaseResult runCase(const FrameCase& c, SideRenderers& ra, SideRenderers& rb, Clock clock,
                     const AbOptions& o, double budget_s, util::Progress& progress) {
  AbCaseResult result;
  result.name = c.name;
  const auto t0 = SteadyClock::now();
  FrameTimer timer;
  SideInstances a{ra, {}, {}, false}, b{rb, {}, {}, true};
  instancesOf(c, ra, rb, o.instances, a.side, b.side);
  for (size_t i = 0; i < a.side.size(); ++i) a.live.push_back(i), b.live.push_back(i);
  std::vector<render::Renderer*> all = a.side;
  all.insert(all.end(), b.side.begin(), b.side.end());
  result.frames_per_sample = warmUp(all, timer, o.sample_ms);
  const int k = result.frames_per_sample;
  std::mt19937_64 rng(o.seed ^ std::hash<std::string>{}(c.name));
  std::vector<Pair> pairs;
  progress.start("bench --ab " + c.name, 0, false);
  std::FILE* trace = std::getenv("PBRCHECK_AB_TRACE")
                         ? std::fopen(std::getenv("PBRCHECK_AB_TRACE"), "w")
                         : nullptr;
  double last_elapsed = 0.0;
  for (int timed = 1;; ++timed) {
    Pair p{a.live[rng() % a.live.size()], b.live[rng() % b.live.size()], {}, {}};
    const bool a_first = (rng() & 1u) != 0;
    render::Renderer& ra_p = *a.side[p.ia];
    render::Renderer& rb_p = *b.side[p.ib];
    const FrameTimes first = timer.time(a_first ? ra_p : rb_p, k);
    const FrameTimes second = timer.time(a_first ? rb_p : ra_p, k);
    for (int i = 0; i < 3; ++i) {
      p.a.ms[i] = (a_first ? first : second).ms[i] / k;
      p.b.ms[i] = (a_first ? second : first).ms[i] / k;
    }
    pairs.push_back(p);
    if (trace)
      std::fprintf(trace, "%d %zu %zu %d %.4f %.4f %.4f %.4f\n", timed, p.ia, p.ib, a_first ? 1 : 0,
                   p.a[Clock::kCpu], p.b[Clock::kCpu], p.a[Clock::kWall], p.b[Clock::kWall]);
    progress.advance();
    const int n = static_cast<int>(pairs.size());
    const double elapsed = Seconds(SteadyClock::now() - t0).count();
    if (n >= o.min_pairs && timed % o.check_every == 0) {
      if (handleStray(c, pairs, a, clock, timer, result) ||
          handleStray(c, pairs, b, clock, timer, result))
        continue;
      if (decided(ratioOf(pairs, clock, o.confidence), o.min_change)) {
        result.stop = AbStop::kDecided;
        break;
      }
    }
    // Stop before the next pair would overrun the budget (a pair lasts about as long as the last).
    const double pair_s = elapsed - last_elapsed;
    last_elapsed = elapsed;
    if (elapsed + pair_s >= budget_s && n >= 6) {
      result.stop = AbStop::kTimeBudget;
      break;
    }
    if (timed >= o.max_pairs) {
      result.stop = AbStop::kPairLimit;
      break;
    }
  }
  progress.finish();
  if (trace) std::fclose(trace);
  result.seconds = Seconds(SteadyClock::now() - t0).count();
  summarise(result, pairs, a.side.size(), clock, o);
  return result;
}

}  // namespace

const char* describe(AbStop s) {
  switch (s) {
    case AbStop::kDecided:
      return "decided";
    case AbStop::kTimeBudget:
      return "time budget spent";
    case AbStop::kPairLimit:
      return "pair limit";
  }
  return "?";
}

int AbResult::regressions() const {
  int n = 0;
  for (const auto& c : cases) n += c.verdict == Change::kRegression;
  return n;
}
int AbResult::improvements() const {
  int n = 0;
  for (const auto& c : cases) n += c.verdict == Change::kImprovement;
  return n;
}

AbResult runAb(const AbSide& a, const AbSide& b, const std::vector<FrameCase>& cases,
               const gpu::GpuInfo& gpu, const AbOptions& o, util::Progress& progress) {
  AbResult r;
  r.clock = o.clock.value_or(defaultClock(gpu));
  r.clock_chosen = o.clock.has_value();
  r.min_change = o.min_change;
  r.confidence = o.confidence;
  const auto t0 = SteadyClock::now();
  SideRenderers ra(a, o.bake_size), rb(b, o.bake_size);
  for (size_t i = 0; i < cases.size(); ++i) {
    const double left = o.max_seconds - Seconds(SteadyClock::now() - t0).count();
    const double budget = left / static_cast<double>(cases.size() - i);
    r.cases.push_back(runCase(cases[i], ra, rb, r.clock, o, budget, progress));
  }
  return r;
}

}  // namespace pbrcheck::bench
