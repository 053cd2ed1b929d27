#include "core/sky/perez_lut/perez_feasibility.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace skyrender {

PerezGradation make_gradation_feasible(PerezGradation g) {
  g.b = std::clamp(g.b, kMinB, 30.0);
  g.s = std::clamp(g.s, -(1.0 - kMinGradation) * g.b, kMaxS);
  return g;
}

bool perez_feasible(const PerezCoefficients& k, double c_zenith) {
  const auto p = k.as_array();
  for (int i = 1; i < 5; ++i)
    if (!(p[i] >= kPerezLowerBounds[i] && p[i] <= kPerezUpperBounds[i])) return false;
  if (!std::isfinite(k.A)) return false;
  const PerezGradation g = to_gradation(k.A, k.B, c_zenith);
  // A little slack for the rounding of the A, B <-> s, b conversion.
  return std::isfinite(g.s) && g.s >= -(1.0 - 0.5 * kMinGradation) * g.b && g.s <= kMaxS * (1.0 + 1e-9);
}

PerezCoefficients make_perez_feasible(const PerezCoefficients& k, double c_zenith) {
  return perez_from_regular(perez_to_regular(k, c_zenith), c_zenith);
}

std::array<double, 5> perez_to_regular(const PerezCoefficients& k, double c_zenith) {
  PerezGradation g = to_gradation(k.A, k.B, c_zenith);
  if (!std::isfinite(g.s)) g.s = kMaxS;  // g0 <= 0: not a sky; start from the nearest one
  g = make_gradation_feasible(g);
  std::array<double, 5> q = {g.s, g.b, k.C, k.D, k.E};
  for (int i = 2; i < 5; ++i) q[i] = std::clamp(q[i], kRegularLowerBounds[i], kRegularUpperBounds[i]);
  return q;
}

PerezCoefficients perez_from_regular(const std::array<double, 5>& q, double c_zenith) {
  PerezCoefficients k{0.0, 0.0, q[2], q[3], q[4]};
  to_perez_ab({q[0], q[1]}, c_zenith, k.A, k.B);
  return k;
}

}  // namespace skyrender
