// A result on the terminal: every stage through the same printer (its rows grouped as the stage
// groups them, the worst value of each row with its inputs, the measurements, the mutants), and
// the one-line verdict of a run.
#pragma once

#include <ostream>

#include "check/result.h"

namespace pbrcheck::reports {

void printStage(std::ostream& out, const check::StageResult& stage);

// "validate: PASS (brdf 0.61 s: 12 rows pass, 25/25 mutants caught; ibl 24.1 s: ...)".
void printVerdict(std::ostream& out, const std::string& command,
                  const check::ResultDocument& document);

// "pbrcheck 0.1.0 (commit)", "GPU: renderer | vendor | version [platform, driver]".
void printProvenance(std::ostream& out, const check::Provenance& provenance);

}  // namespace pbrcheck::reports
