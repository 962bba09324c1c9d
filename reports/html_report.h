// `pbrcheck report`: one or two result sets (reports/report_inputs.h) as a self-contained folder,
// index.html with its images (PNG, through OpenImageIO: heat maps by its colour maps) and plots
// (SVG, drawn by matplotlib through reports/plots.py), viewable offline by opening the file.
//
// With one result set: a summary (every check's verdict, its worst error and where; the GPU,
// the pbrcheck commit, the date, the commands that reproduce it), then a section per stage.
// With two (A, then B: two GPUs or drivers, before and after a change): the same, side by side,
// every error and timing with its change from A to B, and the checks whose verdict changed first.
// With three or more (or `fleet`: the runs of a results store, reports/store_sets.h), the fleet
// page: a column per GPU and driver, every check's verdict as a heat map, the rows whose ULP
// differ, frame cost, the frames and their differences (reports/section_fleet.cpp).
// With a history store (reports/history_input.h), a History section: one trend plot per series
// with its interval and change points; with the store alone, the page is that section.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "reports/history_input.h"
#include "reports/report_inputs.h"

namespace pbrcheck::reports {

struct ReportOutcome {
  std::filesystem::path index;  // DIR/index.html
  int checks = 0, failed = 0;   // of the last result set
  int changed = 0;              // checks whose verdict differs between A and B
};

// Writes into a temporary folder beside `dir`, renamed into place when complete; an existing
// `dir` is replaced only when it is a previous report (holds index.html) or empty. InputError for
// a bad destination or when the plots cannot be drawn (python3 with matplotlib is needed), and
// for no result set and no history.
ReportOutcome writeReport(const std::vector<ResultSet>& runs, const std::filesystem::path& dir,
                          const std::optional<HistoryInput>& history = std::nullopt,
                          bool fleet = false);

std::filesystem::path plotsScript();  // reports/plots.py in the source tree

}  // namespace pbrcheck::reports
