// `pbrcheck merge RESULTS... -o DIR`: the N results of a sharded run (validate --shard K/N, as
// folders of --out or files of --json; bench --shard K/N, as files of --out) joined into the
// unsharded result (check/merge.h, bench/merge_runs.h): validate.json with the images of the
// stages, and bench.json. Prints the merged result as validate does and exits as it would: 0
// when every check passes, 1 when one fails, 2 for shards that are not one run's.
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "bench/merge_runs.h"
#include "check/merge.h"
#include "cli/commands.h"
#include "cli/store_options.h"
#include "io/error.h"
#include "io/files.h"
#include "io/output_set.h"
#include "reports/report_inputs.h"
#include "reports/result_files.h"
#include "reports/terminal.h"

namespace pbrcheck::cli {
namespace {

namespace fs = std::filesystem;

// The shard's file that holds `image` of stage `stage_id`, by its pixel hash.
std::optional<fs::path> imageSource(const std::vector<reports::ResultFile>& shards,
                                    const std::string& stage_id, const check::StageImage& image) {
  for (const auto& f : shards)
    if (const check::StageResult* s = f.doc.stage(stage_id))
      if (const check::StageImage* im = s->image(image.id);
          im && im->pixel_sha1 == image.pixel_sha1)
        return f.imagePath(*im);
  return std::nullopt;
}

// The merged document's images from the shards that made them (a shard's --json names none).
void copyImages(const fs::path& staging, const check::ResultDocument& merged,
                const std::vector<reports::ResultFile>& shards) {
  for (const auto& stage : merged.stages)
    for (const auto& image : stage.images) {
      const auto from = imageSource(shards, stage.id, image);
      std::error_code ec;
      if (!from || !fs::is_regular_file(*from, ec))
        throw InputError("merge: the image " + image.file + " of stage " + stage.id +
                         " is not beside its shard's result (give the folders of validate --out)");
      fs::create_directories((staging / image.file).parent_path());
      fs::copy_file(*from, staging / image.file, ec);
      if (ec) throw InputError(from->string() + ": cannot copy into the merge: " + ec.message());
    }
}

}  // namespace

void addMergeCommand(CLI::App& app, MergeOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "merge",
      "Join the results of a sharded run (validate --shard K/N, bench --shard K/N) into the "
      "result of the run in one piece: the same counts, maxima, worst cases, percentiles and "
      "verdicts (docs/FLEET.md, \"Shards\")");
  sub->add_option("results", o.results,
                  "Every shard's result: the folders of validate --out (or its --json files) and "
                  "the files of bench --out, in any order")
      ->required()
      ->expected(1, -1);
  sub->add_option("-o,--out", o.out,
                  "The merged result's folder (validate.json and its images, bench.json), for "
                  "pbrcheck report: new, empty, or one pbrcheck wrote (replaced as a whole)")
      ->required();
  addStoreOptions(*sub, o.store);
  sub->add_flag("--quiet", o.quiet, "Print the verdict only");
}

int runMerge(const MergeOptions& o) {
  OutputSet set(o.out, "-o", "pbrcheck merge");
  if (!o.store.url.empty() && o.store.run_id.empty())
    throw InputError("merge --store needs --run-id: the id of the merged run");
  std::vector<reports::ResultFile> validates;
  std::vector<bench::ShardRun> benches;
  for (const auto& r : o.results) {
    reports::ResultSet in = reports::loadResultSet(r);
    if (in.render || in.render_check || in.bake)
      throw InputError(r + ": a result of render or bake: only validate and bench are sharded");
    if (in.validate) validates.push_back(std::move(*in.validate));
    if (in.bench)
      benches.push_back({in.bench->file.string(), bench::readBenchmarkFile(in.bench->file)});
  }
  std::ostream& out = std::cout;
  bool pass = true;
  std::optional<check::ResultDocument> merged;
  if (!validates.empty()) {
    std::vector<check::ShardResult> shards;
    for (const auto& f : validates) shards.push_back({f.file.string(), f.doc});
    merged = check::mergeShards(std::move(shards));
    copyImages(set.staging(), *merged, validates);
    if (!o.quiet) {
      reports::printProvenance(out, merged->provenance);
      for (const auto& stage : merged->stages) reports::printStage(out, stage);
    }
    reports::writeResultFolder(set.staging(), *merged, "validate.json");
    pass = merged->pass();
  }
  std::optional<bench::ShardRun> bench_merged;
  if (!benches.empty()) {
    bench_merged = bench::mergeShardRuns(std::move(benches));
    writeFileAtomic(set.staging() / "bench.json", bench_merged->json.dump(2) + "\n");
  }
  set.commit();
  if (merged) {
    reports::printVerdict(out, "merge", *merged);
    storeRun(o.store, runIdOf(o.store), *merged, out);
  }
  if (bench_merged && !o.quiet)
    out << "merge: bench: " << bench_merged->benchmarks << " benchmarks of " << bench_merged->shards
        << " shards in " << (fs::path(o.out) / "bench.json").string() << "\n";
  return pass ? kExitPass : kExitCheckFailed;
}

}  // namespace pbrcheck::cli
