#pragma once
// The angle gamma between a view and the sun on FloatV lanes, accurate to ~1e-7 rad everywhere.
// acos of a float cosine is not: near the sun and the anti-solar point, cos(gamma) = +-(1 - gamma'^2/2)
// rounds to +-1 for gamma' < 3.5e-4 rad, so acos loses up to sqrt(6e-8) = 2.4e-4 rad there, and a
// model whose distribution is steep in gamma or cancels (Hosek & Wilkie's p2 + p3 exp(p4 gamma),
// -18.7 + 18.3 in Z at a low sun) carries that error into its answer. Near both points the chord
// does not lose it: gamma = 2 asin(|v - s| / 2) (near the sun), pi - 2 asin(|v + s| / 2) (near the
// anti-solar point), the asin by its series to u^9 (u <= sin(12.9 deg) = 0.224 there: truncation
// below 2e-9 rad); elsewhere (|cos gamma| <= 0.9, where d acos / dx <= 2.3) fast_acos.
#include "core/common/fast_angles.h"
#include "core/common/float_lanes.h"
#include "core/common/math_constants.h"

namespace skyrender {

// View (x, y, z) and sun (sun_x, 0, sun_z), both unit vectors in the sun frame.
inline FloatV sun_angle_rad(FloatV x, FloatV y, FloatV z, float sun_x, float sun_z) {
  const FloatV one(1.0f);
  const FloatV cos_gamma = max(min(x * FloatV(sun_x) + z * FloatV(sun_z), one), FloatV(-1.0f));
  const FloatV anti = cos_gamma < FloatV(0.0f);
  const FloatV sign = select(anti, FloatV(-1.0f), one);
  const FloatV dx = x - sign * FloatV(sun_x), dz = z - sign * FloatV(sun_z);
  const FloatV u = FloatV(0.5f) * sqrt(dx * dx + y * y + dz * dz);
  const FloatV u2 = u * u;
  // asin(u) = u (1 + u^2/6 + 3 u^4/40 + 15 u^6/336 + 105 u^8/3456)
  const FloatV asin_u =
      u * (one + u2 * (FloatV(1.0f / 6.0f) + u2 * (FloatV(3.0f / 40.0f) + u2 * (FloatV(15.0f / 336.0f) + u2 * FloatV(105.0f / 3456.0f)))));
  const FloatV chord_angle = FloatV(2.0f) * asin_u;
  const FloatV near = abs(cos_gamma) > FloatV(0.9f);
  return select(near, select(anti, FloatV(static_cast<float>(kPi)) - chord_angle, chord_angle), fast_acos(cos_gamma));
}

}  // namespace skyrender
