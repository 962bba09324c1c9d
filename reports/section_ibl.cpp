// Image-based lighting: the split-sum table the equivalence bake computed (GPU, reference,
// error), the prefiltered levels of each environment, the accuracy measurements, the split sum's
// error over (NoV, roughness), the results of pbrcheck bake, and the white furnace.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "ibl/bake_output.h"
#include "reports/html.h"
#include "reports/sections.h"

namespace pbrcheck::reports {
namespace {

using html::format;
using Kind = check::StageImage::Kind;

void dfgTables(Page& page, const Runs& runs) {
  for (size_t k = 0; k < runs.sets.size(); ++k) {
    const auto [file, ibl] = findStage(runs.sets[k], "ibl");
    if (!ibl || !ibl->image("dfg_gpu") || !ibl->image("dfg_reference") || !ibl->image("dfg_error"))
      continue;
    page.heading("Split-sum table" + runs.suffix(k));
    page.para(
        "A (red) and B (green) of f0 A + B, NoV along x (0 left), perceptual roughness along y "
        "(0 at the top), as the equivalence bake of " +
        ibl->image("dfg_gpu")->group +
        " computed them; the error is |gpu - ref| / tolerance through the inferno colour map over "
        "log10 in [-4, 1] (yellow: at the tolerance). The table's oracles are measurements of "
        "the accuracy table below.");
    const std::string n = "dfg_" + std::to_string(k);
    page.imageRow(
        {{page.png(readStageImage(*file, *ibl->image("dfg_gpu"), 3), n + "_gpu"), "GPU"},
         {page.png(readStageImage(*file, *ibl->image("dfg_reference"), 3), n + "_reference"),
          "reference (double)"},
         {page.png(errorHeatMapOf(readStageImage(*file, *ibl->image("dfg_error"), 1)),
                   n + "_error"),
          "error / tolerance"}},
        true);
  }
}

void prefilteredLevels(Page& page, const Runs& runs) {
  for (size_t k = 0; k < runs.sets.size(); ++k) {
    const auto [file, ibl] = findStage(runs.sets[k], "ibl");
    if (!ibl) continue;
    std::vector<std::string> envs;
    for (const auto& im : ibl->images)
      if (im.id.rfind("prefiltered_", 0) == 0 &&
          std::find(envs.begin(), envs.end(), im.group) == envs.end())
        envs.push_back(im.group);
    for (size_t e = 0; e < envs.size(); ++e) {
      page.heading("Prefiltered levels: " + envs[e] + runs.suffix(k));
      std::vector<std::pair<std::string, std::string>> strip;
      for (const auto& im : ibl->images)
        if (im.id.rfind("prefiltered_", 0) == 0 && im.group == envs[e])
          strip.push_back({page.png(toneMapped(readStageImage(*file, im, 3)),
                                    "prefiltered_" + std::to_string(k) + "_" + im.id),
                           im.caption});
      page.imageRow(strip, true, true);
    }
    if (!envs.empty())
      page.para(
          "Each level as a horizontal cross (+Y above +Z; -X, +Z, +X, -Z; -Y below), Reinhard "
          "tone-mapped; err/tol: the level's equivalence row.",
          "note");
  }
}

}  // namespace

void accuracyTable(Page& page, const Runs& runs, const std::string& stage_id) {
  std::vector<const check::StageResult*> stages;
  for (const auto& set : runs.sets) stages.push_back(findStage(set, stage_id).stage);
  std::vector<std::pair<std::string, std::string>> keys;  // group, name
  for (const auto* s : stages)
    if (s)
      for (const auto& m : s->measurements)
        if (std::find(keys.begin(), keys.end(), std::pair(m.group, m.name)) == keys.end())
          keys.push_back({m.group, m.name});
  if (keys.empty()) return;
  HtmlTable t;
  t.head = {"measurement", "of"};
  for (size_t k = 0; k < stages.size(); ++k) t.head.push_back(runs.label("value", k));
  t.head.insert(t.head.end(), {"threshold", "verdict"});
  if (runs.comparing()) t.head.push_back("change");
  t.head.push_back("where");
  for (const auto& [group, name] : keys) {
    std::vector<HtmlTable::Cell> cells = {{name, ""}, {group, ""}};
    std::vector<double> values;
    const check::Measurement* last = nullptr;
    for (const auto* s : stages) {
      const check::Measurement* m = s ? s->measurement(name, group) : nullptr;
      values.push_back(m ? m->value : NAN);
      const std::string shown = !m             ? "-"
                                : m->threshold ? html::formatAgainst(m->value, *m->threshold).first
                                               : format(m->value);
      cells.push_back({shown, ""});
      if (m) last = m;
    }
    cells.push_back(
        {last && last->threshold ? html::formatAgainst(last->value, *last->threshold).second : "",
         ""});
    if (last && last->threshold)
      cells.push_back({last->pass() ? "pass" : "FAIL", last->pass() ? "pass" : "fail"});
    else
      cells.push_back({"figure", ""});
    if (runs.comparing()) cells.push_back({html::percent(values[1] / values[0] - 1.0), ""});
    cells.push_back({last ? last->where : "", ""});
    t.add(cells);
  }
  page.table(t);
}

namespace {

// The split sum as a heat map over (NoV, roughness) per environment: the signed relative error of
// largest magnitude over the normals measured, per cell.
void splitSumMaps(Page& page, const Runs& runs) {
  for (size_t k = 0; k < runs.sets.size(); ++k) {
    const auto* ibl = findStage(runs.sets[k], "ibl").stage;
    const check::DataTable* t = ibl ? ibl->table("split_sum") : nullptr;
    if (!t) continue;
    const int env = t->column("environment"), r = t->column("roughness"), nv = t->column("NoV"),
              err = t->column("relative_error");
    std::map<std::string, std::map<std::pair<double, double>, double>> grid;
    std::set<double> rough, nov;
    for (size_t i = 0; i < t->rows.size(); ++i) {
      double& cell = grid[t->text(i, env)][{t->number(i, r), t->number(i, nv)}];
      if (std::abs(t->number(i, err)) > std::abs(cell)) cell = t->number(i, err);
      rough.insert(t->number(i, r));
      nov.insert(t->number(i, nv));
    }
    int index = 0;
    for (const auto& [name, cells] : grid) {
      nlohmann::json z = nlohmann::json::array();
      for (double y : rough) {
        nlohmann::json row = nlohmann::json::array();
        for (double x : nov) {
          const auto it = cells.find({y, x});
          row.push_back(it == cells.end() ? nlohmann::json(nullptr) : nlohmann::json(it->second));
        }
        z.push_back(row);
      }
      page.figure(
          page.plot({{"kind", "heatmap"},
                     {"title", "Split-sum relative error, " + name + runs.suffix(k)},
                     {"xlabel", "NoV"},
                     {"ylabel", "perceptual roughness"},
                     {"zlabel", "(split - truth) / truth"},
                     {"x", std::vector<double>(nov.begin(), nov.end())},
                     {"y", std::vector<double>(rough.begin(), rough.end())},
                     {"z", z},
                     {"annotate", true},
                     {"format", "{:+.2f}"},
                     {"diverging", true},
                     {"size", {6.4, 4.2}}},
                    "split_sum_" + std::to_string(k) + "_" + std::to_string(index++)),
          "The split-sum approximation prefiltered(R) (A + B) against the full integral of a "
          "white metal's specular lobe over " +
              name +
              ", both in double: the signed relative error of largest magnitude over the normals "
              "measured, per (NoV, roughness) cell");
    }
  }
}

void bakes(Page& page, const Runs& runs) {
  for (size_t k = 0; k < runs.sets.size(); ++k) {
    const auto [file, bake] = findStage(runs.sets[k], "bake");
    if (!bake) continue;
    page.heading(bake->title + runs.suffix(k));
    std::vector<std::pair<std::string, std::string>> strip;
    for (const auto& im : bake->images) {
      const std::string name = "bake_" + std::to_string(k) + "_" + im.id;
      if (im.kind == Kind::kTable)
        strip.push_back({page.png(readStageImage(*file, im, 3), name), im.caption});
      else if (im.id.rfind("prefiltered_", 0) == 0)
        strip.push_back(
            {page.png(toneMapped(ibl::stackedToCross(readStageImage(*file, im, 3))), name),
             im.caption});
    }
    page.imageRow(strip, true, true);
    HtmlTable t;
    t.head = {"stage", "GPU time (ms)"};
    for (const auto& p : bake->timing.phases) t.add({{p.name, ""}, {format(p.seconds * 1e3), ""}});
    page.table(t);
  }
}

nlohmann::json furnaceSeries(const check::DataTable& t, const Runs& runs, size_t k) {
  const int r = t.column("roughness"), nv = t.column("NoV");
  std::map<double, std::vector<size_t>> by_nov;
  for (size_t i = 0; i < t.rows.size(); ++i) by_nov[t.number(i, nv)].push_back(i);
  nlohmann::json series = nlohmann::json::array();
  if (by_nov.empty()) return series;
  std::vector<double> picks = {by_nov.begin()->first,
                               std::next(by_nov.begin(), by_nov.size() / 2)->first,
                               by_nov.rbegin()->first};
  picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c"};
  for (size_t pick = 0; pick < picks.size(); ++pick)
    for (const auto& [key, label, style] :
         std::vector<std::tuple<const char*, const char*, const char*>>{
             {"albedo", "E(mu) quadrature", ":"},
             {"gpu_single_scatter", "GPU, single scattering", "-"},
             {"gpu_compensated", "GPU, energy compensation", "--"}}) {
      if (k == 1 && std::string(key) == "albedo") continue;
      nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array();
      for (size_t i : by_nov[picks[pick]]) {
        x.push_back(t.number(i, r));
        y.push_back(t.number(i, t.column(key)));
      }
      series.push_back(
          {{"label", std::string(label) + ", NoV " + format(picks[pick]) + runs.suffix(k)},
           {"x", x},
           {"y", y},
           {"style", style},
           {"color", colours[pick]},
           {"marker", k == 0 ? "o" : "x"}});
    }
  return series;
}

void furnace(Page& page, const Runs& runs) {
  nlohmann::json series = nlohmann::json::array();
  for (size_t k = 0; k < runs.sets.size(); ++k) {
    const auto* ibl = findStage(runs.sets[k], "ibl").stage;
    if (const check::DataTable* t = ibl ? ibl->table("furnace") : nullptr)
      for (auto& s : furnaceSeries(*t, runs, k)) series.push_back(std::move(s));
  }
  if (series.empty()) return;
  page.figure(page.plot({{"kind", "lines"},
                         {"title", "White furnace: a white metal in a uniform white environment"},
                         {"xlabel", "perceptual roughness"},
                         {"ylabel", "reflected radiance (1 = energy conserved)"},
                         {"legend_columns", 2},
                         {"size", {6.4, 4.4}},
                         {"series", series}},
                        "furnace"),
              "The energy a white metal reflects: single-scattering GGX loses energy as roughness "
              "grows (E(mu) < 1); the multiscatter compensation 1 + f0 (1 / (A + B) - 1) restores "
              "it to 1");
}

}  // namespace

void iblSection(Page& page, const Runs& runs) {
  const bool any = std::any_of(runs.sets.begin(), runs.sets.end(), [](const ResultSet& s) {
    return findStage(s, "ibl").stage || findStage(s, "bake").stage;
  });
  if (!any) return;
  page.section("ibl", "Image-based lighting");
  dfgTables(page, runs);
  prefilteredLevels(page, runs);
  if (hasMeasurements(runs, "ibl")) {
    page.heading("Accuracy against ground truth");
    page.para(
        "Measurements of the real-time approximations against converged integrals, each with its "
        "regression threshold (ibl/accuracy_thresholds.json) where it is a check: not equivalence "
        "checks. Figures without a threshold are shown for reading.");
    accuracyTable(page, runs, "ibl");
  }
  splitSumMaps(page, runs);
  bakes(page, runs);
  furnace(page, runs);
  page.endSection();
}

}  // namespace pbrcheck::reports
