#include "reports/frame_report.h"

#include <cmath>
#include <cstdio>

#include "io/files.h"
#include "reports/ibl_report.h"
#include "reports/validate_report.h"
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
      {"command", commandLine()},
      {"date", startTime()},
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

void printPixelRecord(std::ostream& out, const render::Frame& f, const render::Renderer& r, int x,
                      int y) {
  const auto& rec = f.records.at(static_cast<size_t>(y) * f.width + x);
  auto v = [](const glm::vec4& a, int n) {
    char buf[128];
    if (n == 1) std::snprintf(buf, sizeof buf, "%.6g", a.x);
    if (n == 2) std::snprintf(buf, sizeof buf, "(%.6g, %.6g)", a.x, a.y);
    if (n == 3) std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", a.x, a.y, a.z);
    if (n == 4) std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g, %.6g)", a.x, a.y, a.z, a.w);
    return std::string(buf);
  };
  out << "Pixel (" << x << ", " << y << "): ";
  if (rec.position.w == 0.0f) {
    const auto& sky = f.sky.at(static_cast<size_t>(y) * f.width + x);
    out << "background; direction " << v(sky.direction, 3) << ", radiance " << v(sky.color, 3)
        << "\n";
    return;
  }
  const auto& d = r.draws().at(static_cast<size_t>(rec.position.w) - 1);
  std::string maps;
  for (int k = 0; k < scene::kMapKinds; ++k)
    if (d.maps & (1 << k))
      maps +=
          (maps.empty() ? "" : ", ") + std::string(scene::mapName(static_cast<scene::MapKind>(k)));
  out << d.entity << " (maps: " << (maps.empty() ? "none" : maps) << ")\n"
      << "  position " << v(rec.position, 3) << ", depth " << rec.duvdy.z << "\n"
      << "  normal " << v(rec.normal, 3) << (rec.normal.w != 0.0f ? " front" : " back")
      << ", tangent " << v(rec.tangent, 4) << "\n"
      << "  uv " << v(rec.uv, 2) << ", duv/dx " << v({rec.uv.z, rec.uv.w, 0, 0}, 2) << ", duv/dy "
      << v(rec.duvdy, 2) << "\n"
      << "  texels: albedo " << v(rec.albedo, 3) << ", normal " << v(rec.normal_map, 3)
      << ", roughness " << rec.albedo.w << ", metalness " << rec.normal_map.w << ", ao "
      << rec.emissive_map.w << ", emissive " << v(rec.emissive_map, 3) << ", opacity "
      << rec.opacity_map.x << "\n"
      << "  factors: color " << v(glm::vec4(d.color, 0), 3) << ", roughness " << d.roughness
      << ", metalness " << d.metalness << ", emissive " << v(glm::vec4(d.emissive, 0), 3)
      << ", opacity " << d.opacity << "\n"
      << "  material: color " << v(rec.mat_color, 3) << ", roughness " << rec.mat_color.w
      << ", metalness " << rec.mat_scalars.x << ", ao " << rec.mat_scalars.y << ", opacity "
      << rec.mat_scalars.z << ", emissive " << v(rec.mat_emissive, 3) << "\n"
      << "  shading normal " << v(rec.shading_normal, 3) << "\n"
      << "  direct " << v(rec.direct, 3) << ", ibl " << v(rec.ibl, 3) << ", color "
      << v(rec.color, 4) << "\n";
}

}  // namespace pbrcheck::reports
