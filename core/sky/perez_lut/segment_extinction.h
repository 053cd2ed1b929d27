#pragma once
// The extinction coefficients at the ground (eps0, m^-1) and scale heights (m) that the thesis
// model's segment transparency (musgrave_transparency.h) uses per RGB channel.
//
// The thesis uses one constituent with one eps0. The reference atmosphere has two that extinguish
// in the troposphere with very different scale heights, so this model uses both (ozone, 10-40 km,
// is left out: it is a tent, not an exponential, and adds < 0.03 to a vertical optical depth):
//   Rayleigh: eps0 = beta_1um (lambda / 1 um)^-4,                      H = 8 km;
//   aerosol:  eps0 = (T - 1) tau_R(550) (lambda / 550 nm)^-alpha / H_a, H_a = 1.2 km,
//             tau_R(550) = beta_1um 0.55^-4 H_R (docs/spec/reference-atmosphere.md), extinction
//             (scattering + absorption).
// The channel wavelengths are the dominant wavelengths of the sRGB primaries: 612, 549, 465 nm.
#include <array>
#include <cmath>

#include "core/atmosphere/atmosphere_parameters.h"

namespace skyrender {

inline constexpr std::array<double, 3> kChannelWavelengths_nm = {612.0, 549.0, 465.0};

struct ExponentialConstituent {
  std::array<double, 3> eps0_per_m{};  // R, G, B
  double scale_height_m = 8000.0;
};

inline ExponentialConstituent rayleigh_extinction(const AtmosphereParameters& a) {
  ExponentialConstituent c;
  c.scale_height_m = a.rayleigh_scale_height_m;
  for (int i = 0; i < 3; ++i) c.eps0_per_m[i] = a.rayleigh_beta_1um_per_m * std::pow(kChannelWavelengths_nm[i] / 1000.0, -4.0);
  return c;
}

inline ExponentialConstituent aerosol_extinction(const AtmosphereParameters& a, double turbidity) {
  ExponentialConstituent c;
  c.scale_height_m = a.aerosol_scale_height_m;
  const double tau_r_550 = a.rayleigh_beta_1um_per_m * std::pow(0.55, -4.0) * a.rayleigh_scale_height_m;
  const double tau_a_550 = std::max(0.0, turbidity - 1.0) * tau_r_550;
  for (int i = 0; i < 3; ++i)
    c.eps0_per_m[i] = tau_a_550 * std::pow(kChannelWavelengths_nm[i] / 550.0, -a.angstrom_alpha) / a.aerosol_scale_height_m;
  return c;
}

}  // namespace skyrender
