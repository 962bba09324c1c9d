#include "reports/html_report.h"

#include <unistd.h>

#include <sys/wait.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "gpu/shader_library.h"
#include "io/child_process.h"
#include "io/error.h"
#include "io/files.h"
#include "io/output_set.h"
#include "reports/page.h"
#include "reports/sections.h"
#include "util/provenance.h"

namespace pbrcheck::reports {
namespace {

namespace fs = std::filesystem;

// Debian's python3 (where python3-matplotlib installs) before whatever python3 is first on the
// PATH (a pyenv or a virtual environment may lack matplotlib); PBRCHECK_PYTHON overrides both.
std::string pythonCommand() {
  if (const char* p = std::getenv("PBRCHECK_PYTHON"); p && *p) return p;
  std::error_code ec;
  if (fs::exists("/usr/bin/python3", ec)) return "/usr/bin/python3";
  return "python3";
}

// The plots the sections described, drawn by matplotlib.
void drawPlots(const Page& page, const fs::path& dir) {
  writeFileAtomic(dir / "plots" / "plots.json",
                  nlohmann::json{{"plots", page.plots()}}.dump(1) + "\n");
  // The script's messages are read from a pipe, not a log file: on a full disk the log would be
  // as empty as the plots. The script is killed with pbrcheck (io/child_process.h): it writes
  // into the staging folder that a signal removes.
  const ChildOutcome run =
      runCapturingOutput({pythonCommand(), plotsScript().string(),
                          (dir / "plots" / "plots.json").string(), dir.string()});
  std::string why = run.output;
  if (run.status != 0) {
    if (why.find("No module named 'matplotlib'") != std::string::npos || !run.started)
      throw InputError("report: the plots need python3 with matplotlib (" + pythonCommand() +
                       " has none: apt-get install python3-matplotlib, which ./setup.sh does, or "
                       "set PBRCHECK_PYTHON)");
    while (!why.empty() && std::isspace(static_cast<unsigned char>(why.back()))) why.pop_back();
    if (why.empty())
      why = WIFEXITED(run.status)
                ? "exit status " + std::to_string(WEXITSTATUS(run.status))
                : std::string("killed by signal ") + strsignal(WTERMSIG(run.status));
    throw InputError("report: " + plotsScript().string() + " failed: " + why);
  }
}

// The page, section by section, into `dir`: the result sets' sections, then the history's.
ReportOutcome writePage(const std::vector<ResultSet>& sets,
                        const std::optional<HistoryInput>& history, const fs::path& dir,
                        bool fleet) {
  const Runs runs{sets};
  Page page(dir);
  SummaryCounts counts;
  if (fleet) {
    counts = fleetSection(page, runs);
  } else if (!sets.empty()) {
    counts = summarySection(page, runs);
    equivalenceSection(page, runs);
    iblSection(page, runs);
    mutantsSection(page, runs);
    framesSection(page, runs);
    benchSection(page, runs);
  }
  if (history) historySection(page, *history);
  if (!sets.empty() && !fleet) reproduceSection(page, runs);
  drawPlots(page, dir);
  std::string subtitle = sets.empty() ? "history of " + history->store
                         : fleet      ? std::to_string(sets.size()) + " GPUs and drivers"
                         : runs.comparing()
                             ? "A: " + sets[0].label + "  against  B: " + sets[1].label
                             : sets[0].label;
  writeFileAtomic(dir / "index.html", page.html("pbrcheck report", subtitle));
  return {dir / "index.html", counts.checks, counts.failed, counts.changed};
}

void checkPlotsScript() {
  std::error_code ec;
  if (!fs::is_regular_file(plotsScript(), ec))
    throw InputError(plotsScript().string() +
                     ": pbrcheck's plot script is missing (set PBRCHECK_SHADER_DIR to the source "
                     "tree)");
}

}  // namespace

fs::path plotsScript() { return gpu::shaderRoot() / "reports" / "plots.py"; }

ReportOutcome writeReport(const std::vector<ResultSet>& runs, const fs::path& dir_in,
                          const std::optional<HistoryInput>& history, bool fleet) {
  if (runs.empty() && !history)
    throw InputError(
        "report: give one result set, two to compare (A, then B), more for a fleet, or a store "
        "(--store)");
  checkPlotsScript();
  OutputSet set(dir_in.string(), "-o", "pbrcheck report");  // replaces only a set pbrcheck wrote
  ReportOutcome outcome = writePage(runs, history, set.staging(), fleet || runs.size() > 2);
  set.commit();
  const fs::path dir = set.destination();
  outcome.index = dir / "index.html";
  return outcome;
}

}  // namespace pbrcheck::reports
