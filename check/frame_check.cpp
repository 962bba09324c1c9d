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

bool FrameComparison::pass() const { return allPass(rows); }

const Row* FrameComparison::find(const std::string& term) const { return findRow(rows, term); }

namespace {

// What every pixel of a check reads, and the checks of one pixel, stage by stage, each on the GPU's
// own values from the stage before.
class PixelCheck {
 public:
  PixelCheck(const render::Frame& f, const render::Renderer& renderer, const ref::BrdfModel& model,
             FrameComparison& out)
      : f_(f),
        s_(renderer.scene()),
        draws_(renderer.draws()),
        bake_(renderer.environment()),
        ibl_(bake_.environment()),
        model_(model),
        out_(out),
        inverse_vp_(glm::inverse(renderer.viewProjection())),
        inverse_vp_exact_(glm::inverse(glm::dmat4(renderer.viewProjection()))),
        light_(lightOf(s_.light)),
        env_intensity_(double(s_.environment.intensity)),
        camera_(v3(s_.camera.position)),
        view_direction_(v3(glm::normalize(s_.camera.target - s_.camera.position))) {}

  // Pixel i into the rows `acc`; its worst error over the tolerance into the error image and its
  // reference colour into the reference image.
  void operator()(int64_t i, std::vector<TermAccumulator>& acc) const {
    Pixel p{i, static_cast<int>(i % f_.width), static_cast<int>(i / f_.width), acc, 0.0, {}};
    const glm::vec4 linear(f_.linear.at(p.x, p.y, 0), f_.linear.at(p.x, p.y, 1),
                           f_.linear.at(p.x, p.y, 2), 1.0f);
    p.reference_linear = v3(linear);
    // The display image from the GPU's own linear image.
    p.addVec(kDisplay, 0,
             glm::vec4(f_.display.at(p.x, p.y, 0), f_.display.at(p.x, p.y, 1),
                       f_.display.at(p.x, p.y, 2), 0.0f),
             displayed(v3(linear)));
    const auto& rec = f_.records[static_cast<size_t>(i)];
    const bool drawn =
        rec.position.w != 0.0f || f_.sky[static_cast<size_t>(i)].direction != glm::vec4(0.0f);
    if (rec.position.w == 0.0f)
      background(p);
    else
      surface(p, rec, linear);
    const auto shown = displayed(p.reference_linear);
    for (int c = 0; c < 3; ++c)
      out_.reference.pixels[static_cast<size_t>(3 * i + c)] = static_cast<float>(shown[c].value);
    if (drawn)
      out_.error.pixels[static_cast<size_t>(i)] = static_cast<float>(std::min(p.worst, 1e30));
  }

 private:
  struct Pixel {
    int64_t i;
    int x, y;
    std::vector<TermAccumulator>& acc;
    double worst;
    Vec3<G> reference_linear;
    void add(RowIndex row, int c, float gpu, G ref) {
      worst = std::max(worst, acc[row].add(i, c, gpu, ref));
    }
    void addVec(RowIndex row, int first, const glm::vec4& gpu, const Vec3<G>& ref) {
      for (int c = 0; c < 3; ++c) add(row, first + c, gpu[c], ref[c]);
    }
  };

  Vec3<G> displayed(const Vec3<G>& linear) const {
    return ref::displayColor(linear, G(double(s_.post.exposure)),
                             static_cast<ref::ToneMap>(s_.post.tone_mapping),
                             static_cast<ref::DisplayGamma>(s_.post.gamma));
  }

  // The skybox (or nothing): the ray through the pixel's centre and the level-0 radiance there.
  void background(Pixel& p) const {
    const auto& sky = f_.sky[static_cast<size_t>(p.i)];
    if (sky.direction == glm::vec4(0.0f)) return;  // no skybox drawn
    const int w = f_.width, h = f_.height;
    const G fx(double(p.x) + 0.5), fy(double(h - 1 - p.y) + 0.5);
    const glm::vec<4, G, glm::defaultp> ndc_near{
        fx / G(double(w)) * G(2.0) - G(1.0), fy / G(double(h)) * G(2.0) - G(1.0), G(-1.0), G(1.0)};
    auto ndc_far = ndc_near;
    ndc_far.z = G(1.0);
    const auto n = mul(inverse_vp_, ndc_near), fr = mul(inverse_vp_, ndc_far);
    const Vec3<G> dir =
        ref::normalize(Vec3<G>{fr.x, fr.y, fr.z} / fr.w - Vec3<G>{n.x, n.y, n.z} / n.w);
    p.addVec(kSkybox, 0, sky.direction, dir);
    const Vec3<G> sky_ref =
        ref::pyramidSampleLevel(bake_.env, ibl_.prefiltered, v3(sky.direction), 0) * env_intensity_;
    p.addVec(kSkybox, 3, sky.color, sky_ref);
    p.reference_linear = sky_ref;
  }

  // The shading position against the depth buffer's, to 1/64 pixel and 8 ULP of depth.
  void position(Pixel& p, const render::PixelRecord& rec) const {
    const int w = f_.width, h = f_.height;
    const double z = f_.depth[static_cast<size_t>(p.i)];
    const glm::dvec3 q = fromDepth(inverse_vp_exact_, p.x, p.y, w, h, z);
    const double pixel = glm::length(fromDepth(inverse_vp_exact_, p.x + 1, p.y, w, h, z) - q);
    const double dz = glm::length(
        fromDepth(inverse_vp_exact_, p.x, p.y, w, h, z + 8.0 * 0x1p-24 * std::max(z, 0x1p-24)) - q);
    const double slack = pixel / 64.0 + dz + 16.0 * 0x1p-24 * glm::length(q);
    for (int c = 0; c < 3; ++c)
      p.add(kPosition, c, rec.position[c], G::withBound(q[c], slack / kBoundSafetyFactor));
  }

