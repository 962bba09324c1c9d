// `pbrcheck report RESULTS... [--store URL] -o DIR`: the HTML report of one result set, the
// comparison of two, or the fleet page of more (reports/html_report.h); with --store the history
// of its benchmarks. `report --store URL [--select EXPR] -o DIR` alone: the fleet page of the
// store's runs (reports/store_sets.h) and its history. Exit 0 when the (last) result set's checks
// all pass (on the fleet page: every column's), 1 when one fails, 2 for bad input.
#include <iostream>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "io/error.h"
#include "io/output_set.h"
#include "reports/html_report.h"
#include "reports/store_sets.h"

namespace pbrcheck::cli {
void addReportCommand(CLI::App& app, ReportOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "report",
      "Write a self-contained HTML report (index.html, images, plots) of a result set, or compare "
      "two (A, then B): folders written by validate --out, render -o, bake -o, or bench --out "
      "JSON files; three or more side by side (a fleet); with --store, a results store's runs "
      "and the history of its benchmark results");
  sub->add_option("results", o.results,
                  "One result set, two to compare, or more side by side: a folder of results or a "
                  "result file (none with --store: the store's runs)")
      ->expected(0, -1);
  sub->add_option("--store", o.store,
                  "A results store (sqlite:PATH or postgresql://..., docs/STORE.md): without "
                  "result sets, its runs side by side, one column per GPU and driver; and a "
                  "History section, each benchmark's trend with its interval and change points");
  sub->add_option("--select", o.select,
                  "The store's runs to show: FIELD=VALUE, FIELD!=VALUE or FIELD~REGEX, joined by "
                  "commas (fields run_id, tool, date, commit, machine, gpu, driver, shard, pass)")
      ->needs("--store");
  sub->add_option("--filter", o.filter,
                  "Series of the store to show (a POSIX extended regular expression, as bench "
                  "--filter)")
      ->needs("--store");
  sub->add_option("-o,--out", o.out,
                  "The report's folder: new, empty, or one pbrcheck wrote (replaced as a whole)")
      ->required();
  sub->add_flag("--quiet", o.quiet, "Print nothing but errors");
}

int runReport(const ReportOptions& o) {
  checkOutputFolderDestination(outputFolderPath(o.out, "-o"), o.out, "-o");  // before any work
  std::vector<reports::ResultSet> sets;
  if (o.results.empty() && o.store.empty())
    throw InputError("report: give one result set, or two to compare (A, then B), or --store");
  if (!o.select.empty() && !o.results.empty())
    throw InputError(
        "report: --select picks runs of the store; give result sets or --select, "
        "not both");
  for (const auto& r : o.results) sets.push_back(reports::loadResultSet(r));
  const bool fleet = o.results.empty() && !o.store.empty();
  if (fleet) sets = reports::loadStoreSets(o.store, o.select);
  std::optional<reports::HistoryInput> history;
  if (!o.store.empty()) history = reports::loadHistory(o.store, o.filter);
  reports::ReportOutcome outcome;
  try {
    outcome = reports::writeReport(sets, o.out, history, fleet && !sets.empty());
  } catch (const nlohmann::json::exception& e) {
    // A value of the wrong type in a result (its structure is checked when it is read).
    std::string files;
    for (const auto& s : sets) {
      for (const auto* r : s.documents()) files += (files.empty() ? "" : ", ") + r->file.string();
      if (s.bench) files += (files.empty() ? "" : ", ") + s.bench->file.string();
    }
    throw InputError(files + ": malformed result: " + e.what());
  }
  if (!o.quiet) {
    std::cout << "report: ";
    if (!sets.empty()) {
      std::cout << outcome.checks << " checks, " << outcome.failed << " failing";
      if (sets.size() == 2 && !fleet)
        std::cout << ", " << outcome.changed << " verdicts changed from A to B";
      if (fleet || sets.size() > 2) std::cout << " over " << sets.size() << " columns";
      if (history) std::cout << "; ";
    }
    if (history) std::cout << history->series.size() << " series of " << history->store;
    std::cout << "\n" << outcome.index.string() << "\n";
  }
  return outcome.failed ? kExitCheckFailed : kExitPass;
}

}  // namespace pbrcheck::cli
