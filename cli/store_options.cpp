#include "cli/store_options.h"

#include <ostream>

#include "io/error.h"
#include "store/results_store.h"
#include "store/run_id.h"
#include "store/store_url.h"

namespace pbrcheck::cli {

void addStoreOptions(CLI::App& sub, StoreOptions& store) {
  sub.add_option_function<std::string>(
         "--store", validated([&store](const std::string& url) {
           store::parseStoreUrl(url);  // the form now; the connection after the run
           store.url = url;
         }),
         "Also write the run's results into a results store: sqlite:PATH or "
         "postgresql://USER@HOST:PORT/DB (docs/STORE.md)")
      ->type_name("URL");
  sub.add_option_function<std::string>(
         "--run-id",
         validated([&store](const std::string& id) { store.run_id = store::checkedRunId(id); }),
         "The run's id in the store (default: date, host, process and a random part); "
         "writing a run id again replaces that run")
      ->type_name("ID")
      ->needs("--store");
}

void addShardOption(CLI::App& sub, check::Shard& shard, const std::string& what) {
  sub.add_option_function<std::string>(
         "--shard", validated([&shard](const std::string& text) {
           shard = check::parseShard(text, "--shard");
         }),
         "Run shard K of N (1 <= K <= N): " + what +
             "; pbrcheck merge (or a report of the store) joins the N results into the "
             "unsharded one (docs/FLEET.md, \"Shards\")")
      ->type_name("K/N");
}

std::string runIdOf(const StoreOptions& store) {
  return store.run_id.empty() ? store::newRunId() : store.run_id;
}

std::string shardRunId(const std::string& run_id, const check::Shard& shard) {
  if (shard.whole()) return run_id;
  return run_id + ":" + std::to_string(shard.index + 1) + "of" + std::to_string(shard.count);
}

void checkShardStore(const StoreOptions& store, const check::Shard& shard) {
  if (!shard.whole() && !store.url.empty() && store.run_id.empty())
    throw InputError("--shard " + shard.text() +
                     " with --store needs --run-id: the shards of one run share its id");
}

void storeRun(const StoreOptions& store, const std::string& run_id,
              const check::ResultDocument& document, std::ostream& out) {
  if (store.url.empty()) return;
  auto results = store::ResultsStore::open(store.url);
  const check::Shard shard = document.shard.value_or(check::Shard{});
  const std::string id = shardRunId(run_id, shard);
  results.writeRun(id, shard.whole() ? "" : shard.text(), document);
  out << "Stored as run " << id << " in " << results.shown() << "\n";
}

void storeBench(const StoreOptions& store, const std::string& run_id, const std::string& tool,
                bool pass, const std::vector<store::BenchRecord>& records, std::ostream& out,
                const check::Shard& shard) {
  if (store.url.empty()) return;
  auto results = store::ResultsStore::open(store.url);
  const std::string id = shardRunId(run_id, shard);
  std::vector<store::BenchRecord> mine = records;
  for (auto& r : mine) r.run_id = id;
  results.writeBench(id, tool, shard.whole() ? "" : shard.text(), pass, mine);
  out << "Stored as run " << id << " in " << results.shown() << "\n";
}

}  // namespace pbrcheck::cli
