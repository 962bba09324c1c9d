#include "reports/row_json.h"

#include <stdexcept>

#include "reports/term_stats_json.h"

namespace pbrcheck::reports {
namespace {

using nlohmann::json;

check::Row readRowFields(const JsonReader& r, bool with_pass) {
  r.requireObject({"group",
                   "name",
                   "components",
                   "samples",
                   "values",
                   "max_relative_error",
                   "p99_relative_error",
                   "max_absolute_error",
                   "max_ulp",
                   "gpu_nan",
                   "gpu_inf",
                   "reference_nan",
                   "reference_inf",
                   "unbounded",
                   "failures",
                   "max_error_over_tolerance",
                   "worst",
                   "worst_relative",
                   "by_roughness",
                   "by_NoV",
                   "bias",
                   "where",
                   "inputs",
                   "robustness",
                   "enforced",
                   "pass"});
  check::Row row{r["group"].string(), readTermStats(r, r["name"].string()), r["where"].string(),
                 r["inputs"].string()};
  if (const auto v = r.optional("robustness")) row.robustness = v->boolean();
  if (const auto v = r.optional("enforced")) row.enforced = v->boolean();
  if (with_pass) agree(r["pass"], row.pass());
  return row;
}

json toJson(const check::AccumulatorState& a) {
  json histogram = json::array(), sums = json::array();
  for (const auto& [bin, values] : a.histogram) histogram.push_back({bin, values});
  for (const auto& sum : a.bias_sums) sums.push_back(sum.text());
  return {{"histogram", histogram}, {"bias_values", a.bias_values}, {"bias_sums", sums}};
}

check::AccumulatorState readAccumulatorState(const JsonReader& r) {
  r.requireObject({"histogram", "bias_values", "bias_sums"});
  check::AccumulatorState a;
  const JsonReader h = r["histogram"];
  for (size_t i = 0; i < h.arraySize(); ++i) {
    const JsonReader bin = h.at(i);
    if (bin.arraySize() != 2) bin.fail("expected [bin, values]");
    a.histogram.emplace_back(static_cast<int>(bin.at(0).integer(0, 1 << 20)),
                             bin.at(1).integer(1, INT64_MAX));
    if (i > 0 && a.histogram[i].first <= a.histogram[i - 1].first)
      bin.fail("bins must be in increasing order");
  }
  a.bias_values = r["bias_values"].integer(0, INT64_MAX);
  const JsonReader sums = r["bias_sums"];
  if (sums.arraySize() != a.bias_sums.size()) sums.fail("expected 6 sums");
  for (size_t i = 0; i < a.bias_sums.size(); ++i) {
    try {
      a.bias_sums[i] = check::ExactSum::fromText(sums.at(i).string());
    } catch (const std::invalid_argument& e) {
      sums.at(i).fail(e.what());
    }
  }
  return a;
}

}  // namespace

void agree(const JsonReader& r, bool computed) {
  if (r.boolean() != computed)
    r.fail(std::string("says ") + (computed ? "false" : "true") + ", but its numbers say " +
           (computed ? "it passes" : "it fails"));
}

json toJson(const check::Row& row) {
  json j{{"group", row.group}, {"name", row.name()}};
  addTermStats(j, row.stats);
  j["where"] = row.where;
  j["inputs"] = row.inputs;
  if (row.robustness) {
    j["robustness"] = true;
    j["enforced"] = row.enforced;
  }
  j["pass"] = row.pass();
  return j;
}

check::Row readRow(const JsonReader& r) { return readRowFields(r, true); }

json toJson(const check::PartialTerm& p) {
  json j = toJson(p.row);
  j.erase("pass");
  // The row leaves out the largest absolute error's value; a mapping's measurement of an
  // approximation by its |error| needs it (check/approximations.h).
  const check::WorstValue& w = p.row.stats.worst_absolute;
  j["worst_absolute"] = {{"worst", toJson(w, p.row.stats.components)},
                         {"absolute_error", number(w.absolute)}};
  j["state"] = toJson(p.state);
  return j;
}

check::PartialTerm readPartialTerm(const JsonReader& r) {
  json row = r.json();
  if (!row.is_object() || !row.contains("state") || !row.contains("worst_absolute"))
    r.fail("expected a row with its \"worst_absolute\" and \"state\"");
  check::PartialTerm p{{}, readAccumulatorState(r["state"])};
  row.erase("state");
  row.erase("worst_absolute");
  p.row = readRowFields(JsonReader(row, r.file(), r.path()), false);
  const JsonReader worst = r["worst_absolute"];
  worst.requireObject({"worst", "absolute_error"});
  p.row.stats.worst_absolute = readWorst(worst["worst"], p.row.stats.components);
  p.row.stats.worst_absolute.absolute = readNumber(worst["absolute_error"]);
  return p;
}

}  // namespace pbrcheck::reports
