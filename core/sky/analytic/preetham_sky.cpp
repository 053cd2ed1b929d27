#include "core/sky/analytic/preetham_sky.h"
#include "core/common/math_constants.h"

#include <algorithm>
#include <cmath>

namespace skyrender {

PreethamPerez preetham_perez_coefficients(double T) {
  PreethamPerez p;
  p.Y = {0.1787 * T - 1.4630, -0.3554 * T + 0.4275, -0.0227 * T + 5.3251, 0.1206 * T - 2.5771, -0.0670 * T + 0.3703};
  p.x = {-0.0193 * T - 0.2592, -0.0665 * T + 0.0008, -0.0004 * T + 0.2125, -0.0641 * T - 0.8989, -0.0033 * T + 0.0452};
  p.y = {-0.0167 * T - 0.2608, -0.0950 * T + 0.0092, -0.0079 * T + 0.2102, -0.0441 * T - 1.6537, -0.0109 * T + 0.0529};
  return p;
}

double perez_F(const PerezCoefficients& k, double cos_theta, double gamma_rad, double cos_gamma) {
  const double c = std::max(1e-4, cos_theta);
  return (1.0 + k.A * std::exp(k.B / c)) * (1.0 + k.C * std::exp(k.D * gamma_rad) + k.E * cos_gamma * cos_gamma);
}

double preetham_zenith_luminance_kcd_m2(double T, double theta_s) {
  const double chi = (4.0 / 9.0 - T / 120.0) * (kPi - 2.0 * theta_s);
  return (4.0453 * T - 4.9710) * std::tan(chi) - 0.2155 * T + 2.4192;
}

namespace {
// [T^2 T 1] M [t^3 t^2 t 1]^T
double zenith_chromaticity(const double (&M)[3][4], double T, double t) {
  const double tv[4] = {t * t * t, t * t, t, 1.0};
  const double Tv[3] = {T * T, T, 1.0};
  double sum = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) sum += Tv[i] * M[i][j] * tv[j];
  return sum;
}
}  // namespace

double preetham_zenith_x(double T, double theta_s) {
  static constexpr double M[3][4] = {{0.00166, -0.00375, 0.00209, 0.0},
                                     {-0.02903, 0.06377, -0.03202, 0.00394},
                                     {0.11693, -0.21196, 0.06052, 0.25886}};
  return zenith_chromaticity(M, T, theta_s);
}

double preetham_zenith_y(double T, double theta_s) {
  static constexpr double M[3][4] = {{0.00275, -0.00610, 0.00317, 0.0},
                                     {-0.04214, 0.08970, -0.04153, 0.00516},
                                     {0.15346, -0.26756, 0.06670, 0.26688}};
  return zenith_chromaticity(M, T, theta_s);
}

}  // namespace skyrender