  // setupMaterial from the map texels the GPU fetched, and the shading normal.
  void materialAndNormal(Pixel& p, const render::PixelRecord& rec,
                         const render::DrawInfo& d) const {
    ref::MapTexels<G> t;
    t.albedo = v3(rec.albedo);
    t.roughness = G(double(rec.albedo.w));
    t.normal = v3(rec.normal_map);
    t.metalness = G(double(rec.normal_map.w));
    t.emissive = v3(rec.emissive_map);
    t.ao = G(double(rec.emissive_map.w));
    t.opacity = G(double(rec.opacity_map.x));
    const ref::MatProps<G> m = ref::setupMaterial(factorsOf(d), t);
    p.addVec(kMaterial, 0, rec.mat_color, m.color);
    p.add(kMaterial, 3, rec.mat_color.w, m.roughness);
    p.add(kMaterial, 4, rec.mat_scalars.x, m.metalness);
    p.add(kMaterial, 5, rec.mat_scalars.y, m.ambient_occlusion);
    p.add(kMaterial, 6, rec.mat_scalars.z, m.opacity);
    p.addVec(kMaterial, 7, rec.mat_emissive, m.emissive);
    const Vec3<G> N = v3(rec.normal);
    if (!(d.maps & (1 << static_cast<int>(scene::MapKind::kNormal))))
      return p.addVec(kNormal, 0, rec.shading_normal, N);
    ref::SurfaceDerivatives<G> sd;
    sd.dpdx = v3(rec.dpdx);
    sd.dpdy = v3(rec.dpdy);
    sd.duvdx = {G(double(rec.uv.z)), G(double(rec.uv.w))};
    sd.duvdy = {G(double(rec.duvdy.x)), G(double(rec.duvdy.y))};
    const ref::Vec4<G> tangent{G(double(rec.tangent.x)), G(double(rec.tangent.y)),
                               G(double(rec.tangent.z)), G(double(rec.tangent.w))};
    p.addVec(kNormal, 0, rec.shading_normal,
             ref::perturbNormal(N, tangent, sd, v3(rec.normal_map), G(double(d.normal_scale))));
  }

  void surface(Pixel& p, const render::PixelRecord& rec, const glm::vec4& linear) const {
    const auto& d = draws_.at(static_cast<size_t>(rec.position.w) - 1);
    position(p, rec);
    materialAndNormal(p, rec, d);
    // Shading on the GPU's own material and shading normal.
    ref::MatProps<G> gm;
    gm.color = v3(rec.mat_color);
    gm.roughness = G(double(rec.mat_color.w));
    gm.metalness = G(double(rec.mat_scalars.x));
    gm.ambient_occlusion = G(double(rec.mat_scalars.y));
    gm.opacity = G(double(rec.mat_scalars.z));
    gm.emissive = v3(rec.mat_emissive);
    const Vec3<G> P = v3(rec.position), Ns = v3(rec.shading_normal);
    const Vec3<G> V = s_.camera.perspective ? ref::normalize(camera_ - P) : -view_direction_;
    const auto lit = ref::getPixelColor(P, Ns, V, gm, s_.light.enabled, light_, bake_.env, ibl_,
                                        env_intensity_, model_);
    p.addVec(kDirect, 0, rec.direct, lit.direct);
    p.addVec(kIbl, 0, rec.ibl, lit.ibl);
    // The colour from the GPU's own terms.
    const auto color = ref::combineLighting(v3(rec.direct), v3(rec.ibl), gm);
    p.addVec(kColor, 0, rec.color, Vec3<G>(color));
    p.add(kColor, 3, rec.color.w, color.w);
    // The reference's colour, blended as the GPU blended it.
    const auto lit_color = ref::combineLighting(lit.direct, lit.ibl, gm);
    for (int c = 0; c < 3; ++c)
      p.reference_linear[c] =
          G(double(linear[c]) + double(rec.color.w) * (lit_color[c].value - double(rec.color[c])));
  }

  const render::Frame& f_;
  const scene::Scene& s_;
  const std::vector<render::DrawInfo>& draws_;
  const ibl::BakeResult& bake_;
  const ref::IblEnvironment ibl_;
  const ref::BrdfModel& model_;
  FrameComparison& out_;
  const glm::mat4 inverse_vp_;  // the float matrix the skybox shader reads
  const glm::dmat4 inverse_vp_exact_;
  const ref::PointLight<G> light_;
  const G env_intensity_;
  const Vec3<G> camera_, view_direction_;
};

}  // namespace

FrameComparison checkFrame(const render::Frame& f, const render::Renderer& renderer,
                           const ref::BrdfModel& model) {
  const auto& draws = renderer.draws();
  const int w = f.width, h = f.height;
  FrameComparison out;
  out.pixels = int64_t{w} * h;
  out.error = Image::zeros(w, h, 1);
  out.reference = Image::zeros(w, h, 3);
  std::vector<TermAccumulator> rows = makeRows();
  accumulateInOrder(rows, out.pixels, 1024, PixelCheck(f, renderer, model, out));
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
