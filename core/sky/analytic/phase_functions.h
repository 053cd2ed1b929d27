#pragma once
// Phase functions (sr^-1), each normalised so that its integral over the sphere is 1. cos_theta is
// the cosine of the scattering angle: the angle between the view direction and the direction to
// the sun (1 when looking at the sun: forward scattering).
#include <algorithm>
#include <cmath>

#include "core/common/earth.h"
#include "core/common/float_lanes.h"

namespace skyrender {

// Rayleigh: p_R = 3 / (16 pi) (1 + cos^2 theta).
inline double rayleigh_phase_per_sr(double cos_theta) {
  return 3.0 / (16.0 * kPi) * (1.0 + cos_theta * cos_theta);
}

// Henyey-Greenstein: p_HG = (1 - g^2) / (4 pi (1 + g^2 - 2 g cos theta)^1.5).
// The numerator is (1 - g^2), the one that makes the integral over the sphere 1 for every g; the
// (1 - g)^2 found in some Hoffman-Preetham ports is not normalised (it scales Mie in-scatter by
// (1 - g)/(1 + g), 1/9 at g = 0.8). The base is >= (1 - |g|)^2 > 0 for |g| < 1, so no NaN.
inline double henyey_greenstein_phase_per_sr(double cos_theta, double g) {
  const double base = std::max(1e-12, 1.0 + g * g - 2.0 * g * cos_theta);
  return (1.0 - g * g) / (4.0 * kPi * base * std::sqrt(base));
}

// The same two on four or eight lanes in float, for the models' batch paths.
template <FloatVector V>
inline V rayleigh_phase_per_sr(V cos_theta) {
  return V(static_cast<float>(3.0 / (16.0 * kPi))) * (V(1.0f) + cos_theta * cos_theta);
}
template <FloatVector V>
inline V henyey_greenstein_phase_per_sr(V cos_theta, float g) {
  const V base = max(V(1e-12f), V(1.0f + g * g) - V(2.0f * g) * cos_theta);
  return V(static_cast<float>((1.0 - static_cast<double>(g) * g) / (4.0 * kPi))) / (base * sqrt(base));
}

}  // namespace skyrender
