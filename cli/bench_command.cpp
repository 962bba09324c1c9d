// `pbrcheck bench`: the frame-cost matrix (bench/frame_benchmarks.h) through Google Benchmark,
// its JSON (Google Benchmark's own format, readable by its tools/compare.py), the headline
// summary, and the comparison with a baseline run (bench/compare.h): exit 1 on a regression.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "bench/calibration.h"
#include "bench/compare.h"
#include "bench/frame_benchmarks.h"
#include "cli/bench_filter.h"
#include "cli/bench_store.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "cli/store_options.h"
#include "gpu/context.h"
#include "io/error.h"
#include "io/exit_cleanup.h"
#include "io/files.h"

namespace pbrcheck::cli {
namespace {

namespace fs = std::filesystem;

// Google Benchmark writes the run's JSON as it goes, to a temporary file of the system's temporary
// folder; once complete it is copied to its destination atomically (io/files.h), so that a run
// killed at any moment leaves the previous file (a baseline) as it was. The temporary file is
// removed on every way out, a signal and the watchdog's exit included (io/exit_cleanup.h).
struct RunFile {
  fs::path temp, destination;
  std::optional<RemovedOnExit> removed;
  explicit RunFile(const std::string& out) {
    if (!out.empty()) {
      destination = fs::absolute(out);
      std::error_code ec;
      if (!fs::is_directory(destination.parent_path(), ec))
        throw InputError(out + ": cannot write --out: folder " +
                         destination.parent_path().string() + " does not exist");
      if (fs::is_directory(destination, ec))
        throw InputError(out + ": cannot write --out: it is a folder (--out names a file)");
    }
    temp = fs::temp_directory_path() / ("pbrcheck_bench_" + std::to_string(::getpid()) + ".json");
    removed.emplace(temp);
  }
  void keep() const {
    if (!destination.empty()) writeFileAtomic(destination, readTextFile(temp));
  }
};

// Stops the run before it starts: RunSpecifiedBenchmarks then only returns how many benchmarks
// the filter matches (Google Benchmark's ReportContext contract).
class CountOnlyReporter : public benchmark::BenchmarkReporter {
 public:
  CountOnlyReporter() {
    SetOutputStream(&sink_);
    SetErrorStream(&sink_);
  }
  bool ReportContext(const Context&) override { return false; }
  void ReportRuns(const std::vector<Run>&) override {}

 private:
  std::ostringstream sink_;
};

// The display reporter Google Benchmark would have used, its table unchanged on stdout, and the
// progress bar on stderr: cleared before each group of rows, then advanced by the repetitions of
// the benchmark reported (Google Benchmark 1.7 reports a benchmark after its last repetition).
class ProgressReporter : public benchmark::BenchmarkReporter {
 public:
  // The default display reporter is ours to free (RunSpecifiedBenchmarks frees the one it makes).
  explicit ProgressReporter(Progress& progress)
      : inner_(benchmark::CreateDefaultDisplayReporter()), progress_(progress) {}
  bool ReportContext(const Context& context) override {
    progress_.clear();
    return inner_->ReportContext(context);
  }
  void ReportRuns(const std::vector<Run>& runs) override {
    progress_.clear();
    inner_->ReportRuns(runs);
    inner_->GetOutputStream() << std::flush;
    int64_t repetitions = 0;  // a benchmark's runs, or its aggregates only, are reported
    for (const auto& r : runs)
      if (reported_.insert(r.run_name.str()).second)
        repetitions += std::max<int64_t>(1, r.repetitions);
    progress_.advance(repetitions);
  }
  void Finalize() override {
    progress_.finish();
    inner_->Finalize();
  }

