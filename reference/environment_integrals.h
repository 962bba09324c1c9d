// Ground truth for the accuracy measurements of image-based lighting: integrals of an
// equirectangular environment taken over its pixels, each pixel's radiance constant over its
// exact solid angle (the environment *is* that piecewise-constant function), in double.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <vector>

#include "reference/brdf_model.h"
#include "reference/dfg.h"

namespace pbrcheck::ref {

struct EquirectPixels {
  int width = 0, height = 0;
  std::vector<glm::dvec3> direction;  // pixel centre, unit
  std::vector<double> solid_angle;    // (2 pi / width) (cos theta_top - cos theta_bottom)
  std::vector<glm::dvec3> radiance;
};

// `rgb` holds width * height * 3 floats, row 0 at the top (u = 0.5 + atan(x, -z) / 2 pi,
// v = acos(y) / pi).
EquirectPixels equirectPixels(int width, int height, const std::vector<float>& rgb);

// E(n) / pi = (1 / pi) int L(w) max(0, n . w) dw.
glm::dvec3 irradianceOverPiTruth(const EquirectPixels& env, const glm::dvec3& n);

// The prefiltered radiance the split sum defines (Karis 2013), with N = V = R:
// int L(l) NoL D(h) dl / int NoL D(h) dl (the limit of sum L NoL / sum NoL over GGX samples).
glm::dvec3 prefilteredTruth(const EquirectPixels& env, const glm::dvec3& N, double roughness,
                            const BrdfModel& model);

// The full specular integral int L(l) f_s(l, v) NoL dl of a white metal (F = 1) with the IBL
// geometry term, which the split sum approximates by prefiltered(R) (A + B).
glm::dvec3 specularTruth(const EquirectPixels& env, const glm::dvec3& N, const glm::dvec3& V,
                         double roughness, DfgGeometry geometry, const BrdfModel& model);

// The converged DFG (A, B) by deterministic quadrature over the half vector (the GGX inverse
// CDF in u = 1 - w^2 and the exact range of phi where l is above the horizon; composite
// 16-point Gauss-Legendre with `panels` panels per axis): 8 and 16 panels agree to 2e-5.
glm::dvec2 dfgQuadrature(double NoV, double roughness, DfgGeometry geometry, const BrdfModel& model,
                         int panels = 8);

// Karis 2014's analytic fit of the DFG for mobile ("Physically Based Shading on Mobile"):
// a loose (~1e-2) cross-check.
glm::dvec2 dfgKarisMobileFit(double NoV, double roughness);

}  // namespace pbrcheck::ref
