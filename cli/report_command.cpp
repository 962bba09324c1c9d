// `pbrcheck report RESULTS... -o DIR`: the HTML report of one result set, or the comparison of
// two (reports/html_report.h). Exit 0 when the (last) result set's checks all pass, 1 when one
// fails, 2 for bad input.
#include <iostream>

#include "cli/commands.h"
#include "io/error.h"
#include "reports/html_report.h"

namespace pbrcheck::cli {

void addReportCommand(CLI::App& app, ReportOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "report",
      "Write a self-contained HTML report (index.html, images, plots) of a result set, or compare "
      "two (A, then B): folders written by validate --out, render -o, bake -o, or bench --out "
      "JSON files");
  sub->add_option("results", o.results,
                  "One result set, or two to compare: a folder of results or a result file")
      ->required()
      ->expected(1, 2);
  sub->add_option("-o,--out", o.out, "The report's folder (replaced if it holds a previous report)")
      ->required();
  sub->add_flag("--quiet", o.quiet, "Print nothing but errors");
}

int runReport(const ReportOptions& o) {
  std::vector<reports::ResultSet> sets;
  for (const auto& r : o.results) sets.push_back(reports::loadResultSet(r));
  reports::ReportOutcome outcome;
  try {
    outcome = reports::writeReport(sets, o.out);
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
    std::cout << "report: " << outcome.checks << " checks, " << outcome.failed << " failing";
    if (sets.size() == 2) std::cout << ", " << outcome.changed << " verdicts changed from A to B";
    std::cout << "\n" << outcome.index.string() << "\n";
  }
  return outcome.failed ? kExitCheckFailed : kExitPass;
}

}  // namespace pbrcheck::cli
