#include "check/merge.h"

#include <algorithm>
#include <map>
#include <optional>

#include "check/brdf_mapping.h"
#include "io/error.h"

namespace pbrcheck::check {
namespace {

struct StagePiece {
  const ShardResult* from;
  const StageResult* stage;
};

// The shards' common identity: one command, one commit, one GPU and driver, N of N.
void checkOneRun(std::vector<ShardResult>& shards) {
  if (shards.empty()) throw InputError("merge: no results given");
  for (const auto& s : shards)
    if (!s.document.shard)
      throw InputError(s.name +
                       ": not a shard's result (it has no \"shard\"; validate --shard "
                       "K/N writes one)");
  std::sort(shards.begin(), shards.end(), [](const ShardResult& a, const ShardResult& b) {
    return a.document.shard->index < b.document.shard->index;
  });
  const ShardResult& first = shards.front();
  const int n = first.document.shard->count;
  for (const auto& s : shards) {
    const ResultDocument& d = s.document;
    auto differs = [&](const std::string& what, const std::string& mine,
                       const std::string& theirs) {
      throw InputError(s.name + ": " + what + " " + mine + ", but " + first.name + " " + theirs +
                       ": shards of one run come from one command, commit, GPU and driver");
    };
    if (d.shard->count != n)
      differs("is a shard of", std::to_string(d.shard->count), "of " + std::to_string(n));
    if (d.tool != first.document.tool) differs("is of", d.tool, "of " + first.document.tool);
    if (d.provenance.build.commit != first.document.provenance.build.commit)
      differs("was built from", d.provenance.build.commit,
              "from " + first.document.provenance.build.commit);
    const gpu::GpuInfo &g = d.provenance.gpu, &g0 = first.document.provenance.gpu;
    if (g.renderer != g0.renderer || g.driver != g0.driver || g.version != g0.version)
      differs("ran on", g.renderer + " (" + g.driver + ")",
              "on " + g0.renderer + " (" + g0.driver + ")");
  }
  for (size_t i = 1; i < shards.size(); ++i)
    if (shards[i].document.shard->index == shards[i - 1].document.shard->index)
      throw InputError(shards[i].name + " and " + shards[i - 1].name + " are both shard " +
                       shards[i].document.shard->text());
  for (int k = 0; k < n; ++k)
    if (static_cast<int>(shards.size()) <= k ||
        shards[static_cast<size_t>(k)].document.shard->index != k)
      throw InputError("merge: shard " + Shard{k, n}.text() + " is missing (" +
                       std::to_string(shards.size()) + " of " + std::to_string(n) + " given)");
}

// The stage ids in validate's order: those every run has first, then any other as they come.
std::vector<std::string> stageIds(const std::vector<ShardResult>& shards) {
  std::vector<std::string> ids;
  for (const char* id : {"brdf", "ibl", "frame"})
    for (const auto& s : shards)
      if (s.document.stage(id)) {
        ids.emplace_back(id);
        break;
      }
  for (const auto& s : shards)
    for (const auto& st : s.document.stages)
      if (std::find(ids.begin(), ids.end(), st.id) == ids.end()) ids.push_back(st.id);
  return ids;
}

[[noreturn]] void fail(const StagePiece& p, const std::string& problem) {
  throw InputError(p.from->name + ": stage " + p.stage->id + ": " + problem);
}

// Each mutant outcome at its index of the stage's list; every index exactly once.
std::vector<MutantOutcome> mergedMutants(const std::vector<StagePiece>& pieces) {
  const int64_t total = pieces.front().stage->shard->mutants_total;
  std::vector<std::optional<MutantOutcome>> placed(static_cast<size_t>(total));
  for (const auto& p : pieces) {
    const ShardRecord& r = *p.stage->shard;
    if (r.mutants_total != total && !r.mutants.empty())
      fail(p, "has " + std::to_string(r.mutants_total) + " mutants, " + pieces.front().from->name +
                  " " + std::to_string(total));
    for (size_t i = 0; i < r.mutants.size(); ++i) {
      auto& slot = placed[static_cast<size_t>(r.mutants[i])];
      if (slot) fail(p, "mutant " + std::to_string(r.mutants[i]) + " ran in two shards");
      slot = p.stage->mutants[i];
    }
  }
  std::vector<MutantOutcome> out;
  for (size_t i = 0; i < placed.size(); ++i) {
    if (!placed[i])
      throw InputError("merge: stage " + pieces.front().stage->id + ": mutant " +
                       std::to_string(i) + " ran in no shard");
    out.push_back(std::move(*placed[i]));
  }
  return out;
}

Timing mergedTiming(const std::vector<StagePiece>& pieces) {
  Timing t;
  for (const auto& p : pieces) {
    t.seconds += p.stage->timing.seconds;
    for (const auto& phase : p.stage->timing.phases) {
      auto it = std::find_if(t.phases.begin(), t.phases.end(),
                             [&](const Timing::Phase& x) { return x.name == phase.name; });
      if (it == t.phases.end())
        t.phases.push_back(phase);
      else
        it->seconds += phase.seconds;
    }
  }
  return t;
}

// The approximations a BRDF stage's parameters record (a mapping's), as the mapping gave them.
std::vector<Approximation> approximationsOf(const StageResult& stage, const std::string& name) {
  const nlohmann::json& recorded = stage.parameters.at("approximations");
  return parseApproximations(JsonReader(recorded, name, "/approximations"));
}

// Per term, the approximation that makes it a measurement (as check/approximations.h's
// ApproximatedRows assigns them: the first that claims the row), or null for a row.
std::vector<const Approximation*> approximationOf(const std::vector<Approximation>& approximations,
                                                  const std::vector<TermStats>& terms) {
  std::vector<const Approximation*> out(terms.size(), nullptr);
  for (size_t t = 0; t < terms.size(); ++t)
    for (const auto& a : approximations)
      for (const auto& row : rowsOf(a))
        if (row == terms[t].term && !out[t]) out[t] = &a;
  return out;
}

// The split sweep: the shards' ranges tile it in order, and each accumulator is the merge of the
// shards' in that order; the rows and measurements are made from the merged statistics as the
// unsharded check makes them (check/brdf_check.h brdfCheckOf).
void mergeSplitSweep(StageResult& out, const std::vector<StagePiece>& pieces) {
  const StagePiece& first = pieces.front();
  int64_t next = 0;
  for (const auto& p : pieces) {
    const auto& range = p.stage->shard->configurations;
    if (!range || range->begin != next)
      fail(p, "its configurations do not follow the last shard's");
    next = range->end;
    if (p.stage->parameters != first.stage->parameters)
      fail(p, "its parameters differ from " + first.from->name +
                  "'s (another sweep, model or shader): shards of one run have the same inputs");
    if (p.stage->partials.size() != first.stage->partials.size())
      fail(p, "has " + std::to_string(p.stage->partials.size()) + " partial terms, " +
                  first.from->name + " " + std::to_string(first.stage->partials.size()));
  }
  const auto count = out.parameters.at("sweep").at("count").get<int64_t>();
  if (next != count)
    throw InputError("merge: stage " + out.id + ": the shards cover " + std::to_string(next) +
                     " of the sweep's " + std::to_string(count) + " configurations");
  std::vector<TermStats> all;
  for (size_t t = 0; t < first.stage->partials.size(); ++t) {
    std::optional<TermAccumulator> acc;
    for (const auto& p : pieces) {
      const PartialTerm& part = p.stage->partials[t];
      if (part.row.name() != first.stage->partials[t].row.name())
        fail(p, "partial term " + std::to_string(t) + " is " + part.row.name() + ", not " +
                    first.stage->partials[t].row.name());
      const TermAccumulator a = TermAccumulator::resumed(part.row.stats, part.state);
      if (acc)
        acc->merge(a);
      else
        acc = a;
    }
    all.push_back(acc->finish());
  }
  const std::vector<Approximation> approximations = approximationsOf(out, first.from->name);
  const std::vector<const Approximation*> approximation_of = approximationOf(approximations, all);
  // A row's worst value is one shard's: its place and inputs come from that shard's partial.
  auto place = [&](Row& row) {
    for (const auto& p : pieces)
      for (const auto& part : p.stage->partials)
        if (part.row.name() == row.name() &&
            part.row.stats.worst.sample == row.stats.worst.sample &&
            part.row.stats.worst.component == row.stats.worst.component) {
          row.where = part.row.where;
          row.inputs = part.row.inputs;
          return;
        }
  };
  BrdfCheck check =
      brdfCheckOf(std::move(all), approximation_of, out.parameters.value("strict", false), place);
  out.rows = std::move(check.rows);
  out.measurements = std::move(check.approximations);
}

StageResult mergeStage(const std::vector<StagePiece>& pieces) {
  for (const auto& p : pieces)
    if (!p.stage->shard) fail(p, "has no shard record");
  const bool split = pieces.front().stage->shard->configurations.has_value();
  const StagePiece* owner = nullptr;  // the shard that ran the stage's own checks
  for (const auto& p : pieces) {
    if (p.stage->shard->configurations.has_value() != split)
      fail(p, "is split in some shards and not in others");
    if (split || !p.stage->shard->checks) continue;
    if (owner) fail(p, "its checks ran in " + owner->from->name + " too");
    owner = &p;
  }
  if (!split && !owner)
    throw InputError("merge: stage " + pieces.front().stage->id + ": no shard ran its checks");
  const StageResult& base = split ? *pieces.front().stage : *owner->stage;
  StageResult out = base;  // its checks, images and tables; not a shard's any more
  out.shard.reset();
  out.partials.clear();
  if (split) mergeSplitSweep(out, pieces);
  out.mutants = mergedMutants(pieces);
  out.timing = mergedTiming(pieces);
  return out;
}

}  // namespace

ResultDocument mergeShards(std::vector<ShardResult> shards) {
  checkOneRun(shards);
  ResultDocument out;
  out.tool = shards.front().document.tool;
  out.provenance = shards.front().document.provenance;
  out.merged_shards = static_cast<int>(shards.size());
  for (const std::string& id : stageIds(shards)) {
    std::vector<StagePiece> pieces;
    for (const auto& s : shards)
      if (const StageResult* st = s.document.stage(id)) pieces.push_back({&s, st});
    out.stages.push_back(mergeStage(pieces));
  }
  for (const auto& s : shards)
    out.gl_messages.insert(out.gl_messages.end(), s.document.gl_messages.begin(),
                           s.document.gl_messages.end());
  return out;
}

}  // namespace pbrcheck::check
