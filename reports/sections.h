// The sections of `pbrcheck report`, each a free function over the page and the result sets. A
// section reads typed results (reports/report_inputs.h) and shows them; none computes a verdict.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "reports/history_input.h"
#include "reports/page.h"
#include "reports/report_inputs.h"

namespace pbrcheck::reports {

// One result set, or two compared (A, then B).
struct Runs {
  const std::vector<ResultSet>& sets;
  bool comparing() const { return sets.size() == 2; }
  std::string name(size_t k) const { return comparing() ? (k == 0 ? "A" : "B") : ""; }
  // `head` followed by " A" / " B" when comparing.
  std::string label(const std::string& head, size_t k) const {
    std::string s = head;
    if (comparing()) {
      s.push_back(' ');
      s.append(name(k));
    }
    return s;
  }
  // " (A)" / " (B)" when comparing, else "".
  std::string suffix(size_t k) const { return comparing() ? " (" + name(k) + ")" : ""; }
};

// What the summary found, for the command's exit code and its last line.
struct SummaryCounts {
  int checks = 0, failed = 0;  // of the last result set
  int changed = 0;             // checks whose verdict differs from A to B
};

SummaryCounts summarySection(Page& page, const Runs& runs);
void equivalenceSection(Page& page, const Runs& runs);
// The measurements of stage `stage_id` in every run, side by side, with their thresholds; and
// whether any run's stage has one.
void accuracyTable(Page& page, const Runs& runs, const std::string& stage_id);
bool hasMeasurements(const Runs& runs, const std::string& stage_id);
void iblSection(Page& page, const Runs& runs);
void mutantsSection(Page& page, const Runs& runs);
void framesSection(Page& page, const Runs& runs);
void benchSection(Page& page, const Runs& runs);
void reproduceSection(Page& page, const Runs& runs);
// Three or more sets, or a store's selection (reports/section_fleet.cpp): a column per set.
SummaryCounts fleetSection(Page& page, const Runs& runs);
// Each series of a history store: its trend, interval and change points (bench/change_points.h).
void historySection(Page& page, const HistoryInput& history);

// Shared by the sections: every stage of a set with the document it belongs to.
struct StageOf {
  const ResultFile* file;
  const check::StageResult* stage;
};
std::vector<StageOf> stagesOf(const ResultSet& set);
// A stage of `set` by id (the first), or nulls.
StageOf findStage(const ResultSet& set, const std::string& id);
// The stages of every set that `has` holds for: (id, title) by id, in the order first seen.
using StageId = std::pair<std::string, std::string>;
std::vector<StageId> stageIds(const Runs& runs, bool (*has)(const check::StageResult&));

// Images for looking at: Reinhard then sRGB (HDR radiance); |a - b| as a magma heat map of
// log10 over [-6, 0]; an error image as the inferno heat map of check/frame_check.h.
Image toneMapped(Image image);
Image differenceHeatMap(const Image& a, const Image& b);
Image errorHeatMapOf(const Image& error);
// A stage image of a result, read from its file.
Image readStageImage(const ResultFile& file, const check::StageImage& image, int channels);

}  // namespace pbrcheck::reports
