#include "reports/html_report.h"

#include <unistd.h>

#include <cstdlib>

#include "gpu/shader_library.h"
#include "io/error.h"
#include "io/files.h"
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

std::string quote(const fs::path& p) { return util::shellQuote(p.string()); }

// The plots the sections described, drawn by matplotlib.
void drawPlots(const Page& page, const fs::path& dir) {
  writeFileAtomic(dir / "plots" / "plots.json",
                  nlohmann::json{{"plots", page.plots()}}.dump(1) + "\n");
  const fs::path log = dir / "plots" / "plots.log";
  const std::string command = pythonCommand() + " " + quote(plotsScript()) + " " +
                              quote(dir / "plots" / "plots.json") + " " + quote(dir) + " 2> " +
                              quote(log);
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::string why;
    try {
      why = readTextFile(log);
    } catch (const InputError&) {
    }
    if (why.find("No module named 'matplotlib'") != std::string::npos || status == 127 * 256)
      throw InputError("report: the plots need python3 with matplotlib (" + pythonCommand() +
                       " has none: apt-get install python3-matplotlib, which ./setup.sh does, or "
                       "set PBRCHECK_PYTHON)");
    throw InputError("report: " + plotsScript().string() + " failed: " + why);
  }
  fs::remove(log);
}

// The page, section by section, into `dir`: the result sets' sections, then the history's.
ReportOutcome writePage(const std::vector<ResultSet>& sets,
                        const std::optional<HistoryInput>& history, const fs::path& dir) {
  const Runs runs{sets};
  Page page(dir);
  SummaryCounts counts;
  if (!sets.empty()) {
    counts = summarySection(page, runs);
    equivalenceSection(page, runs);
    iblSection(page, runs);
    mutantsSection(page, runs);
    framesSection(page, runs);
    benchSection(page, runs);
  }
  if (history) historySection(page, *history);
  if (!sets.empty()) reproduceSection(page, runs);
  drawPlots(page, dir);
  std::string subtitle = sets.empty() ? "history of " + history->store
                         : runs.comparing()
                             ? "A: " + sets[0].label + "  against  B: " + sets[1].label
                             : sets[0].label;
  writeFileAtomic(dir / "index.html", page.html("pbrcheck report", subtitle));
  return {dir / "index.html", counts.checks, counts.failed, counts.changed};
}

void checkDestination(const fs::path& dir, const fs::path& given) {
  std::error_code ec;
  if (!fs::is_directory(dir.parent_path(), ec))
    throw InputError(given.string() + ": cannot write the report: folder " +
                     dir.parent_path().string() + " does not exist");
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw InputError(given.string() + ": exists and is not a folder; not overwritten");
    if (!fs::is_empty(dir, ec) && !fs::exists(dir / "index.html", ec))
      throw InputError(given.string() +
                       ": exists and is not a pbrcheck report (no index.html); not overwritten");
  }
  if (!fs::is_regular_file(plotsScript(), ec))
    throw InputError(plotsScript().string() +
                     ": pbrcheck's plot script is missing (set PBRCHECK_SHADER_DIR to the source "
                     "tree)");
}

}  // namespace

fs::path plotsScript() { return gpu::shaderRoot() / "reports" / "plots.py"; }

ReportOutcome writeReport(const std::vector<ResultSet>& runs, const fs::path& dir_in,
                          const std::optional<HistoryInput>& history) {
  if ((runs.empty() && !history) || runs.size() > 2)
    throw InputError(
        "report: give one result set, or two to compare (A, then B), or a history store "
        "(--store)");
  const fs::path dir = fs::absolute(dir_in).lexically_normal();
  checkDestination(dir, dir_in);
  // Built beside its destination, renamed into place complete.
  std::string hidden(1, '.');
  hidden.append(dir.filename().string());
  const std::string pid = std::to_string(::getpid());
  const fs::path temp = dir.parent_path() / (hidden + ".tmp-" + pid);
  const fs::path old = dir.parent_path() / (hidden + ".old-" + pid);
  std::error_code ec;
  fs::remove_all(temp, ec);
  struct Cleanup {
    fs::path path;
    ~Cleanup() {
      std::error_code e;
      fs::remove_all(path, e);
    }
  } cleanup{temp};
  ReportOutcome outcome = writePage(runs, history, temp);
  if (fs::exists(dir, ec)) fs::rename(dir, old);
  fs::rename(temp, dir);
  fs::remove_all(old, ec);
  outcome.index = dir / "index.html";
  return outcome;
}

}  // namespace pbrcheck::reports
