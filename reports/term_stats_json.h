// The JSON of a row's statistics (check/term_stats.h), part of the result schema of
// reports/result_json.h, and the number conventions every field of it follows.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "check/term_stats.h"
#include "io/json_reader.h"

namespace pbrcheck::reports {

// A double as JSON: non-finite values as the strings "inf", "-inf", "nan".
nlohmann::json number(double x);
// A number, or one of those strings.
double readNumber(const JsonReader& r);

// A worst value, its component by name.
nlohmann::json toJson(const check::WorstValue& worst, const std::vector<std::string>& components);
check::WorstValue readWorst(const JsonReader& worst, const std::vector<std::string>& components);

// The statistics' fields, added to a row's object.
void addTermStats(nlohmann::json& row, const check::TermStats& stats);
// The statistics of a row object whose name is `name`.
check::TermStats readTermStats(const JsonReader& row, const std::string& name);

}  // namespace pbrcheck::reports
