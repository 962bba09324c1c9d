// The terminal table and the JSON of `bench --ab` (bench/ab_compare.h).
#include <cmath>
#include <cstdio>

#include "bench/ab_compare.h"

namespace pbrcheck::bench {
namespace {

const char* verdictName(Change c) {
  switch (c) {
    case Change::kRegression:
      return "REGRESSION";
    case Change::kImprovement:
      return "IMPROVEMENT";
    case Change::kNone:
      return "no change";
  }
  return "?";
}

std::string msWithInterval(const MedianInterval& m) {
  char s[96];
  if (m.bounded())
    std::snprintf(s, sizeof s, "%.3f [%.3f, %.3f]", m.median, m.low, m.high);
  else
    std::snprintf(s, sizeof s, "%.3f [too few]", m.median);
  return s;
}

std::string percent(double x) {
  char s[32];
  std::snprintf(s, sizeof s, std::isfinite(x) ? "%.1f%%" : "unbounded", 100.0 * x);
  return s;
}

nlohmann::json intervalJson(const MedianInterval& m) {
  return {{"median", m.median},
          {"low", m.bounded() ? nlohmann::json(m.low) : nlohmann::json()},
          {"high", m.bounded() ? nlohmann::json(m.high) : nlohmann::json()},
          {"n", m.n},
          {"confidence", m.confidence}};
}

nlohmann::json finiteOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nullptr; }

}  // namespace

void printAb(std::ostream& out, const AbSide& a, const AbSide& b, const AbResult& r) {
  out << "A: " << a.argument << " (" << a.kind << ")\nB: " << b.argument << " (" << b.kind
      << ")\nClock: " << name(r.clock) << ", " << describe(r.clock)
      << (r.clock_chosen ? " (--clock)" : " (the default for this renderer)") << "\n";
  out << "B/A is the Hodges-Lehmann estimate of the median paired ratio with its "
      << 100.0 * r.confidence << "% Wilcoxon signed-rank interval; a change counts beyond "
      << percent(r.min_change) << ".\n\n";
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %5s %-27s %-27s %-25s %s\n", "case", "pairs",
                "A ms/frame [interval]", "B ms/frame [interval]", "B/A [interval]", "verdict");
  out << line;
  for (const auto& c : r.cases) {
    char ratio[64];
    if (c.ratio.bounded())
      std::snprintf(ratio, sizeof ratio, "%.4f [%.4f, %.4f]", c.ratio.estimate, c.ratio.low,
                    c.ratio.high);
    else
      std::snprintf(ratio, sizeof ratio, "%.4f [too few pairs]", c.ratio.estimate);
    std::snprintf(line, sizeof line, "%-28s %5d %-27s %-27s %-25s %s\n", c.name.c_str(), c.pairs,
                  msWithInterval(c.a_ms).c_str(), msWithInterval(c.b_ms).c_str(), ratio,
                  verdictName(c.verdict));
    out << line;
  }
  out << "\n";
  for (const auto& c : r.cases) {
    out << c.name << ": " << c.pairs << " pairs of " << c.frames_per_sample << " frame"
        << (c.frames_per_sample > 1 ? "s" : "") << " a side in " << std::lround(c.seconds) << " s ("
        << describe(c.stop) << "); minimum detectable change " << percent(c.detectable_change)
        << "\n  " << c.instances << " renderers a side, their medians apart by "
        << percent(c.instance_spread_a) << " (A) and " << percent(c.instance_spread_b) << " (B)"
        << (c.replaced ? "; " + std::to_string(c.replaced) + " made again" : std::string())
        << (c.retired ? "; " + std::to_string(c.retired) + " retired" : std::string())
        << "\n  spread by clock (CV of A, CV of B, sd of log B/A):";
    for (Clock ck : kClocks) {
      const ClockSpread& s = c.spread[static_cast<int>(ck)];
      std::snprintf(line, sizeof line, " %s %s %s %.4f%s", name(ck), percent(s.cv_a).c_str(),
                    percent(s.cv_b).c_str(), s.log_ratio_sd, ck == Clock::kGlTimer ? "" : ";");
      out << line;
    }
    out << "\n";
  }
  out << "bench --ab: "
      << (r.regressions()    ? "REGRESSION"
          : r.improvements() ? "IMPROVEMENT"
                             : "no change")
      << " (" << r.cases.size() << " compared, " << r.regressions() << " regressed, "
      << r.improvements() << " improved)\n";
}

nlohmann::json toJson(const AbSide& a, const AbSide& b, const AbResult& r) {
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& c : r.cases) {
    nlohmann::json spread;
    for (Clock ck : kClocks) {
      const ClockSpread& s = c.spread[static_cast<int>(ck)];
      spread[name(ck)] = {{"cv_a", finiteOrNull(s.cv_a)},
                          {"cv_b", finiteOrNull(s.cv_b)},
                          {"log_ratio_sd", finiteOrNull(s.log_ratio_sd)}};
    }
    cases.push_back({{"name", c.name},
                     {"pairs", c.pairs},
                     {"frames_per_sample", c.frames_per_sample},
                     {"a_ms", intervalJson(c.a_ms)},
                     {"b_ms", intervalJson(c.b_ms)},
                     {"ratio",
                      {{"estimate", c.ratio.estimate},
                       {"low", finiteOrNull(c.ratio.low)},
                       {"high", finiteOrNull(c.ratio.high)},
                       {"confidence", c.ratio.confidence}}},
                     {"verdict", verdictName(c.verdict)},
                     {"stop", describe(c.stop)},
                     {"seconds", c.seconds},
                     {"detectable_change", finiteOrNull(c.detectable_change)},
                     {"spread", spread},
                     {"instances", c.instances},
                     {"replaced", c.replaced},
                     {"retired", c.retired},
                     {"instance_spread_a", finiteOrNull(c.instance_spread_a)},
                     {"instance_spread_b", finiteOrNull(c.instance_spread_b)}});
  }
  const auto side = [](const AbSide& s) {
    return nlohmann::json{{"argument", s.argument}, {"kind", s.kind}, {"files", s.files}};
  };
  return {{"a", side(a)},
          {"b", side(b)},
          {"clock", name(r.clock)},
          {"clock_chosen", r.clock_chosen},
          {"min_change", r.min_change},
          {"confidence", r.confidence},
          {"regressions", r.regressions()},
          {"improvements", r.improvements()},
          {"cases", cases}};
}

}  // namespace pbrcheck::bench
