// The history store `pbrcheck report --store sqlite:PATH` reads (store/results_store.h, written by
// bench --store): the series it holds, each benchmark's runs in date order, read once with the
// report's other inputs (reports/report_inputs.h), so that a bad store is refused before anything
// is written.
#pragma once

#include <string>
#include <vector>

#include "store/results_store.h"

namespace pbrcheck::reports {

struct HistorySeries {
  std::string benchmark;
  std::vector<store::BenchRecord> runs;  // HistoryStore::series: in date order, then run_id
};

struct HistoryInput {
  std::string store;   // the store's file
  std::string filter;  // --filter as given; "" for every series
  std::vector<HistorySeries> series;
};

// InputError naming the store where HistoryStore::open refuses it (a bad URL, a file that is not
// a pbrcheck store, a newer schema), where its file does not exist (the report reads a store; it
// does not make an empty one), or for a bad filter.
HistoryInput loadHistory(const std::string& url, const std::string& filter);

}  // namespace pbrcheck::reports
