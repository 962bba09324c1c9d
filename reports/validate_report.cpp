#include "reports/validate_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "reports/frame_report.h"
#include "reports/ibl_report.h"
#include "reports/version.h"

namespace pbrcheck::reports {
namespace {

using nlohmann::json;

std::string sci(double x, int digits = 2) {
  char buf[32];
  if (x == 0.0) return "0";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::snprintf(buf, sizeof buf, "%.*e", digits, x);
  return buf;
}

json toJson(const check::WorstValue& w, const std::vector<std::string>& components) {
  return json{{"sample", w.sample},
              {"component", w.component >= 0 && w.component < static_cast<int>(components.size())
                                ? components[static_cast<size_t>(w.component)]
                                : std::to_string(w.component)},
              {"gpu", w.gpu},
              {"reference", w.ref},
              {"bound", w.bound},
              {"error_over_tolerance", w.ratio},
              {"relative_error", w.relative}};
}

// JSON has no inf/nan: write them as strings.
json number(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
}

// Bins of equal width over [0, 1]: bin k holds [k / n, (k + 1) / n).
json toJson(const check::ErrorProfile& p) {
  json ratio = json::array(), relative = json::array();
  for (size_t b = 0; b < p.values.size(); ++b) {
    ratio.push_back(number(p.max_ratio[b]));
    relative.push_back(number(p.max_relative[b]));
  }
  return json{{"bins", p.values.size()},
              {"values", p.values},
              {"max_error_over_tolerance", ratio},
              {"max_relative_error", relative}};
}

}  // namespace

namespace {
std::string& invocationCommand() {
  static std::string s;
  return s;
}
std::string& invocationTime() {
  static std::string s;
  return s;
}
}  // namespace

void setInvocation(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    std::string a = i == 0 ? std::string("pbrcheck") : std::string(argv[i]);
    // Quoted the way a POSIX shell reads it back where it holds anything but safe characters.
    if (a.empty() || a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789-_./=:,+@%") != std::string::npos) {
      std::string q = "'";
      for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      a = q + "'";
    }
    line += (i ? " " : "") + a;
  }
  invocationCommand() = line;
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  invocationTime() = buf;
}

const std::string& commandLine() { return invocationCommand(); }
const std::string& startTime() { return invocationTime(); }

std::string pbrcheckVersion() {
  return std::string(kPbrcheckVersion) + " (" + kPbrcheckCommit + ")";
}

int ValidateRun::mutantsCaught() const {
  int n = 0;
  for (const auto& m : mutants) n += m.caught ? 1 : 0;
  return n;
}

bool ValidateRun::pass() const {
  if (!comparison.pass()) return false;
  if (ran_ibl && !ibl.pass()) return false;
  if (ran_frame && !frame.pass()) return false;
  for (const auto& m : mutants)
    if (!m.caught || !m.compiled) return false;
  return true;
}

json toJson(const ref::BrdfModel& m) {
  return json{{"geometry", std::string(ref::name(m.geometry))},
              {"diffuse", std::string(ref::name(m.diffuse))},
              {"min_roughness", m.min_roughness},
              {"min_NoV", m.min_NoV},
              {"min_specular_denominator", m.min_denominator},
              {"dielectric_f0", m.dielectric_f0}};
}

json toJson(const gpu::GpuInfo& g) {
  return json{{"platform", g.platform},
              {"renderer", g.renderer},
              {"vendor", g.vendor},
              {"version", g.version},
              {"glsl_version", g.glsl_version}};
}

json toJson(const ValidateRun& run) {
  json terms = json::array();
  for (const auto& t : run.comparison.terms) {
    terms.push_back(json{{"term", t.term},
                         {"components", t.components},
                         {"samples", t.samples},
                         {"values", t.values},
                         {"max_relative_error", number(t.max_relative)},
                         {"p99_relative_error", number(t.p99_relative)},
                         {"max_absolute_error", number(t.max_absolute)},
                         {"max_ulp", t.max_ulp},
                         {"gpu_nan", t.gpu_nan},
                         {"gpu_inf", t.gpu_inf},
                         {"reference_nan", t.ref_nan},
                         {"reference_inf", t.ref_inf},
                         {"unbounded", t.unbounded},
                         {"failures", t.failures},
                         {"max_error_over_tolerance", number(t.max_bound_ratio)},
                         {"worst", toJson(t.worst, t.components)},
                         {"worst_relative", toJson(t.worst_relative, t.components)},
                         {"by_roughness", toJson(t.by_roughness)},
                         {"by_NoV", toJson(t.by_NoV)},
                         {"pass", t.pass()}});
  }
  json doc{{"tool", "pbrcheck validate"},
           {"pbrcheck", pbrcheckVersion()},
           {"command", commandLine()},
           {"date", startTime()},
           {"gpu", toJson(run.gpu)},
           {"brdf", run.brdf},
           {"model", toJson(run.model)},
           {"sweep_source", run.sweep_source},
           {"sweep", json::parse(check::toJson(run.sweep))},
           {"tolerance",
            {{"rule", "|gpu - ref| <= factor * fp32 bound + FLT_MIN (GLSL 4.60 4.7.1)"},
             {"factor", check::kBoundSafetyFactor},
             {"relative_error_floor", check::kRelativeErrorFloor}}},
           {"terms", terms},
           {"pass", run.pass()},
           {"timing_seconds", {{"brdf", run.seconds_brdf}, {"mutants", run.seconds_mutants}}}};
  if (run.ran_mutants) doc["mutants"] = toJson(run.mutants);
  if (run.ran_ibl) doc["ibl"] = toJson(run.ibl);
  if (run.ran_frame) doc["frame"] = toJson(run.frame);
  json messages = json::array();
  for (const auto& d : run.debug_messages)
    messages.push_back(json{{"source", d.source},
                            {"type", d.type},
                            {"severity", d.severity},
                            {"id", d.id},
                            {"message", d.text}});
  doc["gl_debug_messages"] = messages;
  return doc;
}

