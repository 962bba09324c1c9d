#include "reports/ibl_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "ibl/bake_output.h"
#include "reports/validate_report.h"

namespace pbrcheck::reports {
namespace {

using nlohmann::json;

std::string sci(double x) {
  char buf[32];
  if (x == 0.0) return "0";
  if (std::isinf(x)) return "inf";
  std::snprintf(buf, sizeof buf, "%.2e", x);
  return buf;
}

void printRows(std::ostream& out, const std::vector<check::IblRow>& rows) {
  char line[320];
  for (const auto& r : rows) {
    const auto& t = r.stats;
    std::snprintf(line, sizeof line, "  %-28s %8lld %9s %9s %9s %9lld %7lld  %-5s %s\n",
                  t.term.c_str(), static_cast<long long>(t.values), sci(t.max_relative).c_str(),
                  sci(t.p99_relative).c_str(), sci(t.max_bound_ratio).c_str(),
                  static_cast<long long>(t.unbounded), static_cast<long long>(t.failures),
                  t.pass() ? "pass" : "FAIL", r.worst_where.c_str());
    out << line;
  }
}

json rowsJson(const std::vector<check::IblRow>& rows) {
  json a = json::array();
  for (const auto& r : rows) a.push_back(toJson(r.stats, r.worst_where));
  return a;
}

json number(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
}

}  // namespace

json toJson(const check::TermStats& t, const std::string& worst_where) {
  return json{{"term", t.term},
              {"values", t.values},
              {"max_relative_error", number(t.max_relative)},
              {"p99_relative_error", number(t.p99_relative)},
              {"max_ulp", t.max_ulp},
              {"gpu_nan", t.gpu_nan},
              {"gpu_inf", t.gpu_inf},
              {"unbounded", t.unbounded},
              {"failures", t.failures},
              {"max_error_over_tolerance", number(t.max_bound_ratio)},
              {"worst",
               {{"where", worst_where},
                {"gpu", t.worst.gpu},
                {"reference", number(t.worst.ref)},
                {"bound", number(t.worst.bound)}}},
              {"pass", t.pass()}};
}

void printIblEquivalence(std::ostream& out, const check::IblValidation& v) {
  const auto& p = v.equivalence_bake;
  out << "IBL equivalence (GPU bake and lookups against the reference on the GPU's own inputs; "
         "bake "
      << p.size << "^2 base, " << p.levels << " levels, " << p.samples << " samples, DFG "
      << p.dfg_size << "^2 x " << p.dfg_samples << ", irradiance " << p.irradiance_size
      << "^2 from " << p.irradiance_source_size << "^2):\n";
  char head[256];
  std::snprintf(head, sizeof head, "  %-28s %8s %9s %9s %9s %9s %7s  %-5s %s\n", "row", "values",
                "max rel", "p99 rel", "err/tol", "unbounded", "fails", "", "worst at");
  for (const auto& e : v.equivalence) {
    out << " " << e.environment << " (bake " << static_cast<int>(e.bake_ms) << " ms):\n" << head;
    printRows(out, e.bake.rows);
    printRows(out, e.lookups.rows);
    printRows(out, e.lookups_compensated.rows);
  }
}

void printIblAccuracy(std::ostream& out, const check::IblValidation& v) {
  char line[320];
  const auto& p = v.accuracy_bake;
  out << "IBL accuracy against ground truth (bake " << p.size << "^2, " << p.levels << " levels, "
      << p.samples << " samples, FIS K " << p.fis_k << "; truth: the input image integrated over "
      << "its pixels, the DFG by quadrature):\n";
  for (const auto& a : v.accuracy) {
    out << " " << a.environment << ":\n";
    std::snprintf(line, sizeof line, "  %-34s max %9s  rms %9s  worst %s\n", "DFG |error|",
                  sci(a.dfg.max).c_str(), sci(a.dfg.rms).c_str(), a.dfg.worst_where.c_str());
    out << line;
    for (const auto& l : a.prefiltered) {
      char name[64];
      std::snprintf(name, sizeof name, "prefiltered L%d (r %.3f) rel. error", l.level, l.roughness);
      std::snprintf(line, sizeof line, "  %-34s max %9s  rms %9s  worst %s\n", name,
                    sci(l.relative.max).c_str(), sci(l.relative.rms).c_str(),
                    l.relative.worst_where.c_str());
      out << line;
    }
    std::snprintf(line, sizeof line, "  %-34s max %9s  rms %9s  worst %s\n",
                  "irradiance rel. error", sci(a.irradiance.max).c_str(),
                  sci(a.irradiance.rms).c_str(), a.irradiance.worst_where.c_str());
    out << line;
    std::snprintf(line, sizeof line, "  %-34s max %9s  rms %9s  worst %s\n",
                  "irradiance by 3-band SH, rel. error", sci(a.irradiance_sh.max).c_str(),
                  sci(a.irradiance_sh.rms).c_str(), a.irradiance_sh.worst_where.c_str());
    out << line;
  }
  if (!v.split_sum.empty()) {
    out << " split-sum approximation, white metal, relative error of prefiltered(R) (A + B) "
           "against the full integral (worst normal per cell):\n";
    std::map<std::string, std::map<std::pair<double, double>, double>> worst;
    for (const auto& s : v.split_sum) {
      double& w = worst[s.environment][{s.roughness, s.NoV}];
      if (std::abs(s.relative_error) > std::abs(w)) w = s.relative_error;
    }
    for (const auto& [env, cells] : worst) {
      out << "  " << env << "      NoV:";
      std::vector<double> novs;
      for (const auto& [key, _] : cells)
        if (std::find(novs.begin(), novs.end(), key.second) == novs.end())
          novs.push_back(key.second);
      std::sort(novs.begin(), novs.end());
      for (double n : novs) {
        std::snprintf(line, sizeof line, " %7.2f", n);
        out << line;
      }
      out << "\n";
      double last_r = -1.0;
      for (const auto& [key, err] : cells) {
        if (key.first != last_r) {
          if (last_r >= 0.0) out << "\n";
          std::snprintf(line, sizeof line, "    roughness %.2f        ", key.first);
          out << line;
          last_r = key.first;
        }
        std::snprintf(line, sizeof line, " %+7.3f", err);
        out << line;
      }
      out << "\n";
    }
  }
  if (!v.furnace.empty()) {
    out << " white furnace (white metal, L = 1): directional albedo E(mu) by quadrature; the GPU's "
           "computeIBL without / with energy compensation:\n";
    for (double NoV : {0.05, 0.5, 1.0}) {
      std::snprintf(line, sizeof line, "  NoV %.2f  roughness:", NoV);
      out << line;
      for (const auto& f : v.furnace)
        if (f.NoV == NoV && static_cast<int>(std::lround(f.roughness * 10)) % 2 == 0) {
          std::snprintf(line, sizeof line, "  %.1f: %.4f / %.4f / %.4f", f.roughness, f.albedo,
                        f.gpu_single, f.gpu_compensated);
          out << line;
        }
      out << "\n";
    }
  }
  out << " checks (measurement <= regression threshold, ibl/accuracy_thresholds.json):\n";
  for (const auto& c : v.accuracy_checks) {
    std::snprintf(line, sizeof line, "  %-62s %10.3e <= %9.3e  %s\n", c.name.c_str(), c.value,
                  c.threshold, c.pass() ? "pass" : "FAIL");
    out << line;
  }
}

json toJson(const check::IblValidation& v) {
  json eq = json::array();
  for (const auto& e : v.equivalence)
    eq.push_back({{"environment", e.environment},
                  {"bake", rowsJson(e.bake.rows)},
                  {"lookups", rowsJson(e.lookups.rows)},
                  {"lookups_compensated", rowsJson(e.lookups_compensated.rows)},
                  {"pass", e.bake.pass() && e.lookups.pass() && e.lookups_compensated.pass()}});
  json acc = json::array();
  for (const auto& a : v.accuracy) acc.push_back(check::toJson(a));
  json checks = json::array();
  for (const auto& c : v.accuracy_checks)
    checks.push_back(
        {{"name", c.name}, {"value", c.value}, {"threshold", c.threshold}, {"pass", c.pass()}});
  json doc{{"equivalence_bake", ibl::bakeParamsJson(v.equivalence_bake)},
           {"accuracy_bake", ibl::bakeParamsJson(v.accuracy_bake)},
           {"equivalence", eq},
           {"accuracy", acc},
           {"split_sum", check::toJson(v.split_sum)},
           {"furnace", check::toJson(v.furnace)},
           {"accuracy_checks", checks},
           {"pass", v.pass()},
           {"timing_seconds", {{"ibl", v.seconds}, {"mutants", v.seconds_mutants}}}};
  if (!v.mutants.empty()) doc["mutants"] = toJson(v.mutants);
  return doc;
}

json toJson(const std::vector<check::MutantOutcome>& mutants) {
  json list = json::array();
  int caught = 0;
  for (const auto& m : mutants) {
    caught += m.caught ? 1 : 0;
    list.push_back({{"id", m.mutant.id},
                    {"file", m.mutant.file},
                    {"description", m.mutant.description},
                    {"compiled", m.compiled},
                    {"caught", m.caught},
                    {"caught_by", m.caught_by},
                    {"failures", m.failures},
                    {"max_error_over_tolerance", number(m.max_bound_ratio)}});
  }
  return {{"total", mutants.size()}, {"caught", caught}, {"list", list}};
}

}  // namespace pbrcheck::reports
