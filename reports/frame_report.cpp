#include "reports/frame_report.h"

#include <cmath>
#include <cstdio>

#include "io/files.h"
#include "reports/ibl_report.h"
#include "reports/version.h"

namespace pbrcheck::reports {

std::vector<std::filesystem::path> writeFrame(const std::filesystem::path& dir,
                                              const render::Frame& f, const render::Renderer& r,
                                              const gpu::GpuInfo& gpu) {
  writeExr(dir / "frame.exr", f.linear, {.half = false});
  writePng(dir / "frame.png", f.display);
  nlohmann::json draws = nlohmann::json::array();
  for (const auto& d : r.draws())
    draws.push_back({{"entity", d.entity},
                     {"triangles", d.triangles},
                     {"maps", d.maps},
                     {"transparent", d.transparent},
                     {"displaced", d.displaced}});
  const nlohmann::json doc{
      {"tool", "pbrcheck render"},
      {"pbrcheck", std::string(kPbrcheckVersion) + " (" + kPbrcheckCommit + ")"},
      {"gpu",
       {{"renderer", gpu.renderer},
        {"vendor", gpu.vendor},
        {"version", gpu.version},
        {"platform", gpu.platform}}},
      {"scene", scene::toJson(r.scene())},
      {"draws", draws},
      {"triangles", r.triangles()},
      {"images", {{"frame.exr", pixelHash(f.linear)}, {"frame.png", pixelHash(f.display)}}},
      {"timing_ms", {{"frame", f.gpu_ms}}}};
  writeFileAtomic(dir / "render.json", doc.dump(2) + "\n");
  return {dir / "frame.exr", dir / "frame.png", dir / "render.json"};
}

nlohmann::json toJson(const check::FrameComparison& c) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& r : c.rows) rows.push_back(toJson(r.stats, r.worst_where));
  return {{"pixels", c.pixels}, {"background", c.background}, {"rows", rows}, {"pass", c.pass()}};
}

nlohmann::json toJson(const check::FrameValidation& v) {
  nlohmann::json doc{{"width", v.width},
                     {"height", v.height},
                     {"check", toJson(v.comparison)},
                     {"pass", v.pass()},
                     {"timing_seconds", {{"check", v.seconds}, {"mutants", v.seconds_mutants}}}};
  if (!v.mutants.empty()) doc["mutants"] = toJson(v.mutants);
  return doc;
}

std::vector<std::filesystem::path> writeFrameCheck(const std::filesystem::path& dir,
                                                   const check::FrameComparison& c,
                                                   const render::Frame&) {
  writeExr(dir / "error.exr", c.error, {.half = false, .channel_names = {"Y"}});
  writePng(dir / "error.png", check::errorHeatMap(c.error));
  writeFileAtomic(dir / "check.json", toJson(c).dump(2) + "\n");
  return {dir / "error.exr", dir / "error.png", dir / "check.json"};
}

void printFrameCheck(std::ostream& out, const check::FrameComparison& c) {
  char line[320];
  out << "Pixel check (" << c.pixels << " pixels, " << c.background << " background):\n";
  std::snprintf(line, sizeof line, "  %-10s %9s %9s %9s %9s %9s %7s  %-5s %s\n", "row", "values",
                "max rel", "p99 rel", "err/tol", "unbounded", "fails", "", "worst at");
  out << line;
  for (const auto& r : c.rows) {
    const auto& t = r.stats;
    std::snprintf(line, sizeof line, "  %-10s %9lld %9.2e %9.2e %9.2e %9lld %7lld  %-5s %s\n",
                  t.term.c_str(), static_cast<long long>(t.values), t.max_relative, t.p99_relative,
                  t.max_bound_ratio, static_cast<long long>(t.unbounded),
                  static_cast<long long>(t.failures), t.pass() ? "pass" : "FAIL",
                  r.worst_where.c_str());
    out << line;
  }
}

}  // namespace pbrcheck::reports
