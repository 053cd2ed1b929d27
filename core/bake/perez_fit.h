#pragma once
// Least-squares fit of the Perez function (perez.h) to one channel of a simulated sky map, with
// Ceres' Levenberg-Marquardt (the thesis used MATLAB's).
//
// The zenith value V_zenith is not fitted: it is the simulated zenith value, stored in the LUT,
// so the fitted sky is exact at the zenith. The fit works in the regular parameters
// (s, b, C, D, E) of perez.h (PerezGradation) and returns A..E. It keeps them where the sky is
// It keeps them in the feasible region of perez_feasibility.h.
#include <span>
#include <string>
#include <vector>

#include "core/sky/perez_lut/perez_feasibility.h"

namespace skyrender {

// One simulated direction of a sky map.
struct PerezSample {
  double gradation_cosine = 1.0;  // c of the view (perez.h)
  double gamma_rad = 0.0;         // angle between the view and the sun
  double value = 0.0;             // the simulated Y (cd m^-2), x or y
};

enum class PerezResidual {
  kRelative,  // (V_fit - V) / V: for luminance, whose values span decades over one sky
  kAbsolute,  // V_fit - V: for chromaticity, which stays within about 0.2..0.5
};

struct PerezFitProblem {
  std::span<const PerezSample> samples;
  double zenith_value = 1.0;              // V_zenith
  double zenith_gradation_cosine = 1.0;   // c at the zenith (1, or 1 + sin dip for kCosineOffset),
                                          // the largest c of the map
  double sun_zenith_rad = 0.0;
  PerezResidual residual = PerezResidual::kRelative;
};

struct PerezFit {
  PerezCoefficients coefficients;
  double cost = 0.0;          // Ceres' 1/2 sum r^2 at the solution
  int iterations = 0;         // of the start that was kept (both stages)
  bool converged = false;     // Ceres reported CONVERGENCE for the start that was kept
  std::string message;        // Ceres' report when not converged
};

// Fits from each of `starts` (made feasible) and returns the converged fit of lowest
// cost, or the lowest-cost fit with converged = false when no start converged. Deterministic.
PerezFit fit_perez(const PerezFitProblem& problem, std::span<const PerezCoefficients> starts);

// Starting values that cover the skies met in practice (14 per channel; see perez_fit.cpp).
std::vector<PerezCoefficients> default_perez_starts(PerezResidual residual);

}  // namespace skyrender
