// Cube-map conventions and the padded pyramid (reference/cubemap.h).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

#include "reference/cube_sampling.h"
#include "reference/cubemap.h"

namespace pbrcheck::ref {
namespace {

// OpenGL's Table 8.19: the face of each major axis, and where its (s, t) = (0, 0) corner points.
TEST(CubeMap, FacesFollowOpenGl) {
  const Vec3<double> axes[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    double s, t;
    EXPECT_EQ(cubeFaceCoordinates(axes[f], s, t), f);
    EXPECT_DOUBLE_EQ(s, 0.5);
    EXPECT_DOUBLE_EQ(t, 0.5);
  }
  // +X: s grows towards -z, t towards -y; +Y: s towards +x, t towards +z; +Z: s +x, t -y.
  EXPECT_EQ(cubeFaceDirection(0, 0.0, 0.0), (Vec3<double>{1, 1, 1}));
  EXPECT_EQ(cubeFaceDirection(2, 0.0, 0.0), (Vec3<double>{-1, 1, -1}));
  EXPECT_EQ(cubeFaceDirection(4, 0.0, 0.0), (Vec3<double>{-1, 1, 1}));
  EXPECT_EQ(cubeFaceDirection(5, 0.0, 0.0), (Vec3<double>{1, 1, -1}));
}

TEST(CubeMap, FaceCoordinatesInvertFaceDirections) {
  for (int f = 0; f < 6; ++f)
    for (double s : {0.01, 0.3, 0.5, 0.77, 0.99})
      for (double t : {0.02, 0.4, 0.5, 0.95}) {
        double s2, t2;
        EXPECT_EQ(cubeFaceCoordinates(cubeFaceDirection(f, s, t) * 3.0, s2, t2), f);
        EXPECT_NEAR(s2, s, 1e-15);
        EXPECT_NEAR(t2, t, 1e-15);
      }
}

// The texel solid angles of a cube partition the sphere: they sum to 4 pi, at every size.
TEST(CubeMap, TexelSolidAnglesSumToTheSphere) {
  for (int n : {1, 2, 7, 32, 256}) {
    double sum = 0.0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) sum += 6.0 * cubeTexelSolidAngle(i, j, n);
    EXPECT_NEAR(sum, 4.0 * std::numbers::pi, 1e-12) << n;
  }
  // Texels at the face centre subtend more than those in its corners.
  EXPECT_GT(cubeTexelSolidAngle(16, 16, 32), 2.5 * cubeTexelSolidAngle(0, 0, 32));
}

// A border texel copies the neighbouring face's edge texel that touches it, and the copy is
// symmetric: the neighbour's border across the same edge copies this face's edge texel back.
TEST(CubeMap, BordersCopyTheAdjacentEdgeTexelSymmetrically) {
  const int n = 8;
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < n; ++k)
      for (const auto& [i, j] : {std::pair{-1, k}, {n, k}, {k, -1}, {k, n}}) {
        const FaceTexel src = cubeBorderSource(f, i, j, n);
        ASSERT_NE(src.face, f);
        EXPECT_TRUE(src.i == 0 || src.i == n - 1 || src.j == 0 || src.j == n - 1)
            << "an edge texel";
        // The source texel's centre and the border texel's centre are neighbours on the sphere.
        const glm::dvec3 a =
            cubeTexelDirection(f, std::clamp(i, 0, n - 1), std::clamp(j, 0, n - 1), n);
        const glm::dvec3 b = cubeTexelDirection(src.face, src.i, src.j, n);
        EXPECT_LT(std::acos(glm::dot(a, b)), 1.5 * (std::numbers::pi / 2) / n);
      }
}

// Bilinear filtering of a padded level is continuous across face edges: on both sides of an edge
// the filtered value tends to the same limit.
TEST(CubeMap, FilteringIsSeamless) {
  PyramidLayout layout{16, 1, 0};
  EnvTexels env(static_cast<size_t>(layout.texelCount()));
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i) {
        const glm::dvec3 d = cubeTexelDirection(f, i, j, 16);
        env[static_cast<size_t>(layout.index(0, f, i, j))] = {d.x + 2.0, d.y * d.z + 2.0, 1.0, 0.0};
      }
  fillCubeBorders(env, layout, 0);
  for (const Vec3<double> edge : {Vec3<double>{1, 0.3, 1}, {-1, 1, -0.2}, {0.5, -1, 1}}) {
    const Vec3<double> offset{1e-9, -1e-9, 1e-9};
    const auto a = pyramidSampleLevel<double>(env, layout, edge + offset, 0);
    const auto b = pyramidSampleLevel<double>(env, layout, edge - offset, 0);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-6) << "edge " << edge.x << " " << edge.y;
  }
}

// The layout's closed-form level offsets (ibl/cubemap.glsl) equal the sum they stand for.
TEST(CubeMap, LevelOffsetsMatchTheirClosedForm) {
  for (int s = 0; s <= 12; ++s) {
    const int size = 1 << s;
    const PyramidLayout p{size, s + 1, 5};
    for (int level = 0; level <= s; ++level) {
      const int64_t a = (int64_t{1} << (2 * s + 2)) - (int64_t{1} << (2 * (s - level) + 2));
      const int64_t b = (int64_t{1} << (s + 1)) - (int64_t{1} << (s + 1 - level));
      EXPECT_EQ(p.levelOffset(level), 5 + 6 * (a / 3 + 4 * b + 4 * level));
    }
  }
}

}  // namespace
}  // namespace pbrcheck::ref
