// `pbrcheck report RESULTS... [--store sqlite:PATH] -o DIR`: the HTML report of one result set,
// or the comparison of two, and with --store the history of a history store
// (reports/html_report.h);
// --store alone makes a page of the history. Exit 0 when the (last) result set's checks all pass
// (or there is none), 1 when one fails, 2 for bad input.
#include <iostream>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "io/error.h"
#include "io/output_set.h"
#include "reports/html_report.h"

namespace pbrcheck::cli {
void addReportCommand(CLI::App& app, ReportOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "report",
      "Write a self-contained HTML report (index.html, images, plots) of a result set, or compare "
      "two (A, then B): folders written by validate --out, render -o, bake -o, or bench --out "
      "JSON files; with --store, the history of benchmark results too");
  sub->add_option("results", o.results,
                  "One result set, or two to compare: a folder of results or a result file "
                  "(none with --store: a page of the history alone)")
      ->expected(0, 2);
  sub->add_option("--store", o.store,
                  "A history store (sqlite:PATH, bench --store): a History section, each series' "
                  "trend with its interval and change points");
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
  for (const auto& r : o.results) sets.push_back(reports::loadResultSet(r));
  std::optional<reports::HistoryInput> history;
  if (!o.store.empty()) history = reports::loadHistory(o.store, o.filter);
  reports::ReportOutcome outcome;
  try {
    outcome = reports::writeReport(sets, o.out, history);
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
      if (sets.size() == 2) std::cout << ", " << outcome.changed << " verdicts changed from A to B";
      if (history) std::cout << "; ";
    }
    if (history) std::cout << history->series.size() << " series of " << history->store;
    std::cout << "\n" << outcome.index.string() << "\n";
  }
  return outcome.failed ? kExitCheckFailed : kExitPass;
}

}  // namespace pbrcheck::cli
