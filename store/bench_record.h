// One benchmark of one `bench` run as the results store keeps it (table bench_results).
#pragma once

#include <string>

namespace pbrcheck::store {

struct BenchRecord {
  std::string run_id;     // the run's id (store/run_id.h)
  std::string benchmark;  // "Frame/all/r0.50/640x360" or "ab:Frame/all/r0.50/640x360"
  std::string commit, date /* ISO 8601 UTC */, gpu, driver, clock /* "cpu" | "wall" | "gl_timer" */;
  double estimate_ms = 0, low_ms = 0, high_ms = 0;  // the median and its confidence interval
  int samples = 0;
  std::string statistics_json;  // free-form extra statistics (e.g. the A/B ratio interval)
};

}  // namespace pbrcheck::store
