#include "check/stage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace pbrcheck::check {

int DataTable::column(std::string_view name) const {
  for (size_t c = 0; c < columns.size(); ++c)
    if (columns[c] == name) return static_cast<int>(c);
  return -1;
}

double DataTable::number(size_t row, int c) const {
  if (c < 0 || row >= rows.size() || static_cast<size_t>(c) >= rows[row].size()) return NAN;
  const Cell& cell = rows[row][static_cast<size_t>(c)];
  return std::holds_alternative<double>(cell) ? std::get<double>(cell) : NAN;
}

std::string DataTable::text(size_t row, int c) const {
  if (c < 0 || row >= rows.size() || static_cast<size_t>(c) >= rows[row].size()) return "";
  const Cell& cell = rows[row][static_cast<size_t>(c)];
  return std::holds_alternative<std::string>(cell) ? std::get<std::string>(cell) : "";
}

namespace {

// Where a row is closest to failing: its worst value, or its bias where that is nearer its limit.
std::string whereOf(const Row& r) {
  const BiasStats& b = r.stats.bias;
  if (!b.checked || b.ratio <= r.stats.max_bound_ratio) return r.where;
  char mean[32];
  std::snprintf(mean, sizeof mean, "%+.3g", b.mean);
  return "bias: mean relative error " + std::string(mean) + " over " + std::to_string(b.values) +
         " values";
}

}  // namespace

bool StageResult::pass() const {
  for (const auto& c : checks())
    if (!c.pass) return false;
  return true;
}

std::vector<CheckSummary> StageResult::checks() const {
  using Kind = CheckSummary::Kind;
  std::vector<CheckSummary> out;
  for (const auto& r : rows)
    out.push_back({Kind::kRow, r.group, r.name(), r.pass(), r.stats.closeness(),
                   r.stats.closeness(), std::nullopt, whereOf(r)});
  for (const auto& m : measurements) {
    if (!m.threshold) continue;
    const double closeness = *m.threshold > 0.0 ? m.value / *m.threshold
                             : m.value <= 0.0   ? 0.0
                                                : std::numeric_limits<double>::infinity();
    out.push_back(
        {Kind::kMeasurement, m.group, m.name, m.pass(), closeness, m.value, m.threshold, m.where});
  }
  if (!mutants.empty()) {
    CheckSummary c{Kind::kMutants,
                   "",
                   "mutants caught",
                   true,
                   0.0,
                   static_cast<double>(mutantsCaught()),
                   static_cast<double>(mutants.size()),
                   ""};
    std::string survivors;
    for (const auto& m : mutants) {
      if (!m.pass()) {
        c.pass = false;
        c.closeness = std::numeric_limits<double>::infinity();
        survivors += (survivors.empty() ? "" : ", ") + m.mutant.id;
      } else if (1.0 / m.margin() > c.closeness) {
        c.closeness = 1.0 / m.margin();
        c.where = "narrowest: " + m.mutant.id;
      }
    }
    if (!survivors.empty()) c.where = "survived: " + survivors;
    out.push_back(std::move(c));
  }
  return out;
}

bool closerToFailing(const CheckSummary& a, const CheckSummary& b) {
  if (a.pass != b.pass) return !a.pass;
  return a.closeness > b.closeness;
}

std::optional<CheckSummary> StageResult::closest() const {
  std::optional<CheckSummary> best;
  for (auto& c : checks())
    if (!best || closerToFailing(c, *best)) best = std::move(c);
  return best;
}

bool allPass(const std::vector<Row>& rows) {
  return std::all_of(rows.begin(), rows.end(), [](const Row& r) { return r.pass(); });
}

const Row* findRow(const std::vector<Row>& rows, std::string_view name, std::string_view group) {
  for (const auto& r : rows)
    if (r.name() == name && (group.empty() || r.group == group)) return &r;
  return nullptr;
}

const Row* StageResult::row(std::string_view name, std::string_view group) const {
  return findRow(rows, name, group);
}

const Measurement* StageResult::measurement(std::string_view name, std::string_view group) const {
  for (const auto& m : measurements)
    if (m.name == name && (group.empty() || m.group == group)) return &m;
  return nullptr;
}

const StageImage* StageResult::image(std::string_view image_id) const {
  for (const auto& i : images)
    if (i.id == image_id) return &i;
  return nullptr;
}

const DataTable* StageResult::table(std::string_view table_id) const {
  for (const auto& t : tables)
    if (t.id == table_id) return &t;
  return nullptr;
}

int StageResult::mutantsCaught() const {
  return static_cast<int>(
      std::count_if(mutants.begin(), mutants.end(), [](const auto& m) { return m.caught; }));
}

MutantOutcome mutantOutcome(const Mutant& mutant, const std::vector<Row>& rows,
                            const std::vector<Measurement>& measurements) {
  MutantOutcome out;
  out.mutant = mutant;
  for (const auto& r : rows) {
    if (!r.pass() &&
        std::find(out.caught_by.begin(), out.caught_by.end(), r.name()) == out.caught_by.end())
      out.caught_by.push_back(r.name());
    out.failures += r.stats.failures;
    out.max_bound_ratio = std::max(out.max_bound_ratio, r.stats.max_bound_ratio);
    if (r.stats.bias.checked) out.max_bias_ratio = std::max(out.max_bias_ratio, r.stats.bias.ratio);
  }
  for (const auto& m : measurements)
    if (!m.pass()) out.caught_by.push_back(m.name.substr(0, m.name.find(':')));
  out.caught = !out.caught_by.empty();
  return out;
}

MutantOutcome uncompiledMutant(const Mutant& mutant, const std::string& log) {
  MutantOutcome out;
  out.mutant = mutant;
  out.compiled = false;
  out.compile_log = log;
  return out;
}

void recordPart(StageResult& stage, const StagePart& part,
                std::optional<IndexRange> configurations) {
  if (part.shard.whole()) return;
  // A split stage runs its checks on its part of the sweep in every shard.
  stage.shard = ShardRecord{part.shard, configurations || part.checks(), {}, 0, configurations};
}

}  // namespace pbrcheck::check
