#pragma once
// Transparency of a segment after Musgrave (1993), as the thesis uses it (its eq. 3.2-3.4, done
// right):
//   s = exp(-tau),   tau = eps0 * d * <rho>,
//   <rho> = (1 / (z2 - z1)) int_z1^z2 exp(-z / H) dz = H (exp(-z1/H) - exp(-z2/H)) / (z2 - z1),
// with eps0 the extinction coefficient at the ground (m^-1), d the segment length (m), z1 and z2
// the altitudes of its ends (m) and H the scale height (m). The thesis's eq. 3.3 drops eps0, d
// and H and switches to exp(-z1) for |z2 - z1| < 1 km; the form below is exact for every
// z2 - z1, including 0 and 1e-12 m, and needs no switch.
#include <cmath>

#include "core/common/fast_exp.h"

namespace skyrender {

// (1 - exp(-u)) / u, the mean of exp(-t) over t in [0, u] (u may be negative); 1 at u = 0.
// -expm1(-u) / u loses no digits as u -> 0, unlike (1 - exp(-u)) / u.
inline double mean_of_exp_over(double u) {
  if (u == 0.0) return 1.0;
  return -std::expm1(-u) / u;
}

// The same in float, for the per-pixel segment, without expm1 (2-3 times the cost of exp): for
// |u| < 0.1 the series 1 - u/2 + u^2/6 - u^3/24 + u^4/120 (truncation < u^5/720 = 1.4e-8), above
// it (1 - e^-u) / u, whose cancellation costs < 1e-7 / 0.095 = 1e-6 relative, with fast_exp
// (core/common/fast_exp.h: <= 1e-5 relative, a third of std::exp's cost). Float is what the
// transmittance is stored in.
inline float mean_of_exp_over_f(float u) {
  if (std::abs(u) < 0.1f) return 1.0f + u * (-0.5f + u * (1.0f / 6.0f + u * (-1.0f / 24.0f + u * (1.0f / 120.0f))));
  return (1.0f - fast_exp(-u)) / u;
}

// The same on four or eight lanes, lane for lane the same operations (both branches, then a select).
template <FloatVector V>
inline V mean_of_exp_over_f(V u) {
  const V series =
      V(1.0f) + u * (V(-0.5f) + u * (V(1.0f / 6.0f) + u * (V(-1.0f / 24.0f) + u * V(1.0f / 120.0f))));
  const V small = abs(u) < V(0.1f);
  if (all(small)) return series;  // the common case of a near object: no exp, no division
  const V direct = (V(1.0f) - fast_exp(-u)) / select(small, V(1.0f), u);
  return select(small, series, direct);
}

// <rho> = exp(-z1/H) * (1 - exp(-(z2 - z1)/H)) / ((z2 - z1)/H), dimensionless.
inline double mean_exponential_density(double z1_m, double z2_m, double scale_height_m) {
  return std::exp(-z1_m / scale_height_m) * mean_of_exp_over((z2_m - z1_m) / scale_height_m);
}

// tau = eps0 d <rho> (dimensionless).
inline double musgrave_optical_depth(double eps0_per_m, double length_m, double z1_m, double z2_m,
                                     double scale_height_m) {
  return eps0_per_m * length_m * mean_exponential_density(z1_m, z2_m, scale_height_m);
}

}  // namespace skyrender
