// `pbrcheck history`: the series of a history store (bench/history_store.h) and their change
// points (bench/change_points.h).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace pbrcheck::cli {

struct HistoryOptions {
  std::string store;   // --store sqlite:PATH
  std::string filter;  // --filter RE: a POSIX extended regular expression, as bench --filter
  double alpha = 0.01;
  int min_segment = 4;
};
void addHistoryCommand(CLI::App& app, HistoryOptions& o);
// Exit 0; InputError (exit 2) for a bad store or filter.
int runHistory(const HistoryOptions& o);

}  // namespace pbrcheck::cli
