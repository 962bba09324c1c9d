#include "bench/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>
#include <utility>

#include "io/files.h"
#include "io/json_reader.h"

namespace pbrcheck::bench {
namespace {

// --- Google Benchmark JSON --------------------------------------------------------------------

// Nanoseconds per time_unit, as benchmark::GetTimeUnitString writes them (benchmark 1.7).
double nanosecondsPer(const JsonReader& unit) {
  const std::string u = unit.string();
  if (u == "ns") return 1.0;
  if (u == "us") return 1e3;
  if (u == "ms") return 1e6;
  if (u == "s") return 1e9;
  unit.fail("unknown time unit \"" + u + "\" (expected ns, us, ms or s)");
}

// Google Benchmark 1.7 writes "run_type" on every entry; files of older versions, which have
// none, hold repetitions only.
bool isIteration(const JsonReader& entry) {
  const auto run_type = entry.optional("run_type");
  if (!run_type) return true;
  const std::string t = run_type->string();
  if (t != "iteration" && t != "aggregate")
    run_type->fail("expected \"iteration\" or \"aggregate\", got \"" + t + "\"");
  return t == "iteration";
}

// A repetition that stopped with state.SkipWithError() has times that measure nothing.
bool failed(const JsonReader& entry) {
  const auto error = entry.optional("error_occurred");
  return error && error->boolean();
}

void addRepetition(const JsonReader& entry, std::map<std::string, BenchmarkRuns>& runs) {
  const std::string name = entry["name"].string();
  const std::string run_name = entry.has("run_name") ? entry["run_name"].string() : name;
  const double scale = nanosecondsPer(entry["time_unit"]);
  const double max = std::numeric_limits<double>::max();
  const double real = entry["real_time"].number(0.0, max) * scale;
  const double cpu = entry["cpu_time"].number(0.0, max) * scale;
  BenchmarkRuns& r = runs[run_name];
  r.name = run_name;
  r.real_ns.push_back(real);
  r.cpu_ns.push_back(cpu);
}

// --- Statistics -------------------------------------------------------------------------------

}  // namespace

double median(std::vector<double> x) {
  if (x.empty()) return NAN;
  const size_t h = x.size() / 2;
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(h), x.end());
  const double upper = x[h];
  if (x.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(h)));
}

namespace {

// compare.py's calculate_change: (new - old) / |old|, and the change relative to the mean of the
// two where old is 0.
double relativeChange(double old_value, double new_value) {
  if (old_value == 0.0 && new_value == 0.0) return 0.0;
  if (old_value == 0.0) return (new_value - old_value) / (0.5 * (old_value + new_value));
  return (new_value - old_value) / std::abs(old_value);
}

// Mid-ranks (1-based) of a and b pooled, and what the test needs of them.
struct Ranking {
  double rank_sum_a = 0.0;  // R1
  double tie_term = 0.0;    // sum over groups of equal values of t^3 - t
  bool ties = false;
};

Ranking rank(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<std::pair<double, bool>> pooled;  // (value, from a)
  pooled.reserve(a.size() + b.size());
  for (double x : a) pooled.emplace_back(x, true);
  for (double x : b) pooled.emplace_back(x, false);
  std::sort(pooled.begin(), pooled.end(),
            [](const auto& p, const auto& q) { return p.first < q.first; });
  Ranking r;
  for (size_t i = 0; i < pooled.size();) {
    size_t j = i + 1;
    while (j < pooled.size() && pooled[j].first == pooled[i].first) ++j;
    const double mid_rank = 0.5 * static_cast<double>(i + 1 + j);  // ranks i+1 .. j
    for (size_t k = i; k < j; ++k)
      if (pooled[k].second) r.rank_sum_a += mid_rank;
    const double t = static_cast<double>(j - i);
    r.tie_term += t * t * t - t;
    r.ties = r.ties || j - i > 1;
    i = j;
  }
  return r;
}

// The null distribution of U for sizes (m, n), as counts of the C(m + n, m) equally likely
// orderings: f(m, n, k) = f(m - 1, n, k - n) + f(m, n - 1, k), whether the largest value is an a
// (greater than all n b's) or a b (the recurrence of Mann and Whitney 1947; scipy's _MWU._f).
std::vector<double> exactUCounts(int m, int n) {
  // f[i][j][k] for i <= m, j <= n, k <= i * j.
  std::vector<std::vector<std::vector<double>>> f(
      static_cast<size_t>(m + 1), std::vector<std::vector<double>>(static_cast<size_t>(n + 1)));
  for (int i = 0; i <= m; ++i) {
    for (int j = 0; j <= n; ++j) {
      auto& fij = f[static_cast<size_t>(i)][static_cast<size_t>(j)];
      fij.assign(static_cast<size_t>(i * j + 1), 0.0);
      if (i == 0 || j == 0) {
        fij[0] = 1.0;
        continue;
      }
      const auto& last_a = f[static_cast<size_t>(i - 1)][static_cast<size_t>(j)];
      const auto& last_b = f[static_cast<size_t>(i)][static_cast<size_t>(j - 1)];
      for (size_t k = 0; k < fij.size(); ++k) {
        if (k >= static_cast<size_t>(j) && k - static_cast<size_t>(j) < last_a.size())
          fij[k] += last_a[k - static_cast<size_t>(j)];
        if (k < last_b.size()) fij[k] += last_b[k];
      }
    }
  }
  return f[static_cast<size_t>(m)][static_cast<size_t>(n)];
}

// Two-sided exact p-value: 2 P(U >= u) for u = max(U1, U2), as scipy's method="exact".
double exactPValue(double u, int m, int n) {
  const std::vector<double> counts = exactUCounts(m, n);
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);  // C(m + n, m)
  double tail = 0.0;
  for (size_t k = static_cast<size_t>(std::lround(u)); k < counts.size(); ++k) tail += counts[k];
  return std::min(1.0, 2.0 * tail / total);
}