 private:
  std::unique_ptr<benchmark::BenchmarkReporter> inner_;
  Progress& progress_;
  std::set<std::string> reported_;
};

// --quick: the cost of each map at one roughness and resolution, and of every map against pixels.
constexpr const char* kQuickFilter = "Frame/[a-z]+/r0\\.50/640x360|Frame/all/r0\\.50/";
// and repetitions of half the default length: on llvmpipe the 6 repetitions' spread, not the
// frames averaged in each, sets the median's interval (7.6% wide at 0.05 s, 4.8-7.4% at 0.1 s,
// median over the cases; bench --quick 14.5 s against 20.2 s).
constexpr double kQuickMinTime = 0.05;

// A baseline of frames baked at another size times other frames: refused before the run, naming
// both settings (the resolution is part of each benchmark's name, so it is never compared across).
void checkBaselineSettings(const BenchOptions& o) {
  const auto context = bench::readBenchmarkContext(o.baseline);
  const auto it = context.find("bake_size");
  if (it != context.end() && it->second != std::to_string(o.bake_size))
    throw InputError(o.baseline + ": the baseline was run with --bake-size " + it->second +
                     ", this run with --bake-size " + std::to_string(o.bake_size) +
                     ": its frames are not comparable (run with --bake-size " + it->second + ")");
}

// The run against a stored one: the machine's change first (the calibration), then the deltas.
int compareWithBaseline(const BenchOptions& o,
                        const std::map<std::string, bench::BenchmarkRuns>& baseline,
                        const std::map<std::string, bench::BenchmarkRuns>& runs) {
  bench::CompareOptions compare;
  compare.alpha = o.alpha;
  compare.min_relative_change = o.min_change.value_or(0.05);
  const bench::MachineChange machine = bench::machineChange(baseline, runs);
  std::cout << "\nThe machine against the baseline's (the calibration, bench/calibration.h):";
  if (!machine.known) std::cout << " unknown (the baseline has no calibration figures)";
  for (const auto& [name, change] : machine.change) {
    char figure[32];
    std::snprintf(figure, sizeof figure, "%+.1f%%", 100.0 * change);
    std::cout << " " << name << " " << figure;
  }
  std::cout << "\n";
  const auto deltas = bench::compareRuns(baseline, runs, compare);
  std::cout << "\nAgainst the baseline " << o.baseline << " (two-sided Mann-Whitney U at alpha "
            << o.alpha << ", and a change of the median beyond "
            << 100.0 * compare.min_relative_change << "%):\n";
  bench::printDeltas(std::cout, deltas, !o.no_color && ::isatty(STDOUT_FILENO));
  int regressions = 0, improvements = 0, compared = 0;
  for (const auto& d : deltas) {
    if (d.missing || bench::isCalibration(d.name)) continue;
    ++compared;
    regressions += d.regression ? 1 : 0;
    improvements += d.improvement ? 1 : 0;
  }
  if (compared == 0)
    throw InputError(o.baseline +
                     ": no benchmark in common with this run (another --filter or resolution?): "
                     "nothing was compared");
  // A machine that changed by more than the change asked for cannot tell it from the shader's.
  if (machine.known && machine.largest > compare.min_relative_change) {
    char figure[32];
    std::snprintf(figure, sizeof figure, "%.1f%%", 100.0 * machine.largest);
    std::cout << "bench: UNRELIABLE: the machine changed by " << figure
              << " since the baseline, more than the " << 100.0 * compare.min_relative_change
              << "% asked for; the deltas above compare the machine as much as the shader. "
                 "Compare two shaders in one process with --ab OLD NEW.\n";
    return kExitPass;
  }
  std::cout << "bench: " << (regressions ? "REGRESSION" : "no regression") << " (" << compared
            << " compared, " << regressions << " regressed, " << improvements << " improved)\n";
  return regressions ? kExitCheckFailed : kExitPass;
}

// --shard K/N: the filter of this shard's benchmarks, every Nth of the matrix's that `filter`
// (where given) matches, named exactly; InputError where the shard gets none.
std::string shardFilter(const std::string& filter, const check::Shard& shard, bool lab_scene) {
  std::optional<BenchFilter> matching;
  if (!filter.empty()) matching.emplace(filter);
  std::vector<std::string> names;
  for (const auto& name : bench::frameBenchmarkNames(lab_scene))
    if (!matching || matching->matches(name)) names.push_back(name);
  std::string mine;
  for (size_t i = 0; i < names.size(); ++i) {
    if (!shard.owns(static_cast<int64_t>(i))) continue;
    std::string escaped;
    for (const char c : names[i]) {
      if (c == '.') escaped += '\\';
      escaped += c;
    }
    mine += (mine.empty() ? "^(" : "|") + escaped;
  }
  if (mine.empty())
    throw InputError("--shard " + shard.text() + ": the " + std::to_string(names.size()) +
                     " benchmarks" + (filter.empty() ? "" : " of --filter " + filter) +
                     " leave this shard none (use at most " + std::to_string(names.size()) +
                     " shards)");
  return mine + ")(/|$)";  // Google Benchmark names a manual-time benchmark NAME/manual_time
}

}  // namespace

void addBenchCommand(CLI::App& app, BenchOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "bench",
      "Benchmark frame cost over roughness x map combinations x resolution (Google Benchmark), "
      "with the sphere's tessellation and the lab's scene; compare with a baseline run");
  addGpuOptions(*sub, o.gpu);
  sub->add_option("--filter", o.filter,
                  "Benchmarks to run (a regular expression, Google Benchmark's filter), e.g. "
                  "'Frame/(none|all)/r0.50/'; all by default (--list)");
  sub->add_flag("--quick", o.quick,
                "A short run (about 14 s on llvmpipe): every map case at roughness 0.5 and "
                "640x360, and every map at each resolution (the filter " +
                    std::string(kQuickFilter) + "), repetitions of 0.05 s");
  sub->add_option("--repetitions", o.repetitions,
                  "Repetitions of each benchmark (the samples of the baseline comparison)")
      ->check(CLI::Range(1, 1000));
  sub->add_option("--min-time", o.min_time,
                  "Minimum time of each repetition in seconds (Google Benchmark's min_time; "
                  "default 0.1, 0.05 for --quick)")
      ->check(CLI::Range(0.0, 60.0));
  sub->add_option("--out", o.out, "Write the run as Google Benchmark JSON (every repetition)");
  sub->add_option("--baseline", o.baseline,
                  "Compare with a stored run (Google Benchmark JSON, e.g. a previous --out): a "
                  "table of deltas; exit 1 on a regression");
  sub->add_option("--alpha", o.alpha,
                  "Significance level of the two-sided Mann-Whitney U test (default 0.05)")
      ->check(CLI::Range(1e-6, 0.5));
  sub->add_option("--min-change", o.min_change,
                  "Smallest relative change that counts (default 0.05 against a --baseline, 0.02 "
                  "for --ab)")
      ->check(CLI::Range(0.0, 10.0));
  sub->add_option("--ab", o.ab,
                  "Compare two shaders in this process, paired and interleaved: OLD NEW, each a "
                  "BRDF file (for brdf/brdf.glsl), a shader folder laid out like the project's, or "
                  "a mapping file (.json); exit 1 on a regression of B against A. The cases are "
                  "--filter's of the matrix (default Frame/all/r0.50/640x360)")
      ->expected(2);
  sub->add_option("--max-seconds", o.max_seconds,
                  "--ab: the time budget of the whole comparison; pairs are added until each "
                  "case's interval decides or its share is spent (default 60)")
      ->check(CLI::Range(1.0, 86400.0));
  sub->add_option("--min-pairs", o.min_pairs,
                  "--ab: pairs timed before the interval may decide (default 20)")
      ->check(CLI::Range(6, 100000));
  sub->add_option("--clock", o.clock,
                  "--ab: what a frame is timed by: auto (CPU time on a software rasterizer, the "
                  "GL timer query on a GPU), wall, cpu or gl_timer");
  sub->add_option("--confidence", o.confidence,
                  "--ab: the confidence level of the intervals (default 0.95)")
      ->check(CLI::Range(0.5, 0.999));
  addStoreOptions(*sub, o.store);
  sub->add_option("--commit", o.commit,
                  "The commit the stored rows are of (default: pbrcheck's own build commit)");
  sub->add_option("--bake-size", o.bake_size, "Face size of the environment's bake (default 256)");
  sub->add_flag("--no-lab", o.no_lab, "Leave out the lab's scene (scenes/lab.json)");
  sub->add_flag("--list", o.list, "List the benchmarks and exit");
  sub->add_flag("--no-interleave", o.no_interleave,
                "Run each benchmark's repetitions together instead of interleaving them at random "
                "with the others'");
  sub->add_flag("--no-color", o.no_color, "No colours in the delta table");
  addShaderOption(*sub, o.shaders);
  addShardOption(*sub, o.shard,
                 "every Nth benchmark of the matrix (after --filter or --quick), the "
                 "calibration in each");
}

