// History: each series of a history store (reports/history_input.h) as a trend of its estimates
// against the run, the confidence interval [low_ms, high_ms] shaded, and its change points
// marked, found by bench/change_points.h with the options `pbrcheck history` defaults to
// (cli/history_command.h). A change point is a property of the stored series, as pbrcheck history
// lists it; the report adds no verdict of its own.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/change_points.h"
#include "reports/html.h"
#include "reports/sections.h"

namespace pbrcheck::reports {
namespace {

using html::format;

constexpr int kMostTicks = 8;  // labels on the run axis, each a commit and a date

std::string shortCommit(const std::string& commit) {
  return commit.empty() ? "?" : commit.substr(0, 12);
}

// Milliseconds as pbrcheck history prints them: "10.364".
std::string ms(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", x);
  return buf;
}

std::string pValue(double p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", p);
  return buf;
}

// "+20.1%, p 3.4e-09": the step of a change point in % of the mean before, and its p-value.
std::string stepLabel(const bench::ChangePoint& c) {
  return html::percent(c.step) + ", p " + pValue(c.p_value);
}

// The runs numbered from 1; a tick every so many runs and one at the last (instead of the tick
// before it where that is close), each labelled "commit\ndate".
nlohmann::json runTicks(const std::vector<store::BenchRecord>& runs) {
  const int n = static_cast<int>(runs.size());
  const int every = std::max(1, (n + kMostTicks - 1) / kMostTicks);
  std::vector<int> ticks;
  for (int i = 0; i < n; i += every) ticks.push_back(i);
  if (!ticks.empty() && ticks.back() != n - 1) {
    if (ticks.size() > 1 && n - 1 - ticks.back() < (every + 1) / 2) ticks.pop_back();
    ticks.push_back(n - 1);
  }
  nlohmann::json at = nlohmann::json::array(), labels = nlohmann::json::array();
  for (int i : ticks) {
    const auto& r = runs[static_cast<size_t>(i)];
    at.push_back(i + 1);
    labels.push_back(shortCommit(r.commit) + "\n" + r.date.substr(0, 10));
  }
  return {{"at", at}, {"labels", labels}};
}

nlohmann::json trendPlot(const HistorySeries& s, const std::vector<bench::ChangePoint>& changes) {
  nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array();
  nlohmann::json low = nlohmann::json::array(), high = nlohmann::json::array();
  for (size_t i = 0; i < s.runs.size(); ++i) {
    x.push_back(i + 1);
    y.push_back(s.runs[i].estimate_ms);
    low.push_back(s.runs[i].low_ms);
    high.push_back(s.runs[i].high_ms);
  }
  nlohmann::json vlines = nlohmann::json::array();
  for (const auto& c : changes)  // between run c.index and run c.index + 1 (numbered from 1)
    vlines.push_back({{"x", c.index + 0.5}, {"label", stepLabel(c)}});
  return {{"kind", "lines"},
          {"title", s.benchmark},
          {"xlabel", "run (commit, date)"},
          {"ylabel", "ms"},
          {"size", {7.2, 3.6}},
          {"series", {{{"label", "estimate (median)"}, {"x", x}, {"y", y}}}},
          {"bands", {{{"label", "interval"}, {"x", x}, {"low", low}, {"high", high}}}},
          {"vlines", vlines},
          {"xticks", runTicks(s.runs)}};
}

// "run 16, c15 (2026-01-08T12:00:00Z): +20.1%, p 3.4e-09; ...", or why there is none.
std::string changesText(const HistorySeries& s, const std::vector<bench::ChangePoint>& changes,
                        const bench::ChangePointOptions& options) {
  if (changes.empty())
    return static_cast<int>(s.runs.size()) < 2 * options.min_segment
               ? "too few runs to look for one (" + std::to_string(2 * options.min_segment) +
                     " needed)"
               : "none";
  std::string text;
  for (const auto& c : changes) {
    const auto& after = s.runs[static_cast<size_t>(c.index)];
    text += (text.empty() ? "" : "; ") + std::string("run ") + std::to_string(c.index + 1) + ", " +
            shortCommit(after.commit) + " (" + after.date + "): " + stepLabel(c) + " (" +
            ms(c.mean_before) + " -> " + ms(c.mean_after) + " ms)";
  }
  return text;
}

void seriesOf(Page& page, const HistorySeries& s, size_t k,
              const bench::ChangePointOptions& options) {
  std::vector<double> estimates;
  for (const auto& r : s.runs) estimates.push_back(r.estimate_ms);
  const auto changes = bench::changePoints(estimates, options);
  page.heading(s.benchmark);
  page.figure(page.plot(trendPlot(s, changes), "history_" + std::to_string(k)),
              "The estimate of each run with its interval shaded; a dotted line marks each "
              "change point, labelled with its step and p-value");
  const auto& last = s.runs.back();
  HtmlTable t;
  t.cls = "history";
  t.head = {"runs", "last estimate (ms) [interval]", "last run", "changes"};
  t.add({{std::to_string(s.runs.size()), ""},
         {ms(last.estimate_ms) + " [" + ms(last.low_ms) + ", " + ms(last.high_ms) + "]", ""},
         {shortCommit(last.commit) + ", " + last.date + ", " + last.clock, ""},
         {changesText(s, changes, options), ""}});
  page.table(t);
}

}  // namespace

void historySection(Page& page, const HistoryInput& history) {
  page.section("history", "History");
  const bench::ChangePointOptions options;  // pbrcheck history's defaults
  page.para("The series of the history store " + history.store +
            (history.filter.empty() ? "" : " matching --filter " + history.filter) +
            ", each run's estimate (the median) with its confidence interval, and the change "
            "points pbrcheck history lists: E-divisive means with Welch's t-test, alpha " +
            format(options.alpha) + ", at least " + std::to_string(options.min_segment) +
            " runs either side (bench/change_points.h; docs/BENCHMARKS.md, \"History and change "
            "points\").");
  if (history.series.empty())
    page.para("No series" + std::string(history.filter.empty() ? "" : " matches the filter") + ".",
              "note");
  for (size_t k = 0; k < history.series.size(); ++k) seriesOf(page, history.series[k], k, options);
  page.endSection();
}

}  // namespace pbrcheck::reports
