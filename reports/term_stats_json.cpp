#include "reports/term_stats_json.h"

#include <cmath>

namespace pbrcheck::reports {
namespace {

using nlohmann::json;

// Bins of equal width over [0, 1]: bin k holds [k / n, (k + 1) / n); null where the check gives
// no parameter values.
json toJson(const check::ErrorProfile& p) {
  if (p.empty()) return nullptr;
  json ratio = json::array(), relative = json::array();
  for (size_t b = 0; b < p.values.size(); ++b) {
    ratio.push_back(number(p.max_ratio[b]));
    relative.push_back(number(p.max_relative[b]));
  }
  return {{"bins", p.values.size()},
          {"values", p.values},
          {"max_error_over_tolerance", ratio},
          {"max_relative_error", relative}};
}

check::ErrorProfile readProfile(const JsonReader& r) {
  check::ErrorProfile p;
  if (r.json().is_null()) return p;
  r.requireObject({"bins", "values", "max_error_over_tolerance", "max_relative_error"});
  const auto bins = static_cast<size_t>(
      r["bins"].integer(check::ErrorProfile::kBins, check::ErrorProfile::kBins));
  for (const char* key : {"values", "max_error_over_tolerance", "max_relative_error"})
    if (r[key].arraySize() != bins)
      r[key].fail("expected " + std::to_string(bins) + " values (bins), got " +
                  std::to_string(r[key].arraySize()));
  for (size_t b = 0; b < bins; ++b) {
    p.values.push_back(r["values"].at(b).integer(0, INT64_MAX));
    p.max_ratio.push_back(readNumber(r["max_error_over_tolerance"].at(b)));
    p.max_relative.push_back(readNumber(r["max_relative_error"].at(b)));
  }
  return p;
}

}  // namespace

json toJson(const check::WorstValue& w, const std::vector<std::string>& components) {
  return {{"sample", w.sample},
          {"component", w.component >= 0 && w.component < static_cast<int>(components.size())
                            ? components[static_cast<size_t>(w.component)]
                            : std::to_string(w.component)},
          {"gpu", number(w.gpu)},
          {"reference", number(w.ref)},
          {"bound", number(w.bound)},
          {"error_over_tolerance", number(w.ratio)},
          {"relative_error", number(w.relative)}};
}

check::WorstValue readWorst(const JsonReader& r, const std::vector<std::string>& components) {
  r.requireObject({"sample", "component", "gpu", "reference", "bound", "error_over_tolerance",
                   "relative_error"});
  check::WorstValue w;
  w.sample = r["sample"].integer(-1, INT64_MAX);
  const std::string component = r["component"].string();
  w.component = -1;
  for (size_t c = 0; c < components.size(); ++c)
    if (components[c] == component) w.component = static_cast<int>(c);
  if (w.component < 0 && w.sample >= 0) {
    if (component != "0") r["component"].fail("not one of the row's components: " + component);
    w.component = 0;
  }
  if (w.sample < 0) w.component = 0;
  w.gpu = readNumber(r["gpu"]);
  w.ref = readNumber(r["reference"]);
  w.bound = readNumber(r["bound"]);
  w.ratio = readNumber(r["error_over_tolerance"]);
  w.relative = readNumber(r["relative_error"]);
  return w;
}

json number(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
}

double readNumber(const JsonReader& r) {
  if (r.json().is_string()) {
    const std::string s = r.string();
    if (s == "inf") return INFINITY;
    if (s == "-inf") return -INFINITY;
    if (s == "nan") return NAN;
    r.fail("expected a number (or \"inf\", \"-inf\", \"nan\"), got \"" + s + "\"");
  }
  return r.number();
}

void addTermStats(json& row, const check::TermStats& t) {
  row["components"] = t.components;
  row["samples"] = t.samples;
  row["values"] = t.values;
  row["max_relative_error"] = number(t.max_relative);
  row["p99_relative_error"] = number(t.p99_relative);
  row["max_absolute_error"] = number(t.max_absolute);
  row["max_ulp"] = t.max_ulp;
  row["gpu_nan"] = t.gpu_nan;
  row["gpu_inf"] = t.gpu_inf;
  row["reference_nan"] = t.ref_nan;
  row["reference_inf"] = t.ref_inf;
  row["unbounded"] = t.unbounded;
  row["failures"] = t.failures;
  row["max_error_over_tolerance"] = number(t.max_bound_ratio);
  row["worst"] = toJson(t.worst, t.components);
  row["worst_relative"] = toJson(t.worst_relative, t.components);
  row["by_roughness"] = toJson(t.by_roughness);
  row["by_NoV"] = toJson(t.by_NoV);
  if (t.bias.checked) {
    const auto& b = t.bias;
    row["bias"] = {{"values", b.values},
                   {"mean_relative_error", number(b.mean)},
                   {"standard_error", number(b.standard_error)},
                   {"bound", number(b.bound)},
                   {"threshold", number(b.threshold)},
                   {"ratio", number(b.ratio)}};
  }
}

check::TermStats readTermStats(const JsonReader& r, const std::string& name) {
  check::TermStats t;
  t.term = name;
  const JsonReader components = r["components"];
  for (size_t c = 0; c < components.arraySize(); ++c)
    t.components.push_back(components.at(c).string());
  auto count = [&](const char* key) { return r[key].integer(0, INT64_MAX); };
  t.samples = count("samples");
  t.values = count("values");
  t.max_relative = readNumber(r["max_relative_error"]);
  t.p99_relative = readNumber(r["p99_relative_error"]);
  t.max_absolute = readNumber(r["max_absolute_error"]);
  t.max_ulp = count("max_ulp");
  t.gpu_nan = count("gpu_nan");
  t.gpu_inf = count("gpu_inf");
  t.ref_nan = count("reference_nan");
  t.ref_inf = count("reference_inf");
  t.unbounded = count("unbounded");
  t.failures = count("failures");
  t.max_bound_ratio = readNumber(r["max_error_over_tolerance"]);
  t.worst = readWorst(r["worst"], t.components);
  t.worst_relative = readWorst(r["worst_relative"], t.components);
  t.by_roughness = readProfile(r["by_roughness"]);
  t.by_NoV = readProfile(r["by_NoV"]);
  if (r.has("bias") && !r["bias"].json().is_null()) {
    const JsonReader b = r["bias"];
    b.requireObject(
        {"values", "mean_relative_error", "standard_error", "bound", "threshold", "ratio"});
    t.bias.checked = true;
    t.bias.values = b["values"].integer(0, INT64_MAX);
    t.bias.mean = readNumber(b["mean_relative_error"]);
    t.bias.standard_error = readNumber(b["standard_error"]);
    t.bias.bound = readNumber(b["bound"]);
    t.bias.threshold = readNumber(b["threshold"]);
    t.bias.ratio = readNumber(b["ratio"]);
  }
  return t;
}

}  // namespace pbrcheck::reports
