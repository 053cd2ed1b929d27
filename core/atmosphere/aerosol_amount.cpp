#include "core/atmosphere/aerosol_amount.h"

#include <array>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/atmosphere/molecular_density.h"

namespace skyrender {
namespace {

// The vertical molecular column (m) from the ground to the top: composite 8-point Gauss-Legendre
// over intervals no longer than 100 m that end at the profile's kinks (the US 1976 layer
// boundaries), so each holds a smooth piece of the profile (relative error below 1e-12).
double vertical_molecular_column_m(const AtmosphereParameters& p) {
  constexpr std::array<double, 8> x = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                       0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  constexpr std::array<double, 8> w = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                       0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const MolecularDensity density(p.molecular_profile, p.rayleigh_scale_height_m);
  const double top_m = p.top_radius_m - p.ground_radius_m, max_step_m = 100.0;
  std::vector<double> ends;
  for (double k : density.kinks_m())
    if (k > 0.0 && k < top_m) ends.push_back(k);
  ends.push_back(top_m);
  std::sort(ends.begin(), ends.end());
  double column_m = 0.0, start = 0.0;
  for (double end : ends) {
    const int n = std::max(1, static_cast<int>(std::ceil((end - start) / max_step_m)));
    for (int j = 0; j < n; ++j) {
      const double a = start + (end - start) * j / n, b = start + (end - start) * (j + 1) / n;
      const double h = 0.5 * (b - a), m = 0.5 * (a + b);
      for (std::size_t i = 0; i < x.size(); ++i) column_m += h * w[i] * density(m + h * x[i]);
    }
    start = end;
  }
  return column_m;
}

double rayleigh_beta_550_per_m(const AtmosphereParameters& p) { return p.rayleigh_beta_1um_per_m * std::pow(0.55, -4.0); }

double molecular_column_m(const AtmosphereParameters& p) {
  return p.molecular_profile == MolecularProfile::kExponential ? p.rayleigh_scale_height_m : vertical_molecular_column_m(p);
}

}  // namespace

double molecular_optical_depth_550(const AtmosphereParameters& p) { return rayleigh_beta_550_per_m(p) * molecular_column_m(p); }

// Multiplied in the order of the spec's formula, ((T - 1) beta_R(550)) H_R.
double aerosol_optical_depth_550(const AtmosphereParameters& p) {
  return (p.turbidity - 1.0) * rayleigh_beta_550_per_m(p) * molecular_column_m(p);
}

double turbidity_for_aerosol_optical_depth_550(const AtmosphereParameters& p, double aerosol_optical_depth_550) {
  return 1.0 + aerosol_optical_depth_550 / molecular_optical_depth_550(p);
}

}  // namespace skyrender
