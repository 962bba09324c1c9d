// Mutants: every seeded shader bug of every stage, with the rows that caught it and by how far.
#include <algorithm>
#include <map>

#include "reports/html.h"
#include "reports/sections.h"

namespace pbrcheck::reports {

void mutantsSection(Page& page, const Runs& runs) {
  const auto ids = stageIds(runs, [](const check::StageResult& s) { return !s.mutants.empty(); });
  if (ids.empty()) return;
  page.section("mutants", "Mutants: the checks catch seeded shader bugs");
  page.para(
      "Each mutant is a real shader bug seeded into the production GLSL (brdf/mutants.json, "
      "ibl/mutants.json, render/mutants.json); a mutant is caught when a row fails on it. err/tol "
      "is its largest error over the tolerance, bias the largest bias ratio of a row (a systematic "
      "mutant, a constant a few ULP off, is caught by the bias statistic where no value fails; "
      "docs/TOLERANCES.md).");
  HtmlTable t;
  t.head = {"stage", "mutant", "kind", "the bug"};
  for (size_t k = 0; k < runs.sets.size(); ++k)
    for (const char* h : {"verdict", "caught by", "err/tol", "bias"})
      t.head.push_back(runs.label(h, k));
  for (const auto& [id, title] : ids) {
    std::vector<const check::StageResult*> stages;
    for (const auto& set : runs.sets) stages.push_back(findStage(set, id).stage);
    std::vector<std::string> order;
    std::map<std::string, const check::Mutant*> what;
    for (const auto* s : stages)
      if (s)
        for (const auto& m : s->mutants)
          if (what.emplace(m.mutant.id, &m.mutant).second) order.push_back(m.mutant.id);
    for (const auto& mutant : order) {
      const check::Mutant& w = *what[mutant];
      std::vector<HtmlTable::Cell> cells = {
          {title, ""}, {mutant, ""}, {w.kind, ""}, {w.file + ": " + w.description, ""}};
      for (const auto* s : stages) {
        const check::MutantOutcome* m = nullptr;
        if (s)
          for (const auto& e : s->mutants)
            if (e.mutant.id == mutant) m = &e;
        if (!m) {
          cells.push_back({"not run", "", 4});
          continue;
        }
        std::string by;
        for (const auto& r : m->caught_by) by += (by.empty() ? "" : ", ") + r;
        cells.push_back({m->pass() ? "caught" : (m->compiled ? "SURVIVED" : "INVALID"),
                         m->pass() ? "pass" : "fail"});
        cells.push_back({m->compiled ? by : "does not compile", ""});
        cells.push_back({html::format(m->max_bound_ratio), ""});
        cells.push_back({m->max_bias_ratio > 0.0 ? html::format(m->max_bias_ratio) : "-", ""});
      }
      t.add(cells);
    }
  }
  page.table(t);
  page.endSection();
}

}  // namespace pbrcheck::reports
