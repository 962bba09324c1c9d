// Mutants: every seeded shader bug of every stage, with the rows that caught it and by how far.
#include <algorithm>
#include <map>

#include "reports/html.h"
#include "reports/sections.h"

namespace pbrcheck::reports {

void mutantsSection(Page& page, const Runs& runs) {
  const auto ids =
      stageIds(runs, [](const check::StageResult& s) { return !s.mutants.empty(); });
  if (ids.empty()) return;
  page.section("mutants", "Mutants: the checks catch seeded shader bugs");
  page.para(
      "Each mutant is a real shader bug seeded into the production GLSL (brdf/mutants.json, "
      "ibl/mutants.json, render/mutants.json); a mutant is caught when a row fails on it. err/tol "
      "is its largest error over the tolerance: how far past the tolerance it is caught.");
  HtmlTable t;
  t.head = {"stage", "mutant", "the bug"};
  for (size_t k = 0; k < runs.sets.size(); ++k)
    for (const char* h : {"verdict", "caught by", "err/tol"}) t.head.push_back(runs.label(h, k));
  for (const auto& [id, title] : ids) {
    std::vector<const check::StageResult*> stages;
    for (const auto& set : runs.sets) stages.push_back(findStage(set, id).stage);
    std::vector<std::string> order;
    std::map<std::string, std::string> what;
    for (const auto* s : stages)
      if (s)
        for (const auto& m : s->mutants)
          if (what.emplace(m.mutant.id, m.mutant.file + ": " + m.mutant.description).second)
            order.push_back(m.mutant.id);
    for (const auto& mutant : order) {
      std::vector<HtmlTable::Cell> cells = {{title, ""}, {mutant, ""}, {what[mutant], ""}};
      for (const auto* s : stages) {
        const check::MutantOutcome* m = nullptr;
        if (s)
          for (const auto& e : s->mutants)
            if (e.mutant.id == mutant) m = &e;
        if (!m) {
          cells.push_back({"not run", "", 3});
          continue;
        }
        std::string by;
        for (const auto& r : m->caught_by) by += (by.empty() ? "" : ", ") + r;
        cells.push_back({m->pass() ? "caught" : (m->compiled ? "SURVIVED" : "INVALID"),
                         m->pass() ? "pass" : "fail"});
        cells.push_back({m->compiled ? by : "does not compile", ""});
        cells.push_back({html::format(m->max_bound_ratio), ""});
      }
      t.add(cells);
    }
  }
  page.table(t);
  page.endSection();
}

}  // namespace pbrcheck::reports
