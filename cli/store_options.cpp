#include "cli/store_options.h"

#include <ostream>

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

std::string runIdOf(const StoreOptions& store) {
  return store.run_id.empty() ? store::newRunId() : store.run_id;
}

void storeRun(const StoreOptions& store, const std::string& run_id,
              const check::ResultDocument& document, std::ostream& out) {
  if (store.url.empty()) return;
  auto results = store::ResultsStore::open(store.url);
  results.writeRun(run_id, "", document);
  out << "Stored as run " << run_id << " in " << results.shown() << "\n";
}

void storeBench(const StoreOptions& store, const std::string& run_id, const std::string& tool,
                bool pass, const std::vector<store::BenchRecord>& records, std::ostream& out) {
  if (store.url.empty()) return;
  auto results = store::ResultsStore::open(store.url);
  results.writeBench(run_id, tool, "", pass, records);
  out << "Stored as run " << run_id << " in " << results.shown() << "\n";
}

}  // namespace pbrcheck::cli
