#pragma once
// The Perez et al. (1993) all-weather sky function, as used by Preetham et al. (1999) and the
// thesis (eqs. 2.18, 2.22, 2.23):
//
//   F(theta, gamma) = (1 + A exp(B / cos theta)) (1 + C exp(D gamma) + E cos^2 gamma)
//   V(theta, gamma) = V_zenith F(theta, gamma) / F(0, theta_s)
//
// theta is the view zenith angle, gamma the angle between the view and the sun, V one of Y
// (luminance, cd m^-2), x or y (chromaticity).
//
// Where the thesis is silent: `B / cos theta` diverges at the horizontal, and an observer at
// altitude sees sky below the horizontal (the geometric horizon dips 5.6 deg at 30 km). This
// project replaces cos theta in the gradation term by a "gradation cosine" c that is 1 at the
// zenith and 0 at the observer's geometric horizon (see HorizonMapping), and bounds the
// coefficients (perez_feasibility.h) so that F > 0 and finite for every c in [0, 1] and every gamma.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "core/common/earth.h"

namespace skyrender {

// The five Perez coefficients of one channel.
struct PerezCoefficients {
  double A = 0.0, B = 0.0, C = 0.0, D = 0.0, E = 0.0;
  std::array<double, 5> as_array() const { return {A, B, C, D, E}; }
  static PerezCoefficients from_array(const double* p) { return {p[0], p[1], p[2], p[3], p[4]}; }
  bool operator==(const PerezCoefficients&) const = default;
};

// How a view direction's true zenith angle theta becomes the gradation cosine c of the Perez
// function, for an observer whose geometric horizon dips by `dip` below the horizontal.
enum class HorizonMapping : std::uint32_t {
  // c = cos theta', theta' = theta * 90 / (90 + dip): the geometric horizon is put at 90 deg.
  kRemappedZenith = 0,
  // c = cos theta + sin(dip): the cosine is offset so that it is 0 at the geometric horizon.
  kCosineOffset = 1,
};
inline std::string_view to_string(HorizonMapping m) {
  return m == HorizonMapping::kRemappedZenith ? "remapped-zenith" : "cosine-offset";
}

// The smallest gradation cosine used: at c = 0 exactly, B / c is -inf for B < 0 (exp -> 0, fine)
// but 0/0 for B = 0. Clamping to 1e-6 changes F by less than exp(-1e6 |B|) wherever B != 0.
inline constexpr double kMinGradationCosine = 1e-6;

// Dip of the geometric horizon below the horizontal (rad) for an observer at altitude h:
//   dip = acos(R_g / (R_g + h))   (0 at the ground, 0.0979 rad = 5.6 deg at 30 km).
inline double horizon_dip_rad(double altitude_m) {
  const double q = earth::kGroundRadius_m / (earth::kGroundRadius_m + std::max(0.0, altitude_m));
  return std::acos(std::min(1.0, q));
}

// theta' = theta * (pi/2) / (pi/2 + dip): the zenith angle rescaled so that the geometric
// horizon (theta = pi/2 + dip) maps to pi/2. Not clamped.
inline double remapped_zenith_rad(double zenith_rad, double dip_rad) {
  return zenith_rad * (0.5 * kPi) / (0.5 * kPi + dip_rad);
}
inline double true_zenith_rad(double remapped_zenith, double dip_rad) {
  return remapped_zenith * (0.5 * kPi + dip_rad) / (0.5 * kPi);
}

// The gradation cosine c in [kMinGradationCosine, 1] (1 + sin dip at the zenith for
// kCosineOffset) of a view at true zenith angle theta; views below the geometric horizon get
// the horizon's value (the Perez sky is not defined there; see thesis_model.h).
inline double gradation_cosine(HorizonMapping mapping, double zenith_rad, double dip_rad) {
  double c = 0.0;
  if (mapping == HorizonMapping::kRemappedZenith) {
    c = std::cos(std::min(0.5 * kPi, remapped_zenith_rad(zenith_rad, dip_rad)));
  } else {
    c = std::cos(zenith_rad) + std::sin(dip_rad);
  }
  return std::max(kMinGradationCosine, c);
}

// The gradation term 1 + A exp(B / c).
template <typename T>
T perez_gradation(const T* p, double c) {
  using std::exp;
  return T(1.0) + p[0] * exp(p[1] / c);
}
// F(c, gamma), dimensionless: the thesis's formula, as written (for reference and tests; the
// fit and the model use the normalised form below).
template <typename T>
T perez_F(const T* p, double c, double gamma_rad, double cos_gamma) {
  using std::exp;
  return perez_gradation(p, c) * (T(1.0) + p[2] * exp(p[3] * gamma_rad) + p[4] * (cos_gamma * cos_gamma));
}

// The normalised gradation term G(c) / G(c_zenith) in a form that stays regular where the fit
// needs it. Skies of a thin atmosphere (the high layers) brighten toward the horizon like
// 1 / cos theta, which 1 + A exp(B / c) reaches only in the limit A -> -1, B -> 0- (there
// G(c) ~ eps - B / c); the fit crawls there and the bilinear blend of two such (A, B) can leave
// the positive sky. With b = -B >= 0, g0 = G(c_zenith) = 1 + A exp(-b / c_zenith) and
// s = b (1 / g0 - 1):
//   G(c) / G(c_zenith) = 1 + s h(b, u),   h(b, u) = (1 - exp(-b u)) / b,   u = 1/c - 1/c_zenith,
// which tends to 1 + s u as b -> 0, is positive for every u >= 0 exactly when s > -b (a convex
// cone, so blends stay inside it), and is the same function as the thesis's (exact algebra).
struct PerezGradation {
  double s = 0.0;  // strength: > 0 brightens toward the horizon
  double b = 0.0;  // -B >= 0
};

// h(b, u) = (1 - exp(-b u)) / b, = u at b = 0; -expm1 keeps the digits for small b u.
inline double gradation_h(double b, double u) {
  const double x = b * u;
  if (x < 1e-8) return u * (1.0 - 0.5 * x);
  return -std::expm1(-x) / b;
}

inline PerezGradation to_gradation(double A, double B, double c_zenith) {
  const double b = std::max(0.0, -B);
  const double g0 = 1.0 + A * std::exp(-b / c_zenith);
  return {b * (1.0 / g0 - 1.0), b};
}
// Back to the thesis's A, B (b > 0): A = -s exp(b / c_zenith) / (b + s).
inline void to_perez_ab(const PerezGradation& g, double c_zenith, double& A, double& B) {
  B = -g.b;
  A = g.s == 0.0 ? 0.0 : -g.s * std::exp(g.b / c_zenith) / (g.b + g.s);
}

// 1 + C exp(D gamma) + E cos^2 gamma for already computed gamma and cos gamma.
inline double perez_indicatrix(const PerezCoefficients& k, double gamma_rad, double cos_gamma) {
  return 1.0 + k.C * std::exp(k.D * gamma_rad) + k.E * cos_gamma * cos_gamma;
}

// V = V_zenith F(c, gamma) / F(c_zenith, theta_s) = V_zenith (1 + s h(b, u)) I(gamma) / I(theta_s),
// in the units of V_zenith.
inline double perez_value(const PerezCoefficients& k, double zenith_value, double c, double gamma_rad,
                          double c_zenith, double sun_zenith_rad) {
  const PerezGradation g = to_gradation(k.A, k.B, c_zenith);
  const double u = std::max(0.0, 1.0 / c - 1.0 / c_zenith);
  return zenith_value * (1.0 + g.s * gradation_h(g.b, u)) * perez_indicatrix(k, gamma_rad, std::cos(gamma_rad)) /
         perez_indicatrix(k, sun_zenith_rad, std::cos(sun_zenith_rad));
}

}  // namespace skyrender
