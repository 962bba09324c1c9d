// The JSON of a row (check/stage.h Row) and of a shard's partial terms (PartialTerm: a row and
// its accumulator state, check/term_stats.h), parts of the result schema of reports/result_json.h.
#pragma once

#include <nlohmann/json.hpp>

#include "check/stage.h"
#include "io/json_reader.h"

namespace pbrcheck::reports {

nlohmann::json toJson(const check::Row& row);
// A row object; its "pass" must agree with its numbers (a partial term's row has none).
check::Row readRow(const JsonReader& row);

nlohmann::json toJson(const check::PartialTerm& partial);
check::PartialTerm readPartialTerm(const JsonReader& partial);

// A verdict read back must be the one its numbers give: fails naming `r` otherwise.
void agree(const JsonReader& r, bool computed);

}  // namespace pbrcheck::reports
