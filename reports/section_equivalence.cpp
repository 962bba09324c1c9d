// Equivalence: the rows of every stage (a GLSL function against its reference twin), one generic
// table per stage and group, each run's figures side by side; and where a stage's rows carry
// error profiles (the BRDF's, over roughness and NoV), the profiles as plots.
#include <algorithm>
#include <cmath>

#include "reports/html.h"
#include "reports/sections.h"

namespace pbrcheck::reports {
namespace {

using html::format;

std::vector<std::string> groupsOf(const std::vector<const check::StageResult*>& stages) {
  std::vector<std::string> groups;
  for (const auto* s : stages)
    if (s)
      for (const auto& r : s->rows)
        if (std::find(groups.begin(), groups.end(), r.group) == groups.end())
          groups.push_back(r.group);
  return groups;
}

void rowTable(Page& page, const Runs& runs, const std::vector<const check::StageResult*>& stages,
              const std::string& group) {
  std::vector<std::string> names;
  for (const auto* s : stages)
    if (s)
      for (const auto& r : s->rows)
        if (r.group == group && std::find(names.begin(), names.end(), r.name()) == names.end())
          names.push_back(r.name());
  HtmlTable t;
  t.head = {"row"};
  for (size_t k = 0; k < stages.size(); ++k)
    for (const char* h : {"values", "max rel", "p99 rel", "max ULP", "err/tol", "bias", "verdict"})
      t.head.push_back(runs.label(h, k));
  if (runs.comparing()) t.head.push_back("err/tol B / A");
  t.head.push_back("worst at");
  for (const auto& name : names) {
    std::vector<HtmlTable::Cell> cells = {{name, ""}};
    std::vector<double> ratio;
    std::string where;
    for (const auto* s : stages) {
      const check::Row* r = s ? s->row(name, group) : nullptr;
      if (!r || r->group != group) {
        cells.push_back({"absent", "", 7});
        ratio.push_back(NAN);
        continue;
      }
      const auto& st = r->stats;
      cells.push_back({std::to_string(st.values), ""});
      cells.push_back({format(st.max_relative), ""});
      cells.push_back({format(st.p99_relative), ""});
      cells.push_back({std::to_string(st.max_ulp), ""});
      cells.push_back({format(st.max_bound_ratio), ""});
      cells.push_back(
          {st.bias.checked ? format(st.bias.ratio) : "-", st.bias.pass() ? "" : "fail"});
      cells.push_back(
          r->warning() ? HtmlTable::Cell{"warn", "fail"}
                       : HtmlTable::Cell{r->pass() ? "pass" : "FAIL", r->pass() ? "pass" : "fail"});
      ratio.push_back(st.max_bound_ratio);
      where = r->where;
    }
    if (runs.comparing()) cells.push_back({ratio[0] > 0 ? format(ratio[1] / ratio[0]) : "-", ""});
    cells.push_back({where, ""});
    t.add(cells);
  }
  page.table(t);
}

// Where the error lives: the largest error over tolerance in bins of roughness and of NoV, for
// every row that records it.
void profilePlots(Page& page, const Runs& runs,
                  const std::vector<const check::StageResult*>& stages, const std::string& id) {
  for (const auto& [axis, label] : std::vector<std::pair<std::string, std::string>>{
           {"by_roughness", "perceptual roughness"}, {"by_NoV", "NoV"}}) {
    nlohmann::json series = nlohmann::json::array();
    for (size_t k = 0; k < stages.size(); ++k) {
      if (!stages[k]) continue;
      for (const auto& r : stages[k]->rows) {
        const auto& p = axis == "by_roughness" ? r.stats.by_roughness : r.stats.by_NoV;
        if (p.empty()) continue;
        nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array();
        for (size_t b = 0; b < p.values.size(); ++b) {
          if (p.values[b] == 0) continue;
          x.push_back((static_cast<double>(b) + 0.5) / static_cast<double>(p.values.size()));
          y.push_back(std::isfinite(p.max_ratio[b]) ? nlohmann::json(p.max_ratio[b])
                                                    : nlohmann::json(nullptr));
        }
        series.push_back({{"label", r.name() + runs.suffix(k)},
                          {"x", x},
                          {"y", y},
                          {"style", k == 0 ? "-" : "--"}});
      }
    }
    if (series.empty()) continue;
    page.figure(page.plot({{"kind", "lines"},
                           {"title", "Largest error over tolerance against " + label},
                           {"xlabel", label},
                           {"ylabel", "max |gpu - ref| / tolerance"},
                           {"logy", true},
                           {"legend_columns", 4},
                           {"legend_below", true},
                           {"size", {6.4, 4.8}},
                           {"hline", {{"y", 1.0}, {"label", "tolerance"}}},
                           {"series", series}},
                          id + "_" + axis),
                "Every row's largest error over its tolerance in each of 20 bins of " + label +
                    " (pass below 1)");
  }
}

// The model a stage's rows were checked against, as its parameters record it (the BRDF stage's
// "model"), one line per run.
void modelLines(Page& page, const Runs& runs,
                const std::vector<const check::StageResult*>& stages) {
  for (size_t k = 0; k < stages.size(); ++k) {
    if (!stages[k] || !stages[k]->parameters.contains("model")) continue;
    std::string line = "Reference model" + runs.suffix(k) + ":";
    for (const auto& [key, value] : stages[k]->parameters["model"].items())
      line += " " + key + " " + (value.is_string() ? value.get<std::string>() : value.dump()) + ";";
    const auto& approximations = stages[k]->parameters.value("approximations", nlohmann::json());
    if (approximations.is_object() && !approximations.empty()) {
      line += " approximations declared:";
      for (const auto& [term, a] : approximations.items()) line += " " + term;
    }
    page.para(line, "note");
  }
}

// The robustness row's meaning, and the approximations of a mapping as accuracy measurements.
void brdfNotes(Page& page, const Runs& runs, const std::vector<const check::StageResult*>& stages) {
  for (const auto* s : stages)
    if (s && s->row("robustness")) {
      page.para(
          "robustness: NaN or Inf values of any row where the model is undefined or singular (V = "
          "-L, a mirror's delta, both directions on the horizon, a light at the point); such "
          "configurations are left out of the other rows. A finding is a warning ('warn') unless "
          "validate --strict made it a check (docs/TOLERANCES.md, Robustness).",
          "note");
      break;
    }
  if (!hasMeasurements(runs, "brdf")) return;
  page.heading("BRDF: approximations declared in the mapping");
  page.para(
      "Each term the mapping declares an approximation of the model is measured against the exact "
      "model (its largest error, where it occurs) with the user's threshold: an accuracy check, "
      "not an equivalence row. Every other row above is checked exactly around the shader's own "
      "values of the approximated terms (docs/BRING_YOUR_OWN_SHADER.md, Approximations).");
  accuracyTable(page, runs, "brdf");
}

}  // namespace

void equivalenceSection(Page& page, const Runs& runs) {
  const auto ids = stageIds(runs, [](const check::StageResult& s) { return !s.rows.empty(); });
  if (ids.empty()) return;
  page.section("equivalence", "Equivalence: the GLSL against its double-precision twin");
  page.para(
      "Each row is one GLSL function (its reference twin in reference/ has the same name) "
      "evaluated on the GPU and in double on the same float inputs. Tolerance: |gpu - ref| <= 2 x "
      "the fp32 error bound of the reference's own operations (GLSL 4.60 4.7.1) + FLT_MIN; "
      "err/tol below 1 passes. bias: the row's weighted mean signed relative error over its "
      "threshold, the largest mean a conforming GPU may give (docs/TOLERANCES.md); below 1 "
      "passes, '-' where the stage does not check it.");
  for (const auto& [id, title] : ids) {
    std::vector<const check::StageResult*> stages;
    for (const auto& set : runs.sets) stages.push_back(findStage(set, id).stage);
    for (const auto& group : groupsOf(stages)) {
      page.heading(title + (group.empty() ? "" : ": " + group));
      if (id == "brdf" && group.empty()) modelLines(page, runs, stages);
      rowTable(page, runs, stages, group);
    }
    if (id == "brdf") brdfNotes(page, runs, stages);
    profilePlots(page, runs, stages, id);
  }
  page.endSection();
}

}  // namespace pbrcheck::reports
