// A tiny Google Benchmark program for bench_compare_test: its JSON output (with
// --benchmark_repetitions=5 --benchmark_out=FILE --benchmark_out_format=json) is what
// bench/compare.h reads. Three time units, an argument, two threads and a user counter, so that
// the file has the keys a real benchmark writes; each repetition runs for 5 ms or so.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

namespace {

void BM_Sum(benchmark::State& state) {
  std::vector<int64_t> v(static_cast<size_t>(state.range(0)), 3);
  for (auto _ : state) {
    int64_t s = 0;
    for (int64_t x : v) s += x;
    benchmark::DoNotOptimize(s);
  }
  state.counters["items"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_Sum)->Arg(64)->Arg(4096)->MinTime(0.005);

void BM_SumMicroseconds(benchmark::State& state) { BM_Sum(state); }
BENCHMARK(BM_SumMicroseconds)->Arg(65536)->Unit(benchmark::kMicrosecond)->MinTime(0.005);

void BM_SumMilliseconds(benchmark::State& state) { BM_Sum(state); }
BENCHMARK(BM_SumMilliseconds)->Arg(1 << 20)->Unit(benchmark::kMillisecond)->MinTime(0.005);

void BM_Threads(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(state.thread_index());
}
BENCHMARK(BM_Threads)->Threads(2)->MinTime(0.005);

}  // namespace

BENCHMARK_MAIN();
