#include "check/frame_check.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <cmath>
#include <cstdio>

#include "reference/material_maps.h"
#include "reference/normal_mapping.h"
#include "reference/pixel_color.h"
#include "reference/tonemap.h"

namespace pbrcheck::check {
namespace {

using G = ref::GlslFloat;
using ref::Vec3;

enum RowIndex { kPosition, kMaterial, kNormal, kDirect, kIbl, kColor, kSkybox, kDisplay, kRows };

std::vector<TermAccumulator> makeRows() {
  return {
      TermAccumulator("position", {"x", "y", "z"}),
      TermAccumulator("setupMaterial", {"color.r", "color.g", "color.b", "roughness", "metalness",
                                        "ao", "opacity", "emissive.r", "emissive.g", "emissive.b"}),
      TermAccumulator("perturbNormal", {"x", "y", "z"}),
      TermAccumulator("shadePointLight", {"r", "g", "b"}),
      TermAccumulator("computeIBL", {"r", "g", "b"}),
      TermAccumulator("combineLighting", {"r", "g", "b", "alpha"}),
      TermAccumulator("skybox", {"direction.x", "direction.y", "direction.z", "r", "g", "b"}),
      TermAccumulator("displayColor", {"r", "g", "b"})};
}

Vec3<G> v3(const glm::vec4& v) { return ref::fromFloat<G>(glm::vec3(v)); }
Vec3<G> v3(const glm::vec3& v) { return ref::fromFloat<G>(v); }

// mat4 * vec4 as GLSL writes it: column-major, each component a sum of four products.
glm::vec<4, G, glm::defaultp> mul(const glm::mat4& m, const glm::vec<4, G, glm::defaultp>& v) {
  glm::vec<4, G, glm::defaultp> r;
  for (int row = 0; row < 4; ++row)
    r[row] = G(double(m[0][row])) * v.x + G(double(m[1][row])) * v.y + G(double(m[2][row])) * v.z +
             G(double(m[3][row])) * v.w;
  return r;
}

ref::PointLight<G> lightOf(const scene::Light& l) {
  ref::PointLight<G> p;
  p.position = v3(l.position);
  p.color = v3(l.color);
  p.intensity = G(double(l.intensity));
  p.range = G(double(l.range));
  return p;
}

ref::MaterialFactors<G> factorsOf(const render::DrawInfo& d) {
  ref::MaterialFactors<G> f;
  f.color = v3(d.color);
  f.roughness = G(double(d.roughness));
  f.metalness = G(double(d.metalness));
  f.emissive = v3(d.emissive);
  f.opacity = G(double(d.opacity));
  f.normal_scale = G(double(d.normal_scale));
  return f;
}

// The world-space point the depth buffer gives at the centre of pixel (x, y) (row 0 at the top),
// in double.
glm::dvec3 fromDepth(const glm::dmat4& inverse_vp, int x, int y, int w, int h, double depth) {
  const glm::dvec4 ndc((x + 0.5) / w * 2.0 - 1.0, (h - 1 - y + 0.5) / h * 2.0 - 1.0,
                       depth * 2.0 - 1.0, 1.0);
  const glm::dvec4 p = inverse_vp * ndc;
  return glm::dvec3(p) / p.w;
}

}  // namespace

bool FrameComparison::pass() const {
  for (const auto& r : rows)
    if (!r.stats.pass()) return false;
  return true;
}

const Row* FrameComparison::find(const std::string& term) const {
  for (const auto& r : rows)
    if (r.stats.term == term) return &r;
  return nullptr;
}

FrameComparison checkFrame(const render::Frame& f, const render::Renderer& renderer,
                           const ref::BrdfModel& model) {
  const scene::Scene& s = renderer.scene();
  const auto& draws = renderer.draws();
  const auto& bake = renderer.environment();
  const ref::IblEnvironment ibl = bake.environment();
  const ref::EnvTexels& env = bake.env;
  const int w = f.width, h = f.height;
  const glm::mat4 vp = renderer.viewProjection();
  const glm::mat4 inverse_vp = glm::inverse(vp);  // the float matrix the skybox shader reads
  const glm::dmat4 inverse_vp_exact = glm::inverse(glm::dmat4(vp));
  const ref::PointLight<G> light = lightOf(s.light);
  const G env_intensity(double(s.environment.intensity));
  const Vec3<G> camera = v3(s.camera.position);
  const Vec3<G> view_direction = v3(glm::normalize(s.camera.target - s.camera.position));

  FrameComparison out;
  out.pixels = int64_t{w} * h;
  out.error.width = w;
  out.error.height = h;
  out.error.channels = 1;
  out.error.pixels.assign(static_cast<size_t>(w) * h, 0.0f);
  out.reference.width = w;
  out.reference.height = h;
  out.reference.channels = 3;
  out.reference.pixels.assign(static_cast<size_t>(w) * h * 3, 0.0f);

  std::vector<TermAccumulator> rows = makeRows();
  accumulateInOrder(rows, out.pixels, 1024, [&](int64_t i, std::vector<TermAccumulator>& acc) {
    const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
    double worst = 0.0;
    auto add = [&](RowIndex row, int c, float gpu, G ref) {
      worst = std::max(worst, acc[row].add(i, c, gpu, ref));
    };
    auto addVec = [&](RowIndex row, int first, const glm::vec4& gpu, const Vec3<G>& ref) {
      for (int c = 0; c < 3; ++c) add(row, first + c, gpu[c], ref[c]);
    };
    const auto& rec = f.records[static_cast<size_t>(i)];
    const glm::vec4 linear(f.linear.at(x, y, 0), f.linear.at(x, y, 1), f.linear.at(x, y, 2), 1.0f);
    Vec3<G> reference_linear = v3(linear);
    auto keepReference = [&] {
      const auto shown = ref::displayColor(reference_linear, G(double(s.post.exposure)),
                                           static_cast<ref::ToneMap>(s.post.tone_mapping),
                                           static_cast<ref::DisplayGamma>(s.post.gamma));
      for (int c = 0; c < 3; ++c)
        out.reference.pixels[static_cast<size_t>(3 * i + c)] = static_cast<float>(shown[c].value);
    };

    // The display image from the GPU's own linear image.
    const auto display = ref::displayColor(v3(linear), G(double(s.post.exposure)),
                                           static_cast<ref::ToneMap>(s.post.tone_mapping),
                                           static_cast<ref::DisplayGamma>(s.post.gamma));
    addVec(kDisplay, 0,
           glm::vec4(f.display.at(x, y, 0), f.display.at(x, y, 1), f.display.at(x, y, 2), 0.0f),
           display);

    if (rec.position.w == 0.0f) {  // background: the skybox (or nothing)
      const auto& sky = f.sky[static_cast<size_t>(i)];
      if (sky.direction == glm::vec4(0.0f)) return keepReference();  // no skybox drawn
      const G fx(double(x) + 0.5), fy(double(h - 1 - y) + 0.5);
      const glm::vec<4, G, glm::defaultp> ndc_near{fx / G(double(w)) * G(2.0) - G(1.0),
                                                   fy / G(double(h)) * G(2.0) - G(1.0), G(-1.0),
                                                   G(1.0)};
      auto ndc_far = ndc_near;
      ndc_far.z = G(1.0);
      const auto n = mul(inverse_vp, ndc_near), fr = mul(inverse_vp, ndc_far);
      const Vec3<G> dir =
          ref::normalize(Vec3<G>{fr.x, fr.y, fr.z} / fr.w - Vec3<G>{n.x, n.y, n.z} / n.w);
      addVec(kSkybox, 0, sky.direction, dir);
      const Vec3<G> sky_ref =
          ref::pyramidSampleLevel(env, ibl.prefiltered, v3(sky.direction), 0) * env_intensity;
      addVec(kSkybox, 3, sky.color, sky_ref);
      reference_linear = sky_ref;
    } else {
      const auto& d = draws.at(static_cast<size_t>(rec.position.w) - 1);
      const Vec3<G> P = v3(rec.position), N = v3(rec.normal);
      {  // The shading position against the depth buffer's, to 1/64 pixel and 8 ULP of depth.
        const double z = f.depth[static_cast<size_t>(i)];
        const glm::dvec3 q = fromDepth(inverse_vp_exact, x, y, w, h, z);
        const double pixel = glm::length(fromDepth(inverse_vp_exact, x + 1, y, w, h, z) - q);
        const double dz = glm::length(
            fromDepth(inverse_vp_exact, x, y, w, h, z + 8.0 * 0x1p-24 * std::max(z, 0x1p-24)) - q);
        const double slack = pixel / 64.0 + dz + 16.0 * 0x1p-24 * glm::length(q);
        for (int c = 0; c < 3; ++c)
          add(kPosition, c, rec.position[c], G::withBound(q[c], slack / kBoundSafetyFactor));
      }
      ref::MapTexels<G> t;
      t.albedo = v3(rec.albedo);
      t.roughness = G(double(rec.albedo.w));
      t.normal = v3(rec.normal_map);
      t.metalness = G(double(rec.normal_map.w));
      t.emissive = v3(rec.emissive_map);
      t.ao = G(double(rec.emissive_map.w));
      t.opacity = G(double(rec.opacity_map.x));
      const ref::MatProps<G> m = ref::setupMaterial(factorsOf(d), t);
      addVec(kMaterial, 0, rec.mat_color, m.color);
      add(kMaterial, 3, rec.mat_color.w, m.roughness);
      add(kMaterial, 4, rec.mat_scalars.x, m.metalness);
      add(kMaterial, 5, rec.mat_scalars.y, m.ambient_occlusion);
      add(kMaterial, 6, rec.mat_scalars.z, m.opacity);
      addVec(kMaterial, 7, rec.mat_emissive, m.emissive);

      if (d.maps & (1 << static_cast<int>(scene::MapKind::kNormal))) {
        ref::SurfaceDerivatives<G> sd;
        sd.dpdx = v3(rec.dpdx);
        sd.dpdy = v3(rec.dpdy);
        sd.duvdx = {G(double(rec.uv.z)), G(double(rec.uv.w))};
        sd.duvdy = {G(double(rec.duvdy.x)), G(double(rec.duvdy.y))};
        const ref::Vec4<G> tangent{G(double(rec.tangent.x)), G(double(rec.tangent.y)),
                                   G(double(rec.tangent.z)), G(double(rec.tangent.w))};
        addVec(kNormal, 0, rec.shading_normal,
               ref::perturbNormal(N, tangent, sd, v3(rec.normal_map), G(double(d.normal_scale))));
      } else {
        addVec(kNormal, 0, rec.shading_normal, N);
      }

      // Shading on the GPU's own material and shading normal.
      ref::MatProps<G> gm;
      gm.color = v3(rec.mat_color);
      gm.roughness = G(double(rec.mat_color.w));
      gm.metalness = G(double(rec.mat_scalars.x));
      gm.ambient_occlusion = G(double(rec.mat_scalars.y));
      gm.opacity = G(double(rec.mat_scalars.z));
      gm.emissive = v3(rec.mat_emissive);
      const Vec3<G> Ns = v3(rec.shading_normal);
      const Vec3<G> V = s.camera.perspective ? ref::normalize(camera - P) : -view_direction;
      const auto lit =
          ref::getPixelColor(P, Ns, V, gm, s.light.enabled, light, env, ibl, env_intensity, model);
      addVec(kDirect, 0, rec.direct, lit.direct);
      addVec(kIbl, 0, rec.ibl, lit.ibl);
      // The colour from the GPU's own terms.
      const auto color = ref::combineLighting(v3(rec.direct), v3(rec.ibl), gm);
      addVec(kColor, 0, rec.color, Vec3<G>(color));
      add(kColor, 3, rec.color.w, color.w);
      const auto lit_color = ref::combineLighting(lit.direct, lit.ibl, gm);
      for (int c = 0; c < 3; ++c)
        reference_linear[c] = G(double(linear[c]) +
                                double(rec.color.w) * (lit_color[c].value - double(rec.color[c])));
    }
    keepReference();
    out.error.pixels[static_cast<size_t>(i)] = static_cast<float>(std::min(worst, 1e30));
  });
  for (const auto& a : rows) {
    Row r = makeRow(a, "", [&](int64_t k) {
      const auto& rec = f.records[static_cast<size_t>(k)];
      char buf[96];
      std::snprintf(buf, sizeof buf, "pixel (%lld, %lld)", static_cast<long long>(k % w),
                    static_cast<long long>(k / w));
      std::string where = buf;
      if (rec.position.w > 0.0f)
        where += ", " + draws.at(static_cast<size_t>(rec.position.w) - 1).entity;
      return where;
    });
    if (r.stats.values > 0) out.rows.push_back(std::move(r));
  }
  for (const auto& rec : f.records) out.background += rec.position.w == 0.0f ? 1 : 0;
  return out;
}

Image errorHeatMap(const Image& error) {
  Image scaled = error;
  for (float& v : scaled.pixels)
    v = static_cast<float>((std::clamp(std::log10(std::max(v, 1e-12f)), -4.0f, 1.0f) + 4.0f) /
                           5.0f);
  return colorMapped(scaled, "inferno");
}

}  // namespace pbrcheck::check
