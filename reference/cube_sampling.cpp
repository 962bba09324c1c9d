#include "reference/cube_sampling.h"

namespace pbrcheck::ref {
namespace {

using G = GlslFloat;

Vec3<double> valuesOf(const Vec3<G>& v) { return {v.x.value, v.y.value, v.z.value}; }

double maxDifference(const Vec3<double>& a, const Vec3<double>& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

void widen(Vec3<G>& v, double extra) {
  v.x.bound += extra;
  v.y.bound += extra;
  v.z.bound += extra;
}

// A few integers held in place: the candidates below are computed for every filtered sample.
struct Candidates {
  int v[5];
  int n = 0;
  void push_back(int x) { v[n++] = x; }
  bool empty() const { return n == 0; }
  const int* begin() const { return v; }
  const int* end() const { return v + n; }
};

// The integers floor() may return on the GPU for x: every floor over [x - bound, x + bound] (at
// most 5 for a bound of at most 2). Empty when the position is not known to within a few cells
// (then no bound is claimed).
Candidates floorCandidates(const G& x) {
  Candidates c;
  if (!std::isfinite(x.value) || !std::isfinite(x.bound) || x.bound > 2.0) return c;
  for (double f = std::floor(x.value - x.bound); f <= std::floor(x.value + x.bound); f += 1.0)
    c.push_back(static_cast<int>(f));
  return c;
}

// (s, t) of direction d on the face of axis `axis` (0 x, 1 y, 2 z) on the side of its sign:
// what the GPU computes if its major-axis comparison picks that axis.
int faceCoordinatesOnAxis(const Vec3<double>& r, int axis, double& s, double& t) {
  double sc, tc, ma;
  int face;
  if (axis == 0) {
    face = r.x >= 0.0 ? 0 : 1;
    ma = std::abs(r.x);
    sc = face == 0 ? -r.z : r.z;
    tc = -r.y;
  } else if (axis == 1) {
    face = r.y >= 0.0 ? 2 : 3;
    ma = std::abs(r.y);
    sc = r.x;
    tc = face == 2 ? r.z : -r.z;
  } else {
    face = r.z >= 0.0 ? 4 : 5;
    ma = std::abs(r.z);
    sc = face == 4 ? r.x : -r.x;
    tc = -r.y;
  }
  s = (sc / ma + 1.0) * 0.5;
  t = (tc / ma + 1.0) * 0.5;
  return face;
}

// Axes the GPU's major-axis choice may land on: those whose |component| can reach the largest
// lower end of the others.
Candidates axisCandidates(const Vec3<G>& d) {
  const double lo[3] = {std::abs(d.x.value) - d.x.bound, std::abs(d.y.value) - d.y.bound,
                        std::abs(d.z.value) - d.z.bound};
  const double hi[3] = {std::abs(d.x.value) + d.x.bound, std::abs(d.y.value) + d.y.bound,
                        std::abs(d.z.value) + d.z.bound};
  const double best_lo = std::max({lo[0], lo[1], lo[2]});
  Candidates axes;
  for (int k = 0; k < 3; ++k)
    if (hi[k] >= best_lo) axes.push_back(k);
  return axes;
}

}  // namespace

Vec3<G> pyramidBilinear(const EnvTexels& env, const PyramidLayout& p, int level, int face, G s,
                        G t) {
  // pyramidBilinearImpl, with x and y kept for the candidates.
  const int n = p.levelSize(level);
  const G x = s * G(double(n)) - G(0.5), y = t * G(double(n)) - G(0.5);
  const double fx = std::floor(x.value), fy = std::floor(y.value);
  Vec3<G> r = pyramidBilinearCell(env, p, level, face, static_cast<int>(fx), static_cast<int>(fy),
                                  x - G(fx), y - G(fy));
  const auto cxs = floorCandidates(x), cys = floorCandidates(y);
  if (cxs.empty() || cys.empty()) {
    widen(r, INFINITY);
    return r;
  }
  const Vec3<double> base = valuesOf(r);
  const int px = static_cast<int>(std::floor(x.value)), py = static_cast<int>(std::floor(y.value));
  double extra = 0.0;
  for (int cx : cxs)
    for (int cy : cys) {
      if (cx == px && cy == py) continue;
      const auto alt =
          pyramidBilinearCell<double>(env, p, level, face, cx, cy, x.value - cx, y.value - cy);
      extra = std::max(extra, maxDifference(alt, base));
    }
  widen(r, extra);
  return r;
}

Vec3<G> pyramidTrilinear(const EnvTexels& env, const PyramidLayout& p, const Vec3<G>& dir, G lod) {
  // pyramidTrilinearImpl, with the face, (s, t) and the level kept for the candidates.
  G s0, t0;
  const int face0 = cubeFaceCoordinates(dir, s0, t0);
  const G l = clamp(lod, G(0.0), G(double(p.levels - 1)));
  const double l0 = std::floor(l.value);
  const int level0 = static_cast<int>(l0);
  Vec3<G> r = pyramidTrilinearDecided(env, p, face0, s0, t0, level0, l - G(l0));
  const auto levels = floorCandidates(l);
  if (levels.empty()) {
    widen(r, INFINITY);
    return r;
  }
  const Vec3<double> d = valuesOf(dir);
  const Vec3<double> base = valuesOf(r);
  double extra = 0.0;
  for (int axis : axisCandidates(dir)) {
    double s, t;
    const int face = faceCoordinatesOnAxis(d, axis, s, t);
    for (int level : levels) {
      if (level < 0 || level > p.levels - 1 || (face == face0 && level == level0)) continue;
      const auto alt = pyramidTrilinearDecided<double>(env, p, face, s, t, level, l.value - level);
      extra = std::max(extra, maxDifference(alt, base));
    }
  }
  widen(r, extra);
  return r;
}

Vec3<G> pyramidSampleLevel(const EnvTexels& env, const PyramidLayout& p, const Vec3<G>& dir,
                           int level) {
  G s0, t0;
  const int face0 = cubeFaceCoordinates(dir, s0, t0);
  Vec3<G> r = pyramidBilinear(env, p, level, face0, s0, t0);
  const Vec3<double> d = valuesOf(dir), base = valuesOf(r);
  double extra = 0.0;
  for (int axis : axisCandidates(dir)) {
    double s, t;
    const int face = faceCoordinatesOnAxis(d, axis, s, t);
    if (face == face0) continue;
    extra =
        std::max(extra, maxDifference(pyramidBilinear<double>(env, p, level, face, s, t), base));
  }
  widen(r, extra);
  return r;
}

Vec3<G> equirectBilinear(const EnvTexels& env, const EquirectLayout& e, const Vec3<G>& d) {
  G u, v;
  equirectCoordinates(d, u, v);
  Vec3<G> r = equirectBilinearAt(env, e, u, v);
  // Longitude wraps, so u near 0 or 1 (the GPU's atan on the other side of its branch cut) reads
  // the same texels; only the floor() of each axis can move the cell.
  const G x = u * G(double(e.width)) - G(0.5), y = v * G(double(e.height)) - G(0.5);
  const auto cxs = floorCandidates(x), cys = floorCandidates(y);
  if (cxs.empty() || cys.empty()) {
    widen(r, INFINITY);
    return r;
  }
  const int px = static_cast<int>(std::floor(x.value)), py = static_cast<int>(std::floor(y.value));
  const Vec3<double> base = valuesOf(r);
  double extra = 0.0;
  for (int cx : cxs)
    for (int cy : cys) {
      if (cx == px && cy == py) continue;
      const int wrapped = cx < -1 ? cx + e.width : (cx > e.width - 1 ? cx - e.width : cx);
      const auto alt =
          equirectBilinearCell<double>(env, e, wrapped, cy, x.value - cx, y.value - cy);
      extra = std::max(extra, maxDifference(alt, base));
    }
  widen(r, extra);
  return r;
}

glm::vec<2, G, glm::defaultp> table2DBilinear(const EnvTexels& env, const Table2DLayout& tl, G cx,
                                              G cy) {
  auto r = table2DBilinear<G>(env, tl, cx, cy);
  const G x = cx * G(double(tl.width)) - G(0.5), y = cy * G(double(tl.height)) - G(0.5);
  const auto xs = floorCandidates(x), ys = floorCandidates(y);
  if (xs.empty() || ys.empty()) {
    r.x.bound = r.y.bound = INFINITY;
    return r;
  }
  const int px = static_cast<int>(std::floor(x.value)), py = static_cast<int>(std::floor(y.value));
  double extra = 0.0;
  for (int fx : xs)
    for (int fy : ys) {
      if (fx == px && fy == py) continue;
      const auto alt = table2DBilinearCell<double>(env, tl, fx, fy, x.value - fx, y.value - fy);
      extra = std::max({extra, std::abs(alt.x - r.x.value), std::abs(alt.y - r.y.value)});
    }
  r.x.bound += extra;
  r.y.bound += extra;
  return r;
}

}  // namespace pbrcheck::ref
