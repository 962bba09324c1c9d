// The results store at scale (issue 14, item 6): runs written per second into SQLite and into a
// real PostgreSQL server started here (tests/support/postgres_server.h), by 1, 2 and 4 writers
// at once, each with its own connection, and reading a store of many runs back. A run is a
// validate document of 14 BRDF rows (its JSON and 15 check rows), as `validate --store` writes.
//   build/bench/bench_store [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>

#include "reports/store_sets.h"
#include "store/results_store.h"
#include "tests/support/postgres_server.h"

namespace pbrcheck {
namespace {

namespace fs = std::filesystem;

check::ResultDocument document() {
  check::ResultDocument d;
  d.tool = "pbrcheck validate";
  d.provenance = {{"0.1.0", "0123456789ab"},
                  {"pbrcheck validate --store ...", "2026-12-18T07:00:00Z", "node1"},
                  {"surfaceless", "llvmpipe (LLVM 15)", "Mesa", "4.5", "4.50", "swrast"}};
  check::StageResult s;
  s.id = "brdf";
  s.title = "BRDF";
  for (const char* term :
       {"computeSceneVectors", "computeF0", "computeDiffuseColor", "D_GGX", "G_Smith", "V_Smith",
        "F_Schlick", "F_Schlick(f90)", "specularBRDF", "diffuseBRDF", "pointLightAttenuation",
        "computeDirect", "shadePointLight", "robustness"}) {
    check::TermAccumulator acc(term, {"r", "g", "b"}, true);
    for (int k = 0; k < 64; ++k) {
      acc.setProfileContext(k / 64.0, 1.0 - k / 64.0);
      for (int c = 0; c < 3; ++c)
        acc.add(k, c, 1.0f + 1e-7f * static_cast<float>(k % 5),
                ref::GlslFloat::withBound(1.0, 1e-6));
    }
    s.rows.push_back({"", acc.finish(), "sample 3, g", ""});
  }
  s.measurements = {{"", "white furnace", 0.01, 0.02, ""}};
  d.stages = {s};
  return d;
}

// The store a benchmark writes into: a new SQLite file, or a new database of the server.
struct Stores {
  std::unique_ptr<test::PostgresServer> server;
  std::string why_not;
  fs::path dir = fs::temp_directory_path() / ("pbrcheck_bench_store_" + std::to_string(::getpid()));
  int databases = 0;
  Stores() {
    fs::create_directories(dir);
    server = test::PostgresServer::start(why_not);
  }
  ~Stores() {
    server.reset();
    fs::remove_all(dir);
  }
  std::string fresh(bool postgres) {
    const std::string name = "bench" + std::to_string(++databases);
    if (!postgres) return "sqlite:" + (dir / (name + ".db")).string();
    if (!server || server->createDatabase(name, why_not).empty()) return "";
    return server->url(name);
  }
};

Stores& stores() {
  static Stores s;
  return s;
}

// Writers: state.threads() processes' worth of connections, each writing its own runs.
void BM_WriteRun(benchmark::State& state, bool postgres) {
  // One store per (backend, thread count), made by whichever thread comes first.
  static std::mutex mutex;
  static std::map<std::pair<bool, int>, std::string> urls;
  static std::atomic<int> next{0};
  std::string url;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    auto [it, fresh] = urls.try_emplace({postgres, state.threads()});
    if (fresh) {
      it->second = stores().fresh(postgres);
      if (!it->second.empty()) store::ResultsStore::open(it->second);  // created, migrated once
    }
    url = it->second;
  }
  if (url.empty()) {
    state.SkipWithError(("PostgreSQL: " + stores().why_not).c_str());
    return;
  }
  auto store = store::ResultsStore::open(url);
  const check::ResultDocument doc = document();
  for (auto _ : state) store.writeRun("run" + std::to_string(next++), "", doc);
  state.SetItemsProcessed(state.iterations());
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_WriteRun, sqlite, false)->Threads(1)->Threads(2)->Threads(4)->UseRealTime();
BENCHMARK_CAPTURE(BM_WriteRun, postgresql, true)->Threads(1)->Threads(2)->Threads(4)->UseRealTime();

// Reading back: every run's summary, and one document, from a store of state.range(0) runs.
void BM_ReadRuns(benchmark::State& state, bool postgres) {
  const std::string url = stores().fresh(postgres);
  if (url.empty()) {
    state.SkipWithError(("PostgreSQL: " + stores().why_not).c_str());
    return;
  }
  auto store = store::ResultsStore::open(url);
  const check::ResultDocument doc = document();
  for (int64_t i = 0; i < state.range(0); ++i) store.writeRun("run" + std::to_string(i), "", doc);
  for (auto _ : state) {
    const auto runs = store.runs();
    benchmark::DoNotOptimize(store.document(runs.back().run_id));
  }
  state.counters["runs"] = static_cast<double>(state.range(0));
}
BENCHMARK_CAPTURE(BM_ReadRuns, sqlite, false)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadRuns, postgresql, true)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);

// The scale of issue 14, item 6: a store of 10^4 validate runs from 50 GPUs over 200 commits,
// written one run a transaction (the insert rate, counted over the whole fill), then the report's
// query of it: every run's summary, and the latest document of each of the 50 columns
// (reports/store_sets.h, what `report --store` reads before it draws).
void BM_FleetStore(benchmark::State& state, bool postgres) {
  const std::string url = stores().fresh(postgres);
  if (url.empty()) {
    state.SkipWithError(("PostgreSQL: " + stores().why_not).c_str());
    return;
  }
  const int64_t runs = state.range(0);
  {
    auto store = store::ResultsStore::open(url);
    check::ResultDocument doc = document();
    const auto start = std::chrono::steady_clock::now();
    for (int64_t i = 0; i < runs; ++i) {
      doc.provenance.gpu.renderer = "GPU " + std::to_string(i % 50);
      doc.provenance.build.commit = "commit" + std::to_string(i / 50);
      doc.provenance.invocation.date = "2026-12-18T07:00:00Z" + std::to_string(i);
      store.writeRun("run" + std::to_string(i), "", doc);
    }
    const std::chrono::duration<double> fill = std::chrono::steady_clock::now() - start;
    state.counters["insert_runs_per_s"] = static_cast<double>(runs) / fill.count();
  }
  for (auto _ : state) benchmark::DoNotOptimize(reports::loadStoreSets(url, ""));
  state.counters["runs"] = static_cast<double>(runs);
  state.counters["columns"] = 50;
}
BENCHMARK_CAPTURE(BM_FleetStore, sqlite, false)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_FleetStore, postgresql, true)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace pbrcheck

BENCHMARK_MAIN();
