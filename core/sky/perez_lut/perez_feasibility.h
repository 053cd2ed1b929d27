#pragma once
// The feasible region of the Perez coefficients: where the Perez sky (perez.h) is finite and
// positive for every direction. The fit (core/bake/perez_fit.h) searches only there, the LUT
// reader refuses cells outside it, and the run-time blend of cells projects back into it.
// In the regular parameters (s, b, C, D, E) of perez.h (PerezGradation):
//   b = -B in [kMinB, 30], D <= 0 : exp(B / c) <= 1 as c -> 0 (the horizon) and exp(D gamma) <= 1
//                                   instead of diverging; b > 0 keeps A, B representable;
//   C, E >= -0.45                 : then 1 + C exp(D gamma) + E cos^2 gamma >= 0.1;
//   s >= -(1 - kMinGradation) b   : G(c) / G(c_zenith) >= kMinGradation for every c (a convex
//                                   cone; the fit rejects steps that leave it).
// The box on A..E is kPerezLowerBounds..kPerezUpperBounds (A is bounded through s).
#include <array>

#include "core/sky/perez_lut/perez.h"

namespace skyrender {

inline constexpr double kMinB = 1e-6;
inline constexpr double kMaxS = 1000.0;
inline constexpr std::array<double, 5> kPerezLowerBounds = {-1e300, -30.0, -0.45, -30.0, -0.45};
inline constexpr std::array<double, 5> kPerezUpperBounds = {1e300, -kMinB, 500.0, 0.0, 50.0};
inline constexpr double kMinGradation = 1e-6;

// True when k describes a finite positive sky: B, C, D, E in the box, and with (s, b) of k at
// c_zenith, s in [-(1 - kMinGradation) b, kMaxS].
bool perez_feasible(const PerezCoefficients& k, double c_zenith);
// The nearest such coefficients in (s, b, C, D, E) (a no-op for feasible k).
PerezCoefficients make_perez_feasible(const PerezCoefficients& k, double c_zenith);
// The same for the regular parameters.
PerezGradation make_gradation_feasible(PerezGradation g);

// (s, b, C, D, E) <-> (A, B, C, D, E) at the zenith's gradation cosine c_zenith, q made feasible.
std::array<double, 5> perez_to_regular(const PerezCoefficients& k, double c_zenith);
PerezCoefficients perez_from_regular(const std::array<double, 5>& q, double c_zenith);

// The box on the regular parameters q = (s, b, C, D, E).
inline constexpr std::array<double, 5> kRegularLowerBounds = {-30.0, kMinB, kPerezLowerBounds[2], kPerezLowerBounds[3], kPerezLowerBounds[4]};
inline constexpr std::array<double, 5> kRegularUpperBounds = {kMaxS, 30.0, kPerezUpperBounds[2], kPerezUpperBounds[3], kPerezUpperBounds[4]};

}  // namespace skyrender