void printTermTable(std::ostream& out, const check::BrdfComparison& c) {
  char line[256];
  out << "err/tol: largest |gpu - ref| / tolerance (pass below 1); unbounded: values whose fp32 "
         "bound is infinite (ill-conditioned: only NaN/Inf are checked there)\n";
  std::snprintf(line, sizeof line, "%-10s %9s %9s %9s %10s %11s %11s %9s %9s %7s  %s\n", "term",
                "values", "max rel", "p99 rel", "max ULP", "NaN/Inf gpu", "NaN/Inf ref",
                "unbounded", "err/tol", "fails", "verdict");
  out << line;
  for (const auto& t : c.terms) {
    const std::string gpu_nf = std::to_string(t.gpu_nan) + "/" + std::to_string(t.gpu_inf);
    const std::string ref_nf = std::to_string(t.ref_nan) + "/" + std::to_string(t.ref_inf);
    std::snprintf(line, sizeof line, "%-10s %9lld %9s %9s %10lld %11s %11s %9lld %9s %7lld  %s\n",
                  t.term.c_str(), static_cast<long long>(t.values), sci(t.max_relative).c_str(),
                  sci(t.p99_relative).c_str(), static_cast<long long>(t.max_ulp), gpu_nf.c_str(),
                  ref_nf.c_str(), static_cast<long long>(t.unbounded),
                  sci(t.max_bound_ratio).c_str(), static_cast<long long>(t.failures),
                  t.pass() ? "pass" : "FAIL");
    out << line;
  }
}

void printWorstCases(std::ostream& out, const check::BrdfComparison& c,
                     const check::SweepSpec& sweep) {
  out << "Worst value of each term (largest error over its tolerance):\n";
  for (const auto& t : c.terms) {
    const auto& w = t.worst;
    if (w.sample < 0) continue;
    const std::string comp = w.component < static_cast<int>(t.components.size())
                                 ? t.components[static_cast<size_t>(w.component)]
                                 : "?";
    char line[320];
    std::snprintf(line, sizeof line,
                  "  %-9s sample %lld, %s: gpu %.9g, reference %.17g, fp32 bound %s, "
                  "error/tolerance %s\n",
                  t.term.c_str(), static_cast<long long>(w.sample), comp.c_str(), w.gpu, w.ref,
                  sci(w.bound).c_str(), sci(w.ratio).c_str());
    out << line << "            " << check::describeSample(check::generateSample(sweep, w.sample))
        << "\n";
  }
}

void printMutationTable(std::ostream& out, const std::vector<check::MutantOutcome>& mutants) {
  int caught = 0;
  char line[512];
  int width = 28;  // the longest id
  for (const auto& m : mutants) width = std::max(width, static_cast<int>(m.mutant.id.size()));
  std::snprintf(line, sizeof line, "%-*s %-8s %9s %10s  %s\n", width, "mutant", "verdict", "fails",
                "err/tol", "caught by");
  out << line;
  for (const auto& m : mutants) {
    std::string by;
    for (const auto& t : m.caught_by) by += (by.empty() ? "" : ", ") + t;
    if (!m.compiled) by = "does not compile";
    caught += m.caught ? 1 : 0;
    std::snprintf(line, sizeof line, "%-*s %-8s %9lld %10s  %s\n", width, m.mutant.id.c_str(),
                  m.caught ? "caught" : (m.compiled ? "SURVIVED" : "INVALID"),
                  static_cast<long long>(m.failures), sci(m.max_bound_ratio).c_str(), by.c_str());
    out << line;
  }
  out << "Mutation score: " << caught << "/" << mutants.size() << " caught\n";
}

}  // namespace pbrcheck::reports
