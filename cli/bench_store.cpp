#include "cli/bench_store.h"

#include <chrono>
#include <nlohmann/json.hpp>

#include "bench/median_interval.h"
#include "util/provenance.h"

namespace pbrcheck::cli {
namespace {

std::string utcNow() {
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char s[32];
  std::strftime(s, sizeof s, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return s;
}

store::BenchRecord record(const RunProvenance& p, const std::string& name, const char* clock,
                          const bench::MedianInterval& m) {
  store::BenchRecord r;
  r.run_id = p.run_id;
  r.benchmark = name;
  r.commit = p.commit;
  r.date = p.date;
  r.gpu = p.gpu;
  r.driver = p.driver;
  r.clock = clock;
  r.estimate_ms = m.median;
  r.low_ms = m.bounded() ? m.low : m.median;
  r.high_ms = m.bounded() ? m.high : m.median;
  r.samples = m.n;
  return r;
}

}  // namespace

RunProvenance runProvenance(const std::string& run_id, const std::string& commit,
                            const gpu::GpuInfo& gpu) {
  RunProvenance p;
  p.date = utcNow();
  p.run_id = run_id;
  p.commit = commit.empty() ? util::buildInfo().commit : commit;
  p.gpu = gpu.renderer;
  p.driver = gpu.driver;  // the EGL driver, as a result document's provenance has it
  return p;
}

std::vector<store::BenchRecord> matrixRecords(
    const std::map<std::string, bench::BenchmarkRuns>& runs, const RunProvenance& p) {
  std::vector<store::BenchRecord> out;
  for (const auto& [name, run] : runs) {
    std::vector<double> ms;
    for (double ns : run.real_ns) ms.push_back(ns / 1e6);
    std::string shown = name;  // Google Benchmark's suffix for manual time
    if (const auto at = shown.rfind("/manual_time"); at != std::string::npos) shown.erase(at);
    out.push_back(record(p, shown, "wall", bench::medianInterval(ms)));
  }
  return out;
}

std::vector<store::BenchRecord> abRecords(const bench::AbResult& r, const RunProvenance& p) {
  std::vector<store::BenchRecord> out;
  for (const auto& c : r.cases) {
    store::BenchRecord rec = record(p, "ab:" + c.name, bench::name(r.clock), c.b_ms);
    rec.statistics_json = nlohmann::json{
        {"a_ms", c.a_ms.median},
        {"ratio", c.ratio.estimate},
        {"ratio_low", c.ratio.low},
        {"ratio_high",
         std::isfinite(c.ratio.high) ? nlohmann::json(c.ratio.high) : nlohmann::json()},
        {"pairs", c.pairs}}.dump();
    out.push_back(rec);
  }
  return out;
}

}  // namespace pbrcheck::cli
