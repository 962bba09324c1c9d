// Deterministic quadrature for the reference's mathematical tests (Boost.Math's Gauss rules).
#pragma once

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

namespace pbrcheck::test {

// Adaptive Gauss-Kronrod (61 points) of f over [a, b] to relative tolerance `tol`.
template <class F>
double integrate(F f, double a, double b, double tol = 1e-12) {
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, a, b, 20, tol);
}

// Composite 16-point Gauss-Legendre over [a, b] with `panels` equal panels.
template <class F>
double compositeGauss(F f, double a, double b, int panels) {
  double sum = 0.0;
  const double h = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double lo = a + p * h;
    sum += boost::math::quadrature::gauss<double, 16>::integrate(f, lo, lo + h);
  }
  return sum;
}

}  // namespace pbrcheck::test
