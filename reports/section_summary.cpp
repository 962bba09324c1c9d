// The summary: where each result set comes from, one line per part of each stage (its verdict,
// the check closest to failing, its value and where), and every check; with two sets, the checks
// whose verdict changed from A to B first.
#include <algorithm>
#include <cmath>
#include <map>

#include "reports/html.h"
#include "reports/sections.h"

namespace pbrcheck::reports {
namespace {

using html::format;
using Kind = check::CheckSummary::Kind;

// A check as the summary lists it, keyed so that two sets line up.
struct Check {
  std::string part;  // the line of the stages table it belongs to
  std::string key;   // stage, kind, group and name
  std::string name, where, shown;
  bool pass = true;
  double value = 0.0;
  check::CheckSummary summary;
};

std::string partOf(const check::StageResult& s, const check::CheckSummary& c) {
  switch (c.kind) {
    case Kind::kRow:
      return s.title + (c.group.empty() ? "" : ": " + c.group);
    case Kind::kMeasurement:
      return s.title + ": accuracy";
    case Kind::kMutants:
      return s.title + ": mutants";
  }
  return s.title;
}

std::vector<Check> checksOf(const ResultSet& set) {
  std::vector<Check> out;
  for (const auto& [file, stage] : stagesOf(set))
    for (const auto& c : stage->checks()) {
      Check k;
      k.part = partOf(*stage, c);
      k.key =
          stage->id + "/" + std::to_string(static_cast<int>(c.kind)) + "/" + c.group + "/" + c.name;
      k.name = c.group.empty() || c.kind == Kind::kRow ? c.name : c.name + " (" + c.group + ")";
      k.where = c.where;
      k.pass = c.pass;
      k.value = c.value;
      k.summary = c;
      if (c.kind == Kind::kMutants)
        k.shown = format(c.value) + "/" + format(c.threshold.value_or(0.0)) + " caught";
      else if (c.threshold) {
        const auto [value, threshold] = html::formatAgainst(c.value, *c.threshold);
        k.shown = value + " (threshold " + threshold + ")";
      } else
        k.shown = format(c.value);
      out.push_back(std::move(k));
    }
  return out;
}

void metaTable(Page& page, const Runs& runs) {
  HtmlTable t;
  t.cls = "meta";
  t.head.push_back("");
  for (size_t k = 0; k < runs.sets.size(); ++k)
    t.head.push_back(runs.comparing() ? runs.name(k) + ": " + runs.sets[k].label
                                      : runs.sets[k].label);
  auto row = [&](const std::string& name, auto value_of) {
    std::vector<HtmlTable::Cell> cells = {{name, ""}};
    for (const auto& set : runs.sets) cells.push_back({value_of(set), ""});
    t.add(cells);
  };
  row("GPU renderer", [](const ResultSet& s) { return s.provenance().gpu.renderer; });
  row("vendor", [](const ResultSet& s) { return s.provenance().gpu.vendor; });
  row("OpenGL", [](const ResultSet& s) { return s.provenance().gpu.version; });
  row("EGL platform", [](const ResultSet& s) { return s.provenance().gpu.platform; });
  row("driver", [](const ResultSet& s) { return s.provenance().gpu.driver; });
  row("pbrcheck", [](const ResultSet& s) {
    const auto& b = s.provenance().build;
    return b.commit.empty() ? b.version : b.version + " (" + b.commit + ")";
  });
  row("command", [](const ResultSet& s) {
    std::string all;
    for (const auto* f : s.documents())
      all += (all.empty() ? "" : "\n") + f->doc.provenance.invocation.command;
    if (s.bench && s.bench->context.count("command"))
      all += (all.empty() ? "" : "\n") + s.bench->context.at("command");
    return all;
  });
  row("date", [](const ResultSet& s) { return s.provenance().invocation.date; });
  row("machine", [](const ResultSet& s) { return s.provenance().invocation.machine; });
  page.table(t);
}

// One table of checks, each run's verdict and value side by side.
void checkTable(Page& page, const Runs& runs, const std::vector<const Check*>& a,
                const std::vector<const Check*>& b) {
  HtmlTable t;
  t.cls = "checks";
  t.head = {"part", "check"};
  for (size_t k = 0; k < runs.sets.size(); ++k) {
    t.head.push_back(runs.label("verdict", k));
    t.head.push_back(runs.label("worst", k));
  }
  if (runs.comparing()) t.head.push_back("B / A");
  t.head.push_back("where");
  for (size_t i = 0; i < a.size(); ++i) {
    const Check& c = a[i] ? *a[i] : *b[i];
    std::vector<HtmlTable::Cell> row = {{c.part, ""}, {c.name, ""}};
    for (const Check* x : runs.comparing() ? std::vector<const Check*>{a[i], b[i]}
                                           : std::vector<const Check*>{a[i]}) {
      if (!x) {
        row.push_back({"absent", ""});
        row.push_back({"", ""});
        continue;
      }
      row.push_back({x->pass ? "pass" : "FAIL", x->pass ? "pass" : "fail"});
      row.push_back({x->shown, ""});
    }
    if (runs.comparing())
      row.push_back({a[i] && b[i] && a[i]->value > 0 ? format(b[i]->value / a[i]->value) : "", ""});
    row.push_back({runs.comparing() && b[i] ? b[i]->where : c.where, ""});
    t.add(row);
  }
  page.table(t);
}

// One line per part: how many checks, how many fail, the closest to failing and where.
void partsTable(Page& page, const Runs& runs, const std::vector<std::vector<Check>>& checks) {
  std::vector<std::string> parts;
  for (const auto& run : checks)
    for (const auto& c : run)
      if (std::find(parts.begin(), parts.end(), c.part) == parts.end()) parts.push_back(c.part);
  HtmlTable t;
  t.cls = "stages";
  t.head = {"stage"};
  for (size_t k = 0; k < runs.sets.size(); ++k)
    for (const char* h : {"verdict", "closest to failing", "worst", "where"})
      t.head.push_back(runs.label(h, k));
  for (const auto& part : parts) {
    std::vector<HtmlTable::Cell> row = {{part, ""}};
    for (const auto& run : checks) {
      int n = 0, fails = 0;
      const Check* worst = nullptr;
      for (const auto& c : run) {
        if (c.part != part) continue;
        ++n;
        fails += c.pass ? 0 : 1;
        if (!worst || check::closerToFailing(c.summary, worst->summary)) worst = &c;
      }
      if (!worst) {
        row.push_back({"absent", "", 4});
        continue;
      }
      row.push_back({fails ? std::to_string(fails) + " of " + std::to_string(n) + " FAIL"
                           : std::to_string(n) + " pass",
                     fails ? "fail" : "pass"});
      row.push_back({worst->name, ""});
      row.push_back({worst->shown, ""});
      row.push_back({worst->where, ""});
    }
    t.add(row);
  }
  page.table(t);
}

// Matched by key; the verdicts that changed first, then the same, then those of one run only.
int comparison(Page& page, const Runs& runs, const std::vector<std::vector<Check>>& checks) {
  std::map<std::string, std::pair<const Check*, const Check*>> both;
  std::vector<std::string> order;
  for (int k = 0; k < 2; ++k)
    for (const auto& c : checks[static_cast<size_t>(k)]) {
      if (!both.count(c.key)) order.push_back(c.key);
      (k == 0 ? both[c.key].first : both[c.key].second) = &c;
    }
  std::vector<const Check*> ca, cb, sa, sb, oa, ob;
  for (const auto& key : order) {
    const auto [a, b] = both[key];
    if (!a || !b) {
      oa.push_back(a);
      ob.push_back(b);
      continue;
    }
    const bool changed = a->pass != b->pass;
    (changed ? ca : sa).push_back(a);
    (changed ? cb : sb).push_back(b);
  }
  page.heading("Verdicts that changed from A to B");
  if (ca.empty())
    page.para("None: every check run in both has the same verdict in both.");
  else
    checkTable(page, runs, ca, cb);
  page.beginDetails("Every check run in both, side by side (" + std::to_string(sa.size()) +
                    " with the same verdict)");
  checkTable(page, runs, sa, sb);
  page.endDetails();
  if (!oa.empty()) {
    page.beginDetails("Checks of one run only (" + std::to_string(oa.size()) + ")");
    checkTable(page, runs, oa, ob);
    page.endDetails();
  }
  return static_cast<int>(ca.size());
}

}  // namespace

SummaryCounts summarySection(Page& page, const Runs& runs) {
  page.section("summary", "Summary");
  std::vector<std::vector<Check>> checks;
  for (const auto& set : runs.sets) checks.push_back(checksOf(set));
  metaTable(page, runs);
  const auto& last = checks.back();
  SummaryCounts counts;
  counts.checks = static_cast<int>(last.size());
  for (const auto& c : last) counts.failed += c.pass ? 0 : 1;
  page.para(counts.failed ? std::to_string(counts.failed) + " of " + std::to_string(counts.checks) +
                                " checks fail" + (runs.comparing() ? " (B)" : "")
                          : "Every one of the " + std::to_string(counts.checks) + " checks passes" +
                                (runs.comparing() ? " (B)" : ""),
            counts.failed ? "verdict fail" : "verdict pass");
  partsTable(page, runs, checks);
  if (runs.comparing()) {
    counts.changed = comparison(page, runs, checks);
  } else {
    std::vector<const Check*> a;
    for (const auto& c : last) a.push_back(&c);
    std::stable_partition(a.begin(), a.end(), [](const Check* c) { return !c->pass; });
    page.beginDetails("Every check (" + std::to_string(a.size()) + ")", counts.failed > 0);
    checkTable(page, runs, a, std::vector<const Check*>(a.size(), nullptr));
    page.endDetails();
  }
  page.para(
      "worst: the largest error over its tolerance (below 1 passes) for equivalence rows; the "
      "measurement and its threshold for accuracy; the mutants caught out of those run. Every "
      "verdict is the one the command that made the result wrote.",
      "note");
  page.endSection();
  return counts;
}

}  // namespace pbrcheck::reports
