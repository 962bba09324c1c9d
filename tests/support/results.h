// A result document as the tests read it: through the one reader (reports/result_json.h), so that
// a test that reads a result also checks it is one.
#pragma once

#include <filesystem>

#include "check/result.h"
#include "io/json_reader.h"
#include "reports/result_json.h"

namespace pbrcheck::test {

inline check::ResultDocument readResult(const std::filesystem::path& file) {
  return reports::readResultDocument(parseJsonFile(file), file.string());
}

}  // namespace pbrcheck::test
