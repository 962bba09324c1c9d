// The frame-cost matrix (bench/frame_benchmarks.h) as a Google Benchmark program: every flag of
// Google Benchmark works (--benchmark_filter, --benchmark_repetitions, --benchmark_out=FILE
// --benchmark_out_format=json, ...). `pbrcheck bench` runs the same benchmarks and adds the
// summary and the baseline comparison.
//   build/bench/bench_frame --benchmark_filter='Frame/(none|all)/r0.50/'
#include <benchmark/benchmark.h>

#include <cstdio>
#include <iostream>

#include "bench/frame_benchmarks.h"
#include "gpu/context.h"
#include "io/error.h"

int main(int argc, char** argv) {
  using namespace pbrcheck;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  try {
    auto context = gpu::Context::create();
    bench::FrameBenchOptions options;
    std::fprintf(stderr, "%s\n", bench::registerFrameBenchmarks(options).c_str());
    bench::addFrameBenchContext(context->info(), options);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    bench::releaseFrameBenchmarks();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_frame: %s\n", e.what());
    return 2;
  }
  return 0;
}
