// The subcommands of pbrcheck: their options, and what they run.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "check/shard.h"
#include "gpu/driver.h"
#include "gpu/shader_source.h"
#include "io/error.h"

namespace pbrcheck::cli {

// `parse` run on an option's text, its InputError made CLI11's, so that the message is the one
// CLI11 prints for any bad option (and the exit code 2).
template <typename Parse>
auto validated(Parse parse) {
  return [parse](const std::string& text) {
    try {
      parse(text);
    } catch (const InputError& e) {
      throw CLI::ValidationError(e.what());
    }
  };
}

struct GpuOptions {
  std::optional<int> device;                   // --gpu-device N
  std::optional<double> shader_timeout;        // --shader-timeout SECONDS (gpu/watchdog.h)
  gpu::Driver driver = gpu::Driver::kDefault;  // --driver llvmpipe|zink (gpu/driver.h)
};
void addGpuOptions(CLI::App& sub, GpuOptions& gpu);
// --shader NAME=FILE: a stand-in for a project shader file (InputError for a bad one).
void addShaderOption(CLI::App& sub, std::vector<std::string>& shaders);
gpu::IncludeOptions shaderOverrides(const std::vector<std::string>& shaders);

// --store URL, --run-id ID (cli/store_options.cpp): where a run's results also go, as what.
struct StoreOptions {
  std::string url;     // sqlite:PATH or postgresql://... (store/store_url.h); empty: none
  std::string run_id;  // empty: store::newRunId()
};
void addStoreOptions(CLI::App& sub, StoreOptions& store);

// --shard K/N on `sub` into `shard` (check/shard.h); `what` says what the shards split.
void addShardOption(CLI::App& sub, check::Shard& shard, const std::string& what);

struct ValidateOptions {
  GpuOptions gpu;
  StoreOptions store;
  std::string sweep_file;
  std::optional<int64_t> count;
  std::string json_file;
  std::string out_dir;  // --out DIR: validate.json and images, for pbrcheck report
  std::string brdf_file;
  std::string brdf_map_file;  // --brdf-map: a mapping of a user's unchanged file
  bool mutants = false;
  std::string mutants_file;
  bool print_sweep = false;
  std::string geometry, diffuse, light, f90;
  std::optional<double> min_roughness, min_NoV, light_floor;
  bool light_cutoff = false;
  bool no_ibl = false;
  bool no_frame = false;
  bool strict = false;  // robustness findings fail the run
  std::vector<std::string> ibl_environments;
  bool long_run = false;
  bool quiet = false;
  check::Shard shard;  // --shard K/N
};
void addValidateCommand(CLI::App& app, ValidateOptions& options);
int runValidate(const ValidateOptions& options);

struct BakeOptions {
  GpuOptions gpu;
  StoreOptions store;
  std::string environment;  // a file or builtin:NAME
  std::string output;
  int size = 256, levels = 5, samples = 1024;
  std::string lod_mapping = "linear";
  double fis_k = 4.0;
  int irradiance_size = 32, irradiance_source_size = 64;
  int dfg_size = 128, dfg_samples = 1024;
  std::string dfg_geometry = "smith-schlick-ibl", dfg_form = "single";
  bool float32 = false;
  bool quiet = false;
};
void addBakeCommand(CLI::App& app, BakeOptions& options);
int runBake(const BakeOptions& options);

struct RenderOptions {
  GpuOptions gpu;
  StoreOptions store;
  std::string scene_file;  // empty: the built-in default scene
  std::string output;
  std::vector<std::string> sets;
  std::vector<std::string> shaders;
  std::vector<std::string> probes;  // "X,Y"
  std::optional<int> width, height;
  int bake_size = 256;
  bool check = false;
  bool quiet = false;
};
void addRenderCommand(CLI::App& app, RenderOptions& options);
int runRender(const RenderOptions& options);

struct BenchOptions {
  GpuOptions gpu;
  StoreOptions store;
  std::string filter;
  bool quick = false;   // --quick: the map cases at r0.50 640x360 and every map at each resolution
  int repetitions = 6;  // the fewest with a 95% interval of the median
  std::optional<double> min_time;  // seconds per repetition: 0.1, or 0.05 for --quick
  std::string out, baseline;
  double alpha = 0.05;
  std::optional<double> min_change;  // 0.05 against a baseline, 0.02 for --ab
  int bake_size = 256;
  bool no_lab = false, list = false, no_color = false, no_interleave = false;
  std::vector<std::string> shaders;
  std::vector<std::string> ab;  // --ab OLD NEW
  double max_seconds = 60.0, confidence = 0.95;
  int min_pairs = 20;
  std::string clock = "auto";
  std::string commit;  // --commit LABEL (the stored rows' commit)
  check::Shard shard;  // --shard K/N
};
// `bench --ab OLD NEW` (cli/bench_ab_command.cpp).
int runBenchAb(const BenchOptions& options);
void addBenchCommand(CLI::App& app, BenchOptions& options);
int runBench(const BenchOptions& options);

struct DevicesOptions {};
void addDevicesCommand(CLI::App& app, DevicesOptions& options);
int runDevices(const DevicesOptions& options);

struct ReportOptions {
  std::vector<std::string> results;
  std::string out;
  std::string store, filter;  // --store URL (its runs, its History section), --filter RE
  std::string select;         // --select EXPR: the store's runs to show (store/run_select.h)
  bool quiet = false;
};
void addReportCommand(CLI::App& app, ReportOptions& options);

struct MergeOptions {
  std::vector<std::string> results;
  std::string out;
  StoreOptions store;
  bool quiet = false;
};
void addMergeCommand(CLI::App& app, MergeOptions& options);
int runMerge(const MergeOptions& options);
int runReport(const ReportOptions& options);

struct ViewOptions {
  std::string scene_file;  // empty: the built-in default scene
  std::vector<std::string> sets;
  std::optional<int> width, height;
  int frames = 0;
  std::string screenshot, commands, save;
  int bake_size = 256;
  bool quiet = false;
};
void addViewCommand(CLI::App& app, ViewOptions& options);
int runView(const ViewOptions& options);  // viewer/viewer.h; exit 2 where it was not built

}  // namespace pbrcheck::cli
