// The result sets of a results store (store/results_store.h) that `report --store URL --select
// EXPR` shows side by side: one set per GPU and driver, each holding the latest selected run of
// each command: validate, render and its --check, bake, bench, bench --ab (--select commit=...
// for another commit's). Read once with the report's other inputs, so that a bad store or
// selection is refused before anything is written.
#pragma once

#include <string>
#include <vector>

#include "reports/report_inputs.h"

namespace pbrcheck::reports {

// InputError naming the store (missing, empty, unreachable, not a store) or --select; a selection
// that matches no run is an error too. No set for a store without runs (a history store of
// issue 12, its benchmarks' rows only).
std::vector<ResultSet> loadStoreSets(const std::string& url, const std::string& select);

}  // namespace pbrcheck::reports
