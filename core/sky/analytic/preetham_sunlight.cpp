#include "core/sky/analytic/preetham_sunlight.h"

#include <algorithm>
#include <cmath>

#include "core/common/earth.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {

double kasten_air_mass(double sun_zenith_rad) {
  const double theta_rad = std::clamp(sun_zenith_rad, 0.0, 0.5 * kPi);
  const double theta_deg = theta_rad * 180.0 / kPi;
  return 1.0 / (std::cos(theta_rad) + 0.15 * std::pow(93.885 - theta_deg, -1.253));
}

SunVerticalDepths preetham_sun_vertical_depths(double turbidity, double lambda_nm) {
  constexpr double kAlpha = 1.3;
  constexpr double kOzoneColumn_cm = 0.35;
  constexpr double kLoschmidt_per_cm3 = 2.687e19;
  const double lambda_um = lambda_nm * 1e-3;
  const double beta = 0.04608 * turbidity - 0.04586;
  const double sigma_cm2 = sample_at(ozone_cross_section_m2(), lambda_nm) * 1e4;
  SunVerticalDepths d;
  d.rayleigh = 0.008735 * std::pow(lambda_um, -4.08);
  d.aerosol = std::max(0.0, beta) * std::pow(lambda_um, -kAlpha);
  d.ozone = sigma_cm2 * kLoschmidt_per_cm3 * kOzoneColumn_cm;
  return d;
}

double preetham_sun_transmittance(double turbidity, double sun_zenith_rad, double lambda_nm) {
  if (!(sun_zenith_rad <= 0.5 * kPi)) return 0.0;
  const SunVerticalDepths d = preetham_sun_vertical_depths(turbidity, lambda_nm);
  return std::exp(-kasten_air_mass(sun_zenith_rad) * (d.rayleigh + d.aerosol + d.ozone));
}

}  // namespace skyrender
