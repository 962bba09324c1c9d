// The IBL part of `pbrcheck validate`: terminal tables and JSON.
#pragma once

#include <nlohmann/json.hpp>

#include <ostream>
#include <vector>

#include "check/ibl_validation.h"

namespace pbrcheck::reports {

void printIblEquivalence(std::ostream& out, const check::IblValidation& v);
void printIblAccuracy(std::ostream& out, const check::IblValidation& v);
nlohmann::json toJson(const check::IblValidation& v);
nlohmann::json toJson(const check::TermStats& t, const std::string& worst_where);
// Mutants of any stage: {total, caught, list: [{id, file, description, caught, caught_by, ...}]}.
nlohmann::json toJson(const std::vector<check::MutantOutcome>& mutants);

}  // namespace pbrcheck::reports
