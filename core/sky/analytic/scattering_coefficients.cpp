#include "core/sky/analytic/scattering_coefficients.h"

#include <cmath>

#include "core/common/earth.h"

namespace skyrender {

double rayleigh_beta_from_refractive_index_per_m(double lambda_nm) {
  constexpr double n = 1.0003;
  constexpr double N_per_m3 = 2.545e25;
  constexpr double p_n = 0.035;
  const double lambda_m = lambda_nm * 1e-9;
  const double n2m1 = n * n - 1.0;
  const double pi3 = kPi * kPi * kPi;
  return 8.0 * pi3 * n2m1 * n2m1 * (6.0 + 3.0 * p_n) /
         (3.0 * N_per_m3 * std::pow(lambda_m, 4.0) * (6.0 - 7.0 * p_n));
}

double mie_k_factor(double lambda_nm) {
  // Piecewise-linear through (475, 0.670), (570, 0.679), (650, 0.685).
  if (lambda_nm <= 570.0) return 0.670 + (lambda_nm - 475.0) * (0.679 - 0.670) / (570.0 - 475.0);
  return 0.679 + (lambda_nm - 570.0) * (0.685 - 0.679) / (650.0 - 570.0);
}

double mie_beta_from_turbidity_per_m(double turbidity, double lambda_nm) {
  constexpr double v = 4.0;  // Junge exponent
  const double c_cm = (0.6544 * turbidity - 0.6510) * 1e-16;
  const double lambda_cm = lambda_nm * 1e-7;
  const double beta_per_cm =
      0.434 * c_cm * kPi * std::pow(2.0 * kPi / lambda_cm, v - 2.0) * mie_k_factor(lambda_nm);
  return beta_per_cm * 100.0;
}

}  // namespace skyrender
