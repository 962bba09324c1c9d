#include "reports/pixel_probe.h"

#include <cstdio>

namespace pbrcheck::reports {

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
