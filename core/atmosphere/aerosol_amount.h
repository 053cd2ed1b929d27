#pragma once
// The aerosol amount, in the two ways users give it (docs/atmosphere.md):
//   * turbidity T (the thesis's eq. 2.8): T = (tau_R + tau_a) / tau_R at 550 nm, the vertical
//     optical depth of the hazy atmosphere over that of the molecules alone;
//   * the aerosol optical depth at 550 nm, tau_a(550), what a sun photometer (AERONET) reports.
// They convert through the vertical molecular optical depth tau_R(550) of the same atmosphere:
//   tau_a(550) = (T - 1) tau_R(550),   T = 1 + tau_a(550) / tau_R(550).
// For the reference atmosphere tau_R(550) = 1.24062e-6 * 0.55^-4 * 8000 m = 0.10846, so T = 3 is
// tau_a(550) = 0.2169 and tau_a(550) = 0.07 is T = 1.645.
#include "core/atmosphere/atmosphere_parameters.h"

namespace skyrender {

// tau_R(550): beta_R(550 nm) times the vertical molecular column, H_R for the exponential profile
// (the spec's definition, which counts the column to infinity), the column from the ground to the
// top of the atmosphere for the US 1976 profile.
double molecular_optical_depth_550(const AtmosphereParameters& p);

// tau_a(550) = (T - 1) tau_R(550) of p's turbidity.
double aerosol_optical_depth_550(const AtmosphereParameters& p);

// T = 1 + tau_a(550) / tau_R(550): the turbidity of p's molecules holding that aerosol depth.
double turbidity_for_aerosol_optical_depth_550(const AtmosphereParameters& p, double aerosol_optical_depth_550);

}  // namespace skyrender
