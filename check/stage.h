// The result model of every check: a stage (validate's BRDF, IBL and frame stages, render's pixel
// check, a bake) has an id and a title and returns a StageResult. Its checks are of two kinds,
// never mixed: equivalence rows (a GLSL function against its reference twin, whose name the row
// takes) and accuracy measurements (an approximation against converged truth, with a threshold);
// and the mutants that prove the rows catch bugs. Images, data tables (for figures) and the
// stage's timing come with it. The CLI prints a StageResult, reports/result_json.h writes and
// reads it, and the report shows it: none of them computes a verdict.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "check/mutant.h"
#include "check/shard.h"
#include "check/term_stats.h"
#include "io/image_io.h"
#include "util/progress.h"
#include "util/stopwatch.h"

namespace pbrcheck::check {

// An equivalence row: the GPU's values of one function against its reference twin.
struct Row {
  std::string group;   // a heading within the stage ("bake, builtin:sky"), or empty
  TermStats stats;     // stats.term is the row's name: the twin's, e.g. "D_GGX"
  std::string where;   // where the worst value lies: "sample 123, F.r", "pixel (3, 4), sphere"
  std::string inputs;  // that value's inputs in full, where the stage can say them
  // A robustness row counts a shader's NaN and Inf where the model is undefined or singular
  // (check/robustness.h): a warning, unless `enforced` (validate --strict) makes it a check.
  bool robustness = false;
  bool enforced = true;
  const std::string& name() const { return stats.term; }
  bool pass() const { return stats.pass() || (robustness && !enforced); }
  bool warning() const { return !stats.pass() && pass(); }
};

// An accuracy measurement. With a threshold it is a check (value <= threshold passes); without
// one it is a figure the stage reports alongside.
struct Measurement {
  std::string group, name;
  double value = 0.0;
  std::optional<double> threshold;
  std::string where;
  bool pass() const { return !threshold || value <= *threshold; }
};

// An image behind a stage's checks, written with the result (reports/result_json.h).
struct StageImage {
  enum class Kind {
    kRadiance,  // linear HDR values (an environment's level, a linear frame)
    kDisplay,   // display values in [0, 1]
    kError,     // per texel, the largest |gpu - ref| / tolerance (1 channel)
    kTable,     // a table's values (the split-sum DFG table: A, B)
  };
  std::string id;  // unique within the stage, e.g. "dfg_gpu"
  std::string group, caption;
  Kind kind = Kind::kRadiance;
  std::string file;  // where it is written, relative to the result's folder, ".exr" or ".png"
  ExrWriteOptions exr{.half = false};
  Image image;                // the pixels; empty in a result read back
  int width = 0, height = 0;  // of the image as written
  std::string pixel_sha1;     // io/image_io.h pixelHash, set when written
};

// Numbers for a figure (the white-furnace curve, the split-sum error grid): named columns, a
// number or a text per cell.
struct DataTable {
  using Cell = std::variant<double, std::string>;
  std::string id, title;
  std::vector<std::string> columns;
  std::vector<std::vector<Cell>> rows;
  int column(std::string_view name) const;         // -1 where absent
  double number(size_t row, int column) const;     // NaN where not a number
  std::string text(size_t row, int column) const;  // "" where not a text
};

struct Timing {
  struct Phase {
    std::string name;
    double seconds = 0.0;
  };
  double seconds = 0.0;
  std::vector<Phase> phases;  // where the time went
};

// A shard's part of an accumulated check (check/shard.h): one accumulator's statistics as a row
// (its worst value's place in `where` and `inputs`) and what a merge needs besides
// (check/merge.h).
struct PartialTerm {
  Row row;
  AccumulatorState state;
};

// One check of a stage, as a summary lists it.
struct CheckSummary {
  enum class Kind { kRow, kMeasurement, kMutants };
  Kind kind = Kind::kRow;
  std::string group, name;
  bool pass = true;
  // How close to failing: err/tol for a row, value / threshold for a measurement; for the
  // mutants, 1 / err/tol of the one caught most narrowly, or infinity where one survived. A check
  // fails above 1.
  double closeness = 0.0;
  double value = 0.0;               // err/tol, the measurement, or the mutants caught
  std::optional<double> threshold;  // of a measurement; the mutants run
  std::string where;
};

// Whether `a` is closer to failing than `b`: a failure before every pass, then the larger
// closeness. The one ranking of checks (StageResult::closest, the report's summary).
bool closerToFailing(const CheckSummary& a, const CheckSummary& b);

struct StageResult {
  std::string id, title;
  nlohmann::json parameters = nlohmann::json::object();  // the stage's inputs, as given
  std::vector<Row> rows;
  std::vector<Measurement> measurements;
  std::vector<MutantOutcome> mutants;  // empty where the stage ran none
  std::vector<StageImage> images;
  std::vector<DataTable> tables;
  Timing timing;
  // In a shard's result (validate --shard): what of the stage it ran, and where the stage's sweep
  // is split between the shards, every accumulator's partial statistics in order (the rows and
  // measurements are then this shard's alone).
  std::optional<ShardRecord> shard;
  std::vector<PartialTerm> partials;