// Two-sided normal approximation with the tie correction of the variance,
// sigma^2 = m n / 12 ((N + 1) - sum(t^3 - t) / (N (N - 1))), and the continuity correction
// z = (u - m n / 2 - 1/2) / sigma for u = max(U1, U2), p = 2 (1 - Phi(z)) = erfc(z / sqrt 2)
// (scipy's method="asymptotic", use_continuity=True, in _get_mwu_z; Hollander and Wolfe,
// Nonparametric Statistical Methods, section 4.1).
double asymptoticPValue(double u, int m, int n, double tie_term) {
  const double mn = static_cast<double>(m) * static_cast<double>(n);
  const double big_n = static_cast<double>(m + n);
  const double variance = mn / 12.0 * ((big_n + 1.0) - tie_term / (big_n * (big_n - 1.0)));
  if (variance <= 0.0) return 1.0;  // every value equal: nothing tells the samples apart
  const double z = (u - 0.5 * mn - 0.5) / std::sqrt(variance);
  return std::min(1.0, std::erfc(z / std::sqrt(2.0)));
}

// Both samples are small and without ties: the exact distribution is cheap (C(16, 8) = 12870
// orderings at most) and the normal approximation at its worst.
constexpr size_t kMaxExactSize = 8;

// --- Table ------------------------------------------------------------------------------------

// Google Benchmark's tools/gbench/report.py colours (BC_FAIL, BC_CYAN, BC_ENDC).
constexpr const char* kRed = "\033[91m";
constexpr const char* kCyan = "\033[96m";
constexpr const char* kReset = "\033[0m";

std::string format(const char* fmt, double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, x);
  return buffer;
}

// Three significant digits in the largest unit that keeps the value at 1 or more (nanoseconds
// below 1 ns, as Google Benchmark's console shows 0.150 ns).
std::string formatDuration(double ns) {
  static constexpr std::pair<double, const char*> kUnits[] = {
      {1e9, "s"}, {1e6, "ms"}, {1e3, "us"}, {1.0, "ns"}};
  for (const auto& [scale, unit] : kUnits) {
    const double v = ns / scale;
    if (v < 0.9995 && scale > 1.0) continue;  // 0.9995 would print as 1.00
    const char* fmt = v >= 99.95 ? "%.0f " : v >= 9.995 ? "%.1f " : v >= 0.9995 ? "%.2f " : "%.3f ";
    return format(fmt, v) + unit;
  }
  return "";
}

std::string verdict(const BenchmarkDelta& d) {
  if (d.missing) return "missing";
  if (d.regression) return "REGRESSION";
  if (d.improvement) return "improvement";
  if (d.too_few) return "too few repetitions";
  return "";
}

std::string padLeft(const std::string& s, size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}

std::string padRight(const std::string& s, size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

}  // namespace

std::map<std::string, BenchmarkRuns> parseBenchmarkJson(const std::string& text,
                                                        const std::string& file_name) {
  const nlohmann::json json = parseJson(text, file_name);
  const JsonReader root(json, file_name);
  const JsonReader benchmarks = root["benchmarks"];
  std::map<std::string, BenchmarkRuns> runs;
  const size_t count = benchmarks.arraySize();
  for (size_t i = 0; i < count; ++i) {
    const JsonReader entry = benchmarks.at(i);
    if (isIteration(entry) && !failed(entry)) addRepetition(entry, runs);
  }
  return runs;
}

std::map<std::string, BenchmarkRuns> readBenchmarkJson(const std::filesystem::path& file) {
  return parseBenchmarkJson(readTextFile(file), file.string());
}

std::map<std::string, std::string> readBenchmarkContext(const std::filesystem::path& file) {
  const nlohmann::json json = parseJson(readTextFile(file), file.string());
  std::map<std::string, std::string> context;
  if (json.is_object() && json.contains("context") && json["context"].is_object())
    for (const auto& [key, value] : json["context"].items())
      if (value.is_string()) context[key] = value.get<std::string>();
  return context;
}

