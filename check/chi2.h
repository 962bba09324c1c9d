// Pearson's chi-square goodness-of-fit test of a direction sampler against the density it claims,
// after pbrt-v4 (src/pbrt/bsdfs_test.cpp, Chi2Test) and Mitsuba 3 (src/python/python/chi2.py,
// ChiSquareTest): the sphere is cut into (theta, phi) cells, each cell's expected count is the pdf
// integrated over it times the number of samples, and the observed counts are compared with it.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pbrcheck::check {

struct Chi2Options {
  // Cells over the whole sphere, theta in [0, pi] from +z, phi in [0, 2 pi) from +x: pbrt-v4's
  // resolution. An even theta_bins puts the equator on a cell edge, so a hemispherical pdf has no
  // cell that straddles its discontinuity.
  int theta_bins = 80, phi_bins = 160;
  // Cells with a smaller expected count are pooled together (pbrt-v4's MINFREQ, Mitsuba's 5):
  // below it the chi-square distribution no longer approximates the statistic.
  double min_expected = 5.0;
  // The per-test level, already corrected for the number of tests (sidakSignificance).
  double significance = 0.01;
};

struct Chi2Result {
  double statistic = 0;        // Pearson's chi^2 over the cells after pooling
  int degrees_of_freedom = 0;  // cells - 1: the pdf has no fitted parameters
  double p_value = 1;          // upper tail: boost::math::gamma_q(dof / 2, statistic / 2)
  int cells = 0;               // cells of the statistic after pooling (the pooled one included)
  int pooled_cells = 0;        // table cells merged into the pooled cell
  // Samples in cells where the pdf integrates to ~0 (an expected count below 1e-9) and is 0 at the
  // sample itself: Mitsuba rejects on any such sample, since under the null hypothesis none
  // occurs. (Where the pdf is positive at the sample, the cell holds a sliver of its support that
  // the quadrature missed; pbrt-v4 tolerates such samples up to 1e-5 of the total instead.)
  int64_t samples_in_zero_pdf_cells = 0;
  int64_t non_finite_directions = 0;  // directions with a NaN or infinite component, or of length 0
  double pdf_integral = 0;  // the integral of the pdf over the sphere, by the cells' quadrature
  bool pass = false;
  std::string message;  // why it failed, in one line; a summary when it passed
};

// Bins `directions` (normalised here; a non-finite or zero one is a failure) and tests them
// against `pdf`, a solid-angle density over the unit sphere that may be 0 on parts of it. `pdf` is
// called concurrently from several threads. The test fails when
//   - a direction is not finite, or pdf returns a negative or non-finite value;
//   - the pdf's integral over the sphere is off 1 by more than 1e-3 (Mitsuba checks its sum);
//   - a sample lies in a cell where the pdf integrates to ~0;
//   - fewer than 2 cells remain after pooling, or the p-value is below options.significance.
// Expected counts: the integral of pdf(theta, phi) sin(theta) over each cell by nested adaptive
// Gauss-Kronrod (7-15) quadrature, which resolves peaked lobes at the pole (GGX with small alpha).
// Cells are pooled as pbrt-v4's Chi2Test does: sorted by expected count, those below min_expected
// are merged into one cell, and if that stays below min_expected the smallest regular cell joins
// it (Mitsuba's chi2 cuts the same sorted run into several pooled cells). The result does not
// depend on the number of threads. Options out of range throw std::invalid_argument.
Chi2Result chi2Test(const std::vector<glm::dvec3>& directions,
                    const std::function<double(const glm::dvec3&)>& pdf,
                    const Chi2Options& options = {});

// Sidak correction: the per-test significance that keeps the family-wise false rejection rate at
// `alpha` over `tests` independent tests, 1 - (1 - alpha)^(1 / tests) (pbrt-v4, Mitsuba).
double sidakSignificance(double alpha, int tests);

}  // namespace pbrcheck::check