  bool pass() const;
  // Every check: the rows, the measurements with a threshold, and the mutants as one check.
  std::vector<CheckSummary> checks() const;
  // The check closest to failing (the worst failure where one fails); empty without checks.
  std::optional<CheckSummary> closest() const;

  const Row* row(std::string_view name, std::string_view group = {}) const;
  const Measurement* measurement(std::string_view name, std::string_view group = {}) const;
  const StageImage* image(std::string_view image_id) const;
  const DataTable* table(std::string_view table_id) const;
  int mutantsCaught() const;
};

// Whether every row passes, and a row by name (and group, where given): the one implementation,
// for a StageResult and for the intermediate results that hold rows (check/frame_check.h).
bool allPass(const std::vector<Row>& rows);
const Row* findRow(const std::vector<Row>& rows, std::string_view name,
                   std::string_view group = {});

// A mutant's outcome from the rows (and measurements) a stage computed with it in place.
MutantOutcome mutantOutcome(const Mutant& mutant, const std::vector<Row>& rows,
                            const std::vector<Measurement>& measurements = {});
// A mutant that does not compile: the validator cannot have caught it.
MutantOutcome uncompiledMutant(const Mutant& mutant, const std::string& log);

// Each mutant of `part` through `run(mutant) -> MutantOutcome` into `stage.mutants` (and their
// indices into stage.shard, where the stage is a shard's), as a progress phase `label` and the
// timing phase `phase`.
template <class Run>
void runMutants(StageResult& stage, const std::vector<Mutant>& mutants, const StagePart& part,
                const std::string& label, const std::string& phase, util::Progress& progress,
                Run&& run) {
  const util::Stopwatch clock;
  std::vector<size_t> mine;
  for (size_t i = 0; i < mutants.size(); ++i)
    if (part.runsMutant(i)) mine.push_back(i);
  if (stage.shard) stage.shard->mutants_total = static_cast<int64_t>(mutants.size());
  progress.start(label, static_cast<int64_t>(mine.size()));
  for (const size_t i : mine) {
    stage.mutants.push_back(run(mutants[i]));
    if (stage.shard) stage.shard->mutants.push_back(static_cast<int64_t>(i));
    progress.advance();
  }
  progress.finish();
  stage.timing.phases.push_back({phase, clock.seconds()});
}

// The record of `part` on a stage of a shard (a split one where `configurations` is its part of
// the sweep); nothing for an unsharded run.
void recordPart(StageResult& stage, const StagePart& part,
                std::optional<IndexRange> configurations = std::nullopt);

// A row from an accumulator; `where(sample)` names the worst value's place.
template <class Where>
Row makeRow(const TermAccumulator& acc, std::string group, Where&& where) {
  Row row{std::move(group), acc.finish(), "", ""};
  if (row.stats.worst.sample >= 0) row.where = where(row.stats.worst.sample);
  return row;
}

}  // namespace pbrcheck::check
