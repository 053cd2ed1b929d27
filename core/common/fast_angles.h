#pragma once
// Polynomial acos and atan2 for the per-pixel texture lookup (sky_texture.h): std::acos and
// std::atan2 cost ~20 ns each, and a texel is 1.4 deg wide, so 1e-5 rad is plenty.
//   acos: Abramowitz & Stegun 4.4.46, |error| <= 2e-8 rad on [0, 1], acos(-x) = pi - acos(x).
//   atan on [0, 1]: odd minimax polynomial of degree 11, |error| <= 1e-5 rad; atan2 by octant.
#include <cmath>

#include "core/common/float_lanes.h"
#include "core/common/math_constants.h"

namespace skyrender {

inline double fast_acos(double x) {
  const double a = std::abs(x) > 1.0 ? 1.0 : std::abs(x);
  const double p =
      1.5707963050 +
      a * (-0.2145988016 +
           a * (0.0889789874 +
                a * (-0.0501743046 + a * (0.0308918810 + a * (-0.0170881256 + a * (0.0066700901 + a * -0.0012624911))))));
  const double r = std::sqrt(1.0 - a) * p;
  return x < 0.0 ? kPi - r : r;
}

// |atan2(y, x)| in [0, pi]; 0 for (0, 0).
inline double fast_abs_atan2(double y, double x) {
  const double ay = std::abs(y), ax = std::abs(x);
  const double hi = ay > ax ? ay : ax, lo = ay > ax ? ax : ay;
  if (hi == 0.0) return 0.0;
  const double r = lo / hi, r2 = r * r;
  double t = r * (0.99997726 + r2 * (-0.33262347 + r2 * (0.19354346 + r2 * (-0.11643287 + r2 * (0.05265332 + r2 * -0.01172120)))));
  if (ay > ax) t = 1.57079632679489661923 - t;
  if (x < 0.0) t = kPi - t;
  return t;
}

// The same two on four or eight lanes in float (the renderer's batch path): float's 6e-8 relative rounding
// adds ~1e-7 rad to the polynomials' own error, against texels 1.4 deg = 0.024 rad wide.
template <FloatVector V>
inline V fast_acos(V x) {
  const V a = min(abs(x), V(1.0f));
  const V p =
      V(1.5707963050f) +
      a * (V(-0.2145988016f) +
           a * (V(0.0889789874f) +
                a * (V(-0.0501743046f) +
                     a * (V(0.0308918810f) + a * (V(-0.0170881256f) + a * (V(0.0066700901f) + a * V(-0.0012624911f)))))));
  const V r = sqrt(V(1.0f) - a) * p;
  return select(x < V(0.0f), V(3.14159265f) - r, r);
}

template <FloatVector V>
inline V fast_abs_atan2(V y, V x) {
  const V ay = abs(y), ax = abs(x);
  const V y_larger = ay > ax;
  const V hi = select(y_larger, ay, ax), lo = select(y_larger, ax, ay);
  const V nonzero = hi > V(0.0f);
  const V r = lo / select(nonzero, hi, V(1.0f)), r2 = r * r;
  V t = r * (V(0.99997726f) +
                  r2 * (V(-0.33262347f) +
                        r2 * (V(0.19354346f) + r2 * (V(-0.11643287f) + r2 * (V(0.05265332f) + r2 * V(-0.01172120f))))));
  t = select(y_larger, V(1.57079633f) - t, t);
  t = select(x < V(0.0f), V(3.14159265f) - t, t);
  return select(nonzero, t, V(0.0f));
}

}  // namespace skyrender
