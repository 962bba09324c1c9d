// The fleet page (report of three or more result sets, or of a results store's selection): one
// column per GPU and driver. Where each comes from; every check's verdict and closeness to failing
// as a matrix coloured as a heat map; the equivalence rows whose ULP and relative error differ
// between columns; frame cost per column with its interval; each column's frames, their
// differences from the first column's and from the reference. Verdicts and closeness are the
// results' own: this file compares and colours, it decides nothing.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "bench/frame_figures.h"
#include "reports/html.h"
#include "reports/sections.h"

namespace pbrcheck::reports {
namespace {

using html::format;
using Cell = HtmlTable::Cell;

// heat0 (far from failing) .. heat9 (failing by 10x or more): log10 of closeness over [-4, 1].
std::string heatClass(double closeness) {
  if (!(closeness > 0)) return "heat0";
  const double t = (std::log10(closeness) + 4.0) / 5.0;
  const int bucket = static_cast<int>(std::floor(std::clamp(t, 0.0, 0.999) * 10.0));
  return "heat" + std::to_string(bucket);
}

struct CheckCells {
  std::string stage, name;
  std::vector<std::optional<check::CheckSummary>> by_set;
  double worst = 0.0;
};

// Every check of every set, lined up by stage, kind, group and name, the worst first.
std::vector<CheckCells> checkMatrix(const Runs& runs) {
  std::map<std::string, CheckCells> rows;
  std::vector<std::string> order;
  for (size_t k = 0; k < runs.sets.size(); ++k)
    for (const auto& [file, stage] : stagesOf(runs.sets[k]))
      for (const auto& c : stage->checks()) {
        const std::string key = stage->id + "/" + std::to_string(static_cast<int>(c.kind)) + "/" +
                                c.group + "/" + c.name;
        auto [it, fresh] = rows.try_emplace(key);
        if (fresh) {
          order.push_back(key);
          it->second.stage = stage->title;
          it->second.name = c.group.empty() ? c.name : c.name + " (" + c.group + ")";
          it->second.by_set.resize(runs.sets.size());
        }
        it->second.by_set[k] = c;
        it->second.worst = std::max(it->second.worst, c.pass ? c.closeness : INFINITY);
      }
  std::vector<CheckCells> out;
  for (const auto& key : order) out.push_back(rows[key]);
  std::stable_sort(out.begin(), out.end(),
                   [](const CheckCells& a, const CheckCells& b) { return a.worst > b.worst; });
  return out;
}

std::vector<std::string> columnHead(const Runs& runs, std::vector<std::string> first) {
  for (const auto& s : runs.sets) first.push_back(s.label);
  return first;
}

SummaryCounts verdictMatrix(Page& page, const Runs& runs) {
  SummaryCounts counts;
  page.heading("Verdicts");
  page.para(
      "Each check of each column: its verdict and how close it came to failing (err/tol for "
      "an equivalence row, value/threshold for a measurement; a check fails above 1), "
      "coloured by log10 of that closeness over [-4, 1]. The worst first; - where the "
      "column did not run the check.",
      "note");
  HtmlTable t{columnHead(runs, {"stage", "check"}), {}, "", {}};
  for (const CheckCells& row : checkMatrix(runs)) {
    std::vector<Cell> cells = {{row.stage, ""}, {row.name, ""}};
    for (const auto& c : row.by_set) {
      if (!c) {
        cells.push_back({"-", ""});
        continue;
      }
      ++counts.checks;
      if (!c->pass) ++counts.failed;
      cells.push_back({std::string(c->pass ? "pass " : "FAIL ") + format(c->closeness),
                       heatClass(c->pass ? c->closeness : std::max(c->closeness, 10.0))});
    }
    t.add(std::move(cells));
  }
  page.table(t);
  return counts;
}

// The equivalence rows (float GPU against the double reference) by column: the largest error in
// ULP and relative, marked where the columns differ: the terms in which the drivers' arithmetic
// differs.
void ulpTable(Page& page, const Runs& runs) {
  std::map<std::string, std::vector<const check::Row*>> rows;
  std::vector<std::string> order;
  for (size_t k = 0; k < runs.sets.size(); ++k)
    for (const auto& [file, stage] : stagesOf(runs.sets[k]))
      for (const check::Row& r : stage->rows) {
        const std::string key =
            stage->title + ": " + (r.group.empty() ? "" : r.group + ", ") + r.name();
        auto [it, fresh] = rows.try_emplace(key, runs.sets.size(), nullptr);
        if (fresh) order.push_back(key);
        it->second[k] = &r;
      }
  if (order.empty()) return;
  page.heading("Where the columns' arithmetic differs");
  HtmlTable t{columnHead(runs, {"equivalence row"}), {}, "", {}};
  int differing = 0;
  for (const auto& key : order) {
    std::set<int64_t> ulps;
    for (const auto* r : rows[key])
      if (r) ulps.insert(r->stats.max_ulp);
    const bool differs = ulps.size() > 1;
    differing += differs;
    std::vector<Cell> cells = {{key, differs ? "differs" : ""}};
    for (const auto* r : rows[key])
      cells.push_back(r ? Cell{std::to_string(r->stats.max_ulp) + " ULP, " +
                                   format(r->stats.max_relative) + " rel",
                               differs ? "differs" : ""}
                        : Cell{"-", ""});
    t.add(std::move(cells));
  }
  page.para(
      std::to_string(differing) + " of " + std::to_string(order.size()) +
          " equivalence rows differ between the columns in their largest error in ULP (marked): "
          "the same inputs, the same GLSL, different float arithmetic. Each stays within its "
          "tolerance where its verdict above passes.",
      "note");
  page.table(t);
}

// A column's frame times: from a bench file (the median of its repetitions with the median's
// order-statistic interval) or from a store (the stored median and interval).
std::map<std::string, std::string> frameCosts(const ResultSet& set,
                                              std::map<std::string, double>& ms) {
  std::map<std::string, std::string> out;
  if (set.bench)
    for (const auto& [name, run] : set.bench->runs) {
      const bench::MedianInterval m = bench::frameMs(set.bench->runs, name);
      out[run.name] = bench::describeMs(m);
      ms[run.name] = m.median;
    }
  for (const auto& r : set.stored_bench) {
    const bool bounded = r.low_ms < r.estimate_ms || r.high_ms > r.estimate_ms;
    std::string text = format(r.estimate_ms, 4) + " ms ";
    if (bounded)  // (appended: GCC 12's -Wrestrict misfires on "[" + std::string)
      text.append("[")
          .append(format(r.low_ms, 4))
          .append(", ")
          .append(format(r.high_ms, 4))
          .append("]");
    else
      text.append("[too few repetitions]");
    out[r.benchmark] = text;
    ms[r.benchmark] = r.estimate_ms;
  }
  return out;
}

void frameCostTable(Page& page, const Runs& runs) {
  std::vector<std::map<std::string, std::string>> shown;
  std::vector<std::map<std::string, double>> ms(runs.sets.size());
  std::set<std::string> names;
  for (size_t k = 0; k < runs.sets.size(); ++k) {
    shown.push_back(frameCosts(runs.sets[k], ms[k]));
    for (const auto& [name, text] : shown.back()) names.insert(name);
  }
  if (names.empty()) return;
  page.heading("Frame cost");
  page.para(
      "Each benchmark's median frame time with its 95% interval, and its ratio to the first "
      "column's median (runs at different times on different machines: a ratio of medians, "
      "not a paired comparison; for a verdict on one machine use bench --ab).",
      "note");
  HtmlTable t{columnHead(runs, {"benchmark"}), {}, "", {}};
  for (const auto& name : names) {
    std::vector<Cell> cells = {{name, ""}};
    for (size_t k = 0; k < runs.sets.size(); ++k) {
      const auto it = shown[k].find(name);
      if (it == shown[k].end()) {
        cells.push_back({"-", ""});
        continue;
      }
      std::string text = it->second;
      if (k > 0 && ms[0].count(name)) text += "; x" + format(ms[k][name] / ms[0][name]);
      cells.push_back({text, ""});
    }
    t.add(std::move(cells));
  }
  page.table(t);
}

// The validation frames: each column's GPU frame and its error against the reference, and its
// difference from the first column's frame.
void fleetFrames(Page& page, const Runs& runs) {
  std::vector<std::pair<std::string, std::string>> gpu_row, error_row, diff_row;
  std::optional<Image> first;
  for (size_t k = 0; k < runs.sets.size(); ++k) {
    const ResultSet& set = runs.sets[k];
    const auto [file, frame] = findStage(set, "frame");
    if (set.from_store || !frame || !frame->image("frame_gpu") || !frame->image("frame_error"))
      continue;
    const std::string n = "fleet_frame_" + std::to_string(k);
    gpu_row.push_back({page.copyPng(file->imagePath(*frame->image("frame_gpu")), n), set.label});
    error_row.push_back(
        {page.png(errorHeatMapOf(readStageImage(*file, *frame->image("frame_error"), 1)),
                  n + "_error"),
         set.label + ": error / tolerance against the reference"});
    const Image gpu = readStageImage(*file, *frame->image("frame_gpu"), 3);
    if (!first) {
      first = gpu;
    } else if (first->width == gpu.width && first->height == gpu.height) {
      diff_row.push_back({page.png(differenceHeatMap(*first, gpu), n + "_difference"),
                          "|" + set.label + " - " + runs.sets[0].label + "|"});
    }
  }
  const bool any_from_store = std::any_of(runs.sets.begin(), runs.sets.end(),
                                          [](const ResultSet& s) { return s.from_store; });
  if (gpu_row.empty() && !any_from_store) return;
  page.heading("Frames");
  if (any_from_store)
    page.para(
        "A run read from a store has its images in its own folder, not in the store: give "
        "the folders (report DIR DIR DIR ...) to see the frames.",
        "note");
  if (gpu_row.empty()) return;
  page.imageRow(gpu_row, true);
  page.imageRow(error_row, true);
  if (!diff_row.empty()) {
    page.para(
        "Differences between the columns' frames (display values), magma over log10 in "
        "[-6, 0].",
        "note");
    page.imageRow(diff_row, true);
  }
}

void columnsTable(Page& page, const Runs& runs) {
  HtmlTable t{
      {"column", "GPU (GL renderer)", "driver", "machine", "pbrcheck", "date"}, {}, "meta", {}};
  for (const auto& s : runs.sets) {
    const check::Provenance p = s.provenance();
    t.add({{s.label, ""},
           {p.gpu.renderer, ""},
           {p.gpu.driver, ""},
           {p.invocation.machine, ""},
           {p.build.commit, ""},
           {p.invocation.date, ""}});
  }
  page.table(t);
}

}  // namespace

SummaryCounts fleetSection(Page& page, const Runs& runs) {
  page.section("fleet", "Fleet: " + std::to_string(runs.sets.size()) + " GPUs and drivers");
  columnsTable(page, runs);
  const SummaryCounts counts = verdictMatrix(page, runs);
  page.para(std::to_string(counts.failed) + " of " + std::to_string(counts.checks) +
                " checks fail over the columns",
            counts.failed ? "verdict fail" : "verdict pass");
  ulpTable(page, runs);
  frameCostTable(page, runs);
  fleetFrames(page, runs);
  page.endSection();
  return counts;
}

}  // namespace pbrcheck::reports
