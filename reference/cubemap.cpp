#include "reference/cubemap.h"

#include <algorithm>

namespace pbrcheck::ref {

FaceTexel cubeBorderSource(int face, int i, int j, int n) {
  const Vec3<double> d = cubeFaceDirection(face, (i + 0.5) / n, (j + 0.5) / n);
  double s, t;
  const int f = cubeFaceCoordinates(d, s, t);
  const int si = std::clamp(static_cast<int>(std::floor(s * n)), 0, n - 1);
  const int sj = std::clamp(static_cast<int>(std::floor(t * n)), 0, n - 1);
  return {f, si, sj};
}

}  // namespace pbrcheck::ref
