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

// fast_beer_lambert on four lanes, lane for lane the same bits (tested): both branches are
// computed and the lane's own is selected.
struct ExtinctionF4 {
  Float4 transmittance;
  Float4 scattered;
};

inline ExtinctionF4 fast_beer_lambert(Float4 tau) {
  const Float4 positive = tau > Float4(0.0f);  // false for NaN: no depth
  const Float4 small = tau < Float4(1e-2f);
  Float4 transmittance, scattered;
  if (!any(small)) {  // the usual case of a long path: only the exponential
    transmittance = fast_exp(-tau);
    scattered = Float4(1.0f) - transmittance;
  } else {
    const Float4 c = tau * (Float4(1.0f) - tau * (Float4(0.5f) - tau * (Float4(1.0f / 6.0f) - tau * Float4(1.0f / 24.0f))));
    const Float4 t = all(small) ? Float4(0.0f) : fast_exp(-tau);
    transmittance = select(small, Float4(1.0f) - c, t);
    scattered = select(small, c, Float4(1.0f) - t);
  }
  return {select(positive, transmittance, Float4(1.0f)), select(positive, scattered, Float4(0.0f))};
}

}  // namespace skyrender
