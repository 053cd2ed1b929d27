#pragma once
// Optical depth of a straight path through a constituent whose density falls off exponentially
// with altitude, rho(z) = exp(-z / H), in metres of sea-level-equivalent path ("s" of Nielsen:
// multiply by the sea-level coefficient beta to get the optical depth).
#include <algorithm>
#include <cmath>

#include "core/common/fast_exp.h"
#include "core/common/float_lanes.h"

namespace skyrender {

// Flat Earth, altitude linear along the path from z0 to z1 over length s (the Musgrave /
// Preetham closed form):
//   s_eq = s * H (exp(-z0/H) - exp(-z1/H)) / (z1 - z0) = s * exp(-z0/H) * (1 - exp(-a)) / a,
//   a = (z1 - z0) / H.
// Exact and stable for every z1 - z0, including the horizontal path (a -> 0, limit s exp(-z0/H)). a is clamped to >= -60: a
// path that descends by more than 60 scale heights (72 km for 1.2 km aerosols) is not met on valid
// input, and the bound keeps s_eq (< 2e24 s) and the optical depths finite in float too, so that
// the float form below can share it.
inline double exponential_path_factor(double a) {
  a = std::max(-60.0, a);
  // Taylor series where 1 - e^-a would cancel (its truncation error a^4/120 < 1e-14 there); one
  // plain exp elsewhere (cheaper than expm1 per pixel, and exact enough once |a| >= 1e-3).
  if (std::abs(a) < 1e-3) return 1.0 - a * (0.5 - a * (1.0 / 6.0 - a / 24.0));
  return (1.0 - std::exp(-a)) / a;
}
inline double equivalent_path_linear_m(double s_m, double z0_m, double z1_m, double H_m) {
  return s_m * std::exp(-z0_m / H_m) * exponential_path_factor((z1_m - z0_m) / H_m);
}

// The same factor (1 - e^-a) / a on four or eight lanes in float (a model's batch path): the series to a^5
// for |a| < 0.1 (truncation < a^6/5040 = 2e-10), since float's 1 - e^-a would keep only
// 7 + log10|a| digits there; the quotient with fast_exp above (cancellation < 1e-6 relative).
// a is clamped to >= -60 as in the double form.
template <FloatVector V>
inline V exponential_path_factor(V a) {
  a = max(a, V(-60.0f));
  const V small = abs(a) < V(0.1f);
  const V series =
      V(1.0f) +
      a * (V(-0.5f) + a * (V(1.0f / 6.0f) + a * (V(-1.0f / 24.0f) + a * (V(1.0f / 120.0f) + a * V(-1.0f / 720.0f)))));
  if (all(small)) return series;
  return select(small, series, (V(1.0f) - fast_exp(-a)) / select(small, V(1.0f), a));
}

}  // namespace skyrender
