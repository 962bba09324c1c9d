#include "reports/terminal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace pbrcheck::reports {
namespace {

std::string sci(double x) {
  if (x == 0.0) return "0";
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2e", x);
  return buf;
}

// A measurement to 4 significant digits, or 7 where it is within 1e-3 of its threshold.
std::string figure(double x, int digits = 4) {
  if (!std::isfinite(x)) return sci(x);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

int nameWidth(const check::StageResult& s) {
  size_t w = 10;
  for (const auto& r : s.rows) w = std::max(w, r.name().size());
  return static_cast<int>(w);
}

void printRows(std::ostream& out, const check::StageResult& s) {
  if (s.rows.empty()) return;
  const int w = nameWidth(s);
  char line[512];
  out << "err/tol: largest |gpu - ref| / tolerance (pass below 1); bias: |mean signed relative "
         "error| / its threshold (pass below 1; docs/TOLERANCES.md); unbounded: values whose fp32 "
         "bound is infinite (only NaN/Inf are checked there)\n";
  std::string group = "\x01";
  for (const auto& r : s.rows) {
    if (r.group != group) {
      group = r.group;
      if (!group.empty()) out << " " << group << ":\n";
      std::snprintf(line, sizeof line, "  %-*s %9s %9s %9s %9s %9s %9s %9s %7s %9s  %-7s %s\n", w,
                    "row", "values", "max rel", "p99 rel", "max ULP", "NaN/Inf", "unbounded",
                    "err/tol", "fails", "bias", "verdict", "worst at");
      out << line;
    }
    const auto& t = r.stats;
    const std::string nan_inf = std::to_string(t.gpu_nan) + "/" + std::to_string(t.gpu_inf);
    const std::string bias = t.bias.checked ? sci(t.bias.ratio) : "-";
    std::snprintf(line, sizeof line,
                  "  %-*s %9lld %9s %9s %9lld %9s %9lld %9s %7lld %9s  %-7s %s\n", w,
                  r.name().c_str(), static_cast<long long>(t.values), sci(t.max_relative).c_str(),
                  sci(t.p99_relative).c_str(), static_cast<long long>(t.max_ulp), nan_inf.c_str(),
                  static_cast<long long>(t.unbounded), sci(t.max_bound_ratio).c_str(),
                  static_cast<long long>(t.failures), bias.c_str(),
                  r.warning() ? "warn" : (r.pass() ? "pass" : "FAIL"), r.where.c_str());
    out << line;
  }
  for (const auto& r : s.rows)
    if (r.warning())
      out << "Warning: " << r.name() << ": " << r.stats.failures
          << " NaN/Inf values where the model is undefined (first at " << r.where
          << "); a robustness finding, not a failure of the model: exit 0 unless --strict "
             "(docs/TOLERANCES.md#robustness)\n";
}

void printWorst(std::ostream& out, const check::StageResult& s) {
  bool any = false;
  for (const auto& r : s.rows) {
    const auto& w = r.stats.worst;
    if (w.sample < 0 || r.inputs.empty()) continue;
    if (!any) out << "Worst value of each row (largest error over its tolerance):\n";
    any = true;
    char line[512];
    std::snprintf(line, sizeof line,
                  "  %-9s %s: gpu %.9g, reference %.17g, fp32 bound %s, error/tolerance %s\n",
                  r.name().c_str(), r.where.c_str(), w.gpu, w.ref, sci(w.bound).c_str(),
                  sci(w.ratio).c_str());
    out << line << "            " << r.inputs << "\n";
  }
  for (const auto& r : s.rows) {
    const auto& b = r.stats.bias;
    if (b.pass()) continue;
    char line[512];
    std::snprintf(line, sizeof line,
                  "  %-9s bias: mean relative error %+.3g over %lld values, threshold %.3g (bias "
                  "bound %.3g + %g x standard error %.3g)\n",
                  r.name().c_str(), b.mean, static_cast<long long>(b.values), b.threshold, b.bound,
                  check::kBiasStandardErrors, b.standard_error);
    out << line;
  }
}

void printMeasurements(std::ostream& out, const check::StageResult& s) {
  if (s.measurements.empty()) return;
  out << "Accuracy against ground truth (a measurement and its threshold: "
         "ibl/accuracy_thresholds.json, a mapping's approximations; without one, a figure):\n";
  std::string group = "\x01";
  char line[512];
  for (const auto& m : s.measurements) {
    if (m.group != group) {
      group = m.group;
      if (!group.empty()) out << " " << group << ":\n";
    }
    const int digits =
        m.threshold && std::abs(m.value - *m.threshold) < 1e-3 * std::abs(*m.threshold) ? 7 : 4;
    const std::string threshold = m.threshold ? "<= " + figure(*m.threshold, digits) : "";
    std::snprintf(line, sizeof line, "  %-72s %11s %14s  %-5s %s\n", m.name.c_str(),
                  figure(m.value, digits).c_str(), threshold.c_str(),
                  m.threshold ? (m.pass() ? "pass" : "FAIL") : "", m.where.c_str());
    out << line;
  }
}

void printMutants(std::ostream& out, const check::StageResult& s) {
  if (s.mutants.empty()) return;
  char line[512];
  int width = 28;
  for (const auto& m : s.mutants) width = std::max(width, static_cast<int>(m.mutant.id.size()));
  std::snprintf(line, sizeof line, "%-*s %-8s %9s %10s %10s  %s\n", width, "mutant", "verdict",
                "fails", "err/tol", "bias", "caught by");
  out << line;
  for (const auto& m : s.mutants) {
    std::string by;
    for (const auto& t : m.caught_by) by += (by.empty() ? "" : ", ") + t;
    if (!m.compiled) by = "does not compile";
    std::snprintf(line, sizeof line, "%-*s %-8s %9lld %10s %10s  %s\n", width, m.mutant.id.c_str(),
                  m.caught ? "caught" : (m.compiled ? "SURVIVED" : "INVALID"),
                  static_cast<long long>(m.failures), sci(m.max_bound_ratio).c_str(),
                  m.max_bias_ratio > 0.0 ? sci(m.max_bias_ratio).c_str() : "-", by.c_str());
    out << line;
  }
  out << "Mutation score: " << s.mutantsCaught() << "/" << s.mutants.size() << " caught\n";
}

// The data behind the report's figures: named, not printed.
void printTables(std::ostream& out, const check::StageResult& s) {
  for (const auto& t : s.tables)
    out << "Table " << t.id << " (" << t.rows.size() << " rows, in the result's JSON and the "
        << "report): " << t.title << "\n";
}

std::string count(const char* what, int pass, int total) {
  return std::to_string(pass) + "/" + std::to_string(total) + " " + what;
}

}  // namespace

void printStage(std::ostream& out, const check::StageResult& s) {
  out << "== " << s.title << " ==\n";
  printRows(out, s);
  printWorst(out, s);
  printMeasurements(out, s);
  printTables(out, s);
  printMutants(out, s);
  if (const auto c = s.closest())
    out << "Closest to failing: " << c->name << (c->group.empty() ? "" : " (" + c->group + ")")
        << ", " << sci(c->closeness) << " of its limit" << (c->where.empty() ? "" : ", " + c->where)
        << "\n";
  out << "\n";
}

void printVerdict(std::ostream& out, const std::string& command, const check::ResultDocument& d) {
  out << command << ": " << (d.pass() ? "PASS" : "FAIL") << " (";
  for (size_t k = 0; k < d.stages.size(); ++k) {
    const auto& s = d.stages[k];
    int rows = 0, measured = 0, measured_pass = 0;
    for (const auto& r : s.rows) rows += r.pass() ? 1 : 0;
    for (const auto& m : s.measurements)
      if (m.threshold) {
        ++measured;
        measured_pass += m.pass() ? 1 : 0;
      }
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.1f s", s.timing.seconds);
    out << (k ? "; " : "") << s.id << " " << seconds << ": "
        << count("rows pass", rows, static_cast<int>(s.rows.size()));
    if (measured) out << ", " << count("measurements pass", measured_pass, measured);
    int warnings = 0;
    for (const auto& r : s.rows) warnings += r.warning() ? 1 : 0;
    if (warnings) out << ", " << warnings << " robustness warning" << (warnings > 1 ? "s" : "");
    if (!s.mutants.empty())
      out << ", " << count("mutants caught", s.mutantsCaught(), static_cast<int>(s.mutants.size()));
  }
  out << ")\n";
}

void printProvenance(std::ostream& out, const check::Provenance& p) {
  out << "pbrcheck " << p.build.version << " (" << p.build.commit << ")\n"
      << "GPU: " << p.gpu.renderer << " | " << p.gpu.vendor << " | " << p.gpu.version << " ["
      << p.gpu.platform << (p.gpu.driver.empty() ? "" : ", " + p.gpu.driver) << "]\n";
}

}  // namespace pbrcheck::reports
