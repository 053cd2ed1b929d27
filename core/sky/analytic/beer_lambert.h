#pragma once
// Beer-Lambert extinction of an optical depth tau, with its complement, at the cost of one exp:
//   Fex = exp(-tau),  1 - Fex = -expm1(-tau) for small tau (where 1 - exp(-tau) would cancel:
//   a 1 mm path has tau ~ 1e-8), else 1 - Fex.
#include <cmath>

#include "core/common/fast_exp.h"

namespace skyrender {

struct Extinction {
  double transmittance;  // exp(-tau)
  double scattered;      // 1 - exp(-tau)
};

inline Extinction beer_lambert(double tau) {
  if (tau < 1e-2) {
    const double c = -std::expm1(-tau);
    return {1.0 - c, c};
  }
  const double t = std::exp(-tau);
  return {t, 1.0 - t};
}

// The same in float for the per-pixel path of the analytic models: fast_exp (core/common/fast_exp.h,
// relative error <= 3e-7 for tau <= 1, <= 1e-5 up to 87, 0 beyond) instead of a double std::exp
// per channel. Below tau = 1e-2 the scattered part is its series tau (1 - tau/2 + tau^2/6 -
// tau^3/24) (truncation < tau^5/120, relative 1e-10): 1 - exp(-tau) in float would keep only
// -log10(tau) + 7 digits of a short segment's in-scatter. A NaN or negative depth is no depth.
struct ExtinctionF {
  float transmittance;
  float scattered;
};

inline ExtinctionF fast_beer_lambert(float tau) {
  if (!(tau > 0.0f)) return {1.0f, 0.0f};
  if (tau < 1e-2f) {
    const float c = tau * (1.0f - tau * (0.5f - tau * (1.0f / 6.0f - tau * (1.0f / 24.0f))));
    return {1.0f - c, c};
  }
  const float t = fast_exp(-tau);
  return {t, 1.0f - t};
}

// fast_beer_lambert on four or eight lanes, lane for lane the same bits (tested): both branches are
// computed and the lane's own is selected.
template <FloatVector V>
struct ExtinctionLanes {
  V transmittance;
  V scattered;
};
using ExtinctionF4 = ExtinctionLanes<Float4>;

template <FloatVector V>
inline ExtinctionLanes<V> fast_beer_lambert(V tau) {
  const V positive = tau > V(0.0f);  // false for NaN: no depth
  const V small = tau < V(1e-2f);
  V transmittance, scattered;
  if (!any(small)) {  // the usual case of a long path: only the exponential
    transmittance = fast_exp(-tau);
    scattered = V(1.0f) - transmittance;
  } else {
    const V c = tau * (V(1.0f) - tau * (V(0.5f) - tau * (V(1.0f / 6.0f) - tau * V(1.0f / 24.0f))));
    const V t = all(small) ? V(0.0f) : fast_exp(-tau);
    transmittance = select(small, V(1.0f) - c, t);
    scattered = select(small, c, V(1.0f) - t);
  }
  return {select(positive, transmittance, V(1.0f)), select(positive, scattered, V(0.0f))};
}

}  // namespace skyrender
