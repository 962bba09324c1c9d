// How to reproduce: each result file with the command that wrote it, and each stage's
// parameters as it recorded them.
#include "reports/sections.h"

namespace pbrcheck::reports {

void reproduceSection(Page& page, const Runs& runs) {
  page.section("reproduce", "How to reproduce");
  for (size_t k = 0; k < runs.sets.size(); ++k) {
    const ResultSet& set = runs.sets[k];
    page.heading((runs.comparing() ? runs.name(k) + ": " : "") + set.label);
    std::vector<std::pair<std::string, std::string>> files;
    for (const auto* f : set.documents())
      files.push_back({f->file.string(), f->doc.provenance.invocation.command});
    if (set.bench) {
      const auto it = set.bench->context.find("command");
      files.push_back({set.bench->file.string(), it == set.bench->context.end() ? "" : it->second});
    }
    page.list(files);
    for (const auto& [file, stage] : stagesOf(set)) {
      if (stage->parameters.empty()) continue;
      page.beginDetails("Parameters of " + stage->title);
      page.preformatted(stage->parameters.dump(2));
      page.endDetails();
    }
  }
  page.endSection();
}

}  // namespace pbrcheck::reports