// Mann and Whitney 1947: U1 = R1 - m (m + 1) / 2 counts the pairs (a_i, b_j) with a_i > b_j (a tie
// counting 1/2), U2 = m n - U1, and the two-sided test looks at the larger of the two, which makes
// it symmetric in a and b.
double mannWhitneyPValue(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) return 1.0;
  for (const auto* sample : {&a, &b})
    for (double x : *sample)
      if (!std::isfinite(x)) throw std::invalid_argument("mannWhitneyPValue: non-finite value");
  const int m = static_cast<int>(a.size()), n = static_cast<int>(b.size());
  const Ranking r = rank(a, b);
  const double u1 = r.rank_sum_a - 0.5 * m * (m + 1.0);
  const double u = std::max(u1, static_cast<double>(m) * n - u1);
  if (a.size() <= kMaxExactSize && b.size() <= kMaxExactSize && !r.ties)
    return exactPValue(u, m, n);
  return asymptoticPValue(u, m, n, r.tie_term);
}

double smallestPValue(int m, int n) {
  if (m <= 0 || n <= 0) return 1.0;
  double orderings = 1.0;  // C(m + n, m), built as a product that stays exact for small m, n
  for (int k = 1; k <= m; ++k) orderings = orderings * (n + k) / k;
  return std::min(1.0, 2.0 / orderings);
}

std::vector<BenchmarkDelta> compareRuns(const std::map<std::string, BenchmarkRuns>& baseline,
                                        const std::map<std::string, BenchmarkRuns>& current,
                                        const CompareOptions& options) {
  std::set<std::string> names;
  for (const auto& [name, runs] : baseline) names.insert(name);
  for (const auto& [name, runs] : current) names.insert(name);
  static const BenchmarkRuns kNone;
  std::vector<BenchmarkDelta> deltas;
  for (const std::string& name : names) {
    const auto old_it = baseline.find(name), new_it = current.find(name);
    const BenchmarkRuns& old_runs = old_it == baseline.end() ? kNone : old_it->second;
    const BenchmarkRuns& new_runs = new_it == current.end() ? kNone : new_it->second;
    BenchmarkDelta d;
    d.name = name;
    d.baseline_n = static_cast<int>(old_runs.real_ns.size());
    d.current_n = static_cast<int>(new_runs.real_ns.size());
    // 0 for the side a benchmark is missing from.
    d.baseline_median_ns = old_runs.real_ns.empty() ? 0.0 : median(old_runs.real_ns);
    d.current_median_ns = new_runs.real_ns.empty() ? 0.0 : median(new_runs.real_ns);
    d.missing = d.baseline_n == 0 || d.current_n == 0;
    if (!d.missing) {
      d.relative_change = relativeChange(d.baseline_median_ns, d.current_median_ns);
      d.p_value = mannWhitneyPValue(old_runs.real_ns, new_runs.real_ns);
      d.too_few = smallestPValue(d.baseline_n, d.current_n) >= options.alpha;
      const bool significant = d.p_value < options.alpha;
      d.regression = significant && d.relative_change > options.min_relative_change;
      d.improvement = significant && d.relative_change < -options.min_relative_change;
    }
    deltas.push_back(std::move(d));
  }
  return deltas;
}

void printDeltas(std::ostream& out, const std::vector<BenchmarkDelta>& deltas, bool colour) {
  size_t name_width = std::string("Benchmark").size();
  for (const auto& d : deltas) name_width = std::max(name_width, d.name.size());
  constexpr size_t kTime = 12, kChange = 10, kP = 10;
  const std::string header = padRight("Benchmark", name_width) + padLeft("Baseline", kTime) +
                             padLeft("Current", kTime) + padLeft("Change", kChange) +
                             padLeft("p-value", kP) + "  Verdict";
  out << header << '\n' << std::string(header.size() + 4, '-') << '\n';
  for (const auto& d : deltas) {
    const std::string old_time = d.baseline_n > 0 ? formatDuration(d.baseline_median_ns) : "-";
    const std::string new_time = d.current_n > 0 ? formatDuration(d.current_median_ns) : "-";
    const std::string change = d.missing ? "" : format("%+.2f%%", 100.0 * d.relative_change);
    const std::string p = d.missing ? "" : format("%.4f", d.p_value);
    const char* code = !colour ? nullptr : d.regression ? kRed : d.improvement ? kCyan : nullptr;
    std::string line = padRight(d.name, name_width) + padLeft(old_time, kTime) +
                       padLeft(new_time, kTime) + padLeft(change, kChange) + padLeft(p, kP) + "  " +
                       verdict(d);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (code) line = code + line + kReset;
    out << line << '\n';
  }
}

}  // namespace pbrcheck::bench
