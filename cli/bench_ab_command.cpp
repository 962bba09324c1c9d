// `pbrcheck bench --ab OLD NEW`: the paired comparison of two shaders in one process
// (bench/ab_compare.h); exit 1 when B is slower than A beyond --min-change.
#include <algorithm>
#include <iostream>
#include <optional>

#include "bench/ab_compare.h"
#include "cli/bench_filter.h"
#include "cli/bench_store.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "cli/store_options.h"
#include "gpu/context.h"
#include "io/error.h"
#include "io/files.h"

namespace pbrcheck::cli {
namespace {

// Google Benchmark's options that --ab does not take: a mistake to give them together.
void refuseMatrixOptions(const BenchOptions& o) {
  if (o.quick) throw InputError("--ab times the cases of --filter; --quick is of the matrix run");
  if (!o.baseline.empty())
    throw InputError(
        "--ab compares two shaders in this process; --baseline compares a run with "
        "a stored one: give one of them");
  if (o.list) throw InputError("--list lists the matrix; give it without --ab");
}

std::vector<bench::FrameCase> selectedCases(const std::string& filter) {
  const BenchFilter f(filter.empty() ? "^Frame/all/r0\\.50/640x360$" : filter);
  std::vector<bench::FrameCase> cases;
  for (const auto& c : bench::frameCases())
    if (f.matches(c.name)) cases.push_back(c);
  if (cases.empty())
    throw InputError("--filter " + filter +
                     ": no case of the matrix matches (see pbrcheck bench --list; --ab times the "
                     "Frame/ matrix and tessellation cases)");
  return cases;
}

}  // namespace

int runBenchAb(const BenchOptions& o) {
  refuseMatrixOptions(o);
  // Every input is checked before the GPU is touched.
  const auto cases = selectedCases(o.filter);
  bench::AbOptions options;
  options.min_change = o.min_change.value_or(0.02);
  options.confidence = o.confidence;
  options.max_seconds = o.max_seconds;
  options.min_pairs = o.min_pairs;
  options.max_pairs = std::max(options.max_pairs, o.min_pairs);
  options.clock = bench::parseClock(o.clock);
  options.bake_size = o.bake_size;
  const gpu::IncludeOptions common = shaderOverrides(o.shaders);
  const bench::AbSide a = bench::loadAbSide(o.ab[0], common);
  const bench::AbSide b = bench::loadAbSide(o.ab[1], common);
  std::filesystem::path out;
  if (!o.out.empty()) {
    out = std::filesystem::absolute(o.out);
    std::error_code ec;
    if (!std::filesystem::is_directory(out.parent_path(), ec))
      throw InputError(o.out + ": cannot write --out: folder " + out.parent_path().string() +
                       " does not exist");
  }

  auto ctx = gpu::Context::create({.device = o.gpu.device, .debug = true, .driver = o.gpu.driver});
  std::cout << "GPU: " << ctx->info().renderer << " | " << ctx->info().version << " ["
            << ctx->info().platform << "]\n"
            << std::flush;
  Progress bar("bench --ab", 0, {.eta = false});
  const bench::AbResult r = bench::runAb(a, b, cases, ctx->info(), options, bar);
  bench::printAb(std::cout, a, b, r);
  if (!out.empty()) {
    nlohmann::json j = bench::toJson(a, b, r);
    j["gpu"] = {{"renderer", ctx->info().renderer},
                {"version", ctx->info().version},
                {"platform", ctx->info().platform}};
    writeFileAtomic(out, j.dump(2) + "\n");
    std::cout << "Comparison written to " << out.string() << "\n";
  }
  const std::string run_id = runIdOf(o.store);
  storeBench(o.store, run_id, "pbrcheck bench --ab", !r.regressions(),
             abRecords(r, runProvenance(run_id, o.commit, ctx->info())), std::cout);
  return r.regressions() ? kExitCheckFailed : kExitPass;
}

}  // namespace pbrcheck::cli
