// The calibration of a bench run (issue 12, item 3): a fixed CPU workload and a fixed GL frame,
// timed in every run beside the shader's benchmarks, so that a run compared with a baseline from
// another time first says how much the machine changed. The GL frame is the built-in default
// scene at 320 x 180 with the project's own shaders (no --shader stand-in), the CPU workload a
// fixed loop of double arithmetic; neither changes with the shader under test.
#pragma once

#include <map>
#include <string>

#include "bench/compare.h"

namespace pbrcheck::bench {

inline constexpr const char* kCalibrationPrefix = "Calibration/";

// Registers Calibration/cpu and Calibration/gl (a GL context must be current when they run).
void registerCalibrationBenchmarks(int bake_size);
// Frees the calibration's renderer; call before the context goes.
void releaseCalibrationBenchmarks();

// How the machine changed between two runs: each calibration benchmark's median now over its
// median then, minus 1; `known` is false where either run has no calibration (an older file).
struct MachineChange {
  bool known = false;
  std::map<std::string, double> change;  // "Calibration/cpu" -> +0.12
  double largest = 0.0;                  // the largest |change|
};
MachineChange machineChange(const std::map<std::string, BenchmarkRuns>& baseline,
                            const std::map<std::string, BenchmarkRuns>& current);

bool isCalibration(const std::string& benchmark_name);

}  // namespace pbrcheck::bench