int runBench(const BenchOptions& given) {
  if (!given.ab.empty() && !given.shard.whole())
    throw InputError(
        "--shard splits the matrix of a bench run; --ab compares two shaders in one "
        "process: give one of them");
  if (!given.ab.empty()) return runBenchAb(given);
  BenchOptions o = given;
  if (o.quick) {
    if (!o.filter.empty())
      throw InputError("--quick is a filter of its own: give --filter or --quick");
    o.filter = kQuickFilter;
  }
  // Every input is checked before the GPU is touched.
  if (!o.filter.empty()) BenchFilter{o.filter};
  checkShardStore(o.store, o.shard);
  if (!o.shard.whole()) {
    if (o.list) throw InputError("--shard runs a part of the matrix: --list lists all of it");
    o.filter = shardFilter(o.filter, o.shard, !o.no_lab);
  }
  std::map<std::string, bench::BenchmarkRuns> baseline;
  if (!o.baseline.empty()) {
    baseline = bench::readBenchmarkJson(o.baseline);
    checkBaselineSettings(o);
  }
  bench::FrameBenchOptions options;
  options.bake_size = o.bake_size;
  options.median_interval = o.repetitions >= 6;
  options.overrides = shaderOverrides(o.shaders);
  options.lab_scene = !o.no_lab;
  const RunFile file(o.out);

  std::vector<std::string> args = {"pbrcheck bench"};
  // The calibration runs in every run (bench/calibration.h).
  if (!o.filter.empty())
    args.push_back("--benchmark_filter=(" + o.filter + ")|^" + bench::kCalibrationPrefix);
  if (o.list) {
    args.push_back("--benchmark_list_tests=true");
  } else {
    args.push_back("--benchmark_repetitions=" + std::to_string(o.repetitions));
    args.push_back("--benchmark_min_time=" +
                   std::to_string(o.min_time.value_or(o.quick ? kQuickMinTime : 0.1)));
    args.push_back("--benchmark_display_aggregates_only=true");
    // Repetitions of different benchmarks in random order, so that the machine's drift over the
    // run does not bias one benchmark against another.
    if (!o.no_interleave) args.push_back("--benchmark_enable_random_interleaving=true");
    args.push_back("--benchmark_out=" + file.temp.string());
    args.push_back("--benchmark_out_format=json");
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());

  auto ctx = gpu::Context::create({.device = o.gpu.device, .debug = true, .driver = o.gpu.driver});
  // The benchmarks' renderers go before the context, on every path (a shader that does not
  // compile throws out of a benchmark).
  struct Release {
    ~Release() {
      bench::releaseFrameBenchmarks();
      bench::releaseCalibrationBenchmarks();
    }
  } release;
  const std::string lab = bench::registerFrameBenchmarks(options);
  bench::registerCalibrationBenchmarks(o.bake_size);
  bench::addFrameBenchContext(ctx->info(), options);
  if (!o.shard.whole()) benchmark::AddCustomContext("shard", o.shard.text());
  if (!o.list)
    std::cout << "GPU: " << ctx->info().renderer << " | " << ctx->info().version << " ["
              << ctx->info().platform << "]\n"
              << lab << "\n"
              << std::flush;
  // The bar counts repetitions as Google Benchmark reports them: a benchmark's all at once, after
  // its last. Interleaved, most benchmarks end late in the run, so the time left is shown only
  // with --no-interleave.
  Progress bar("bench", 0, {.quiet = o.list, .eta = o.no_interleave});
  if (bar.enabled()) {
    CountOnlyReporter count;
    bar.setTotal(static_cast<int64_t>(benchmark::RunSpecifiedBenchmarks(&count)) * o.repetitions);
  }
  ProgressReporter reporter(bar);
  const size_t ran = benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  if (ran <= 2 && !o.filter.empty())
    throw InputError("--filter " + o.filter + ": no benchmark matches (see pbrcheck bench --list)");
  if (o.list) return kExitPass;

  const auto runs = bench::readBenchmarkJson(file.temp);
  file.keep();
  std::cout << "\n";
  bench::printFrameSummary(std::cout, runs);
  if (!file.destination.empty())
    std::cout << "Run written to " << file.destination.string() << "\n";
  const int rc = o.baseline.empty() ? kExitPass : compareWithBaseline(o, baseline, runs);
  const std::string run_id = runIdOf(o.store);
  storeBench(o.store, run_id, "pbrcheck bench", rc == kExitPass,
             matrixRecords(runs, runProvenance(run_id, o.commit, ctx->info())), std::cout, o.shard);
  return rc;
}

}  // namespace pbrcheck::cli
