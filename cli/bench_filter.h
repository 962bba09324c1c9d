// `bench --filter RE`: a POSIX extended regular expression, as Google Benchmark matches its
// filter (a name matches where the expression matches any part of it).
#pragma once

#include <regex.h>

#include <string>

#include "io/error.h"

namespace pbrcheck::cli {

class BenchFilter {
 public:
  // InputError naming --filter for an expression that does not compile.
  explicit BenchFilter(const std::string& expression) {
    const int err = regcomp(&re_, expression.c_str(), REG_EXTENDED | REG_NOSUB);
    if (err != 0) {
      char msg[256];
      regerror(err, &re_, msg, sizeof msg);
      throw InputError("--filter " + expression + ": not a regular expression: " + msg);
    }
  }
  ~BenchFilter() { regfree(&re_); }
  BenchFilter(const BenchFilter&) = delete;
  BenchFilter& operator=(const BenchFilter&) = delete;
  bool matches(const std::string& name) const {
    return regexec(&re_, name.c_str(), 0, nullptr, 0) == 0;
  }

 private:
  regex_t re_;
};

}  // namespace pbrcheck::cli
