#pragma once
// A sky source whose sky is a known Perez sky (perez.h, kRemappedZenith), so that the fit, the
// bake and the run-time model can be tested against known coefficients before (and besides) the
// spectral reference solver. Its coefficients are Preetham et al.'s (1999) linear-in-turbidity
// formulas, evaluated at an effective turbidity T' = 2 + (T - 1.5) * 8 / 8.5 (Preetham's
// luminance is negative near the zenith below T = 2), with an invented but smooth dependence on
// altitude and sun zenith. It is not a model of any real sky.
//
// With noise > 0 each direction's Y, x and y are multiplied by (1 + noise * u), u uniform in
// [-1, 1] from a hash of the direction and the conditions: deterministic, and different for
// every direction.
#include <array>
#include <memory>

#include "core/sky/atmosphere_model.h"
#include "core/spectral/color.h"
#include "core/sky/perez_lut/perez.h"

namespace skyrender {

struct SyntheticSkyTruth {
  std::array<PerezCoefficients, 3> perez;  // Y, x, y
  Yxy zenith;                              // Y in cd m^-2
};

// The exact sky of the synthetic source at turbidity T for these conditions (sun zenith clamped to
// 0..96 deg).
SyntheticSkyTruth synthetic_sky_truth(double turbidity, const SkyConditions& conditions);

// The synthetic sky of one turbidity (as a bake builds one source per turbidity).
std::unique_ptr<AtmosphereModel> make_synthetic_sky_model(double turbidity, double noise = 0.0);

}  // namespace skyrender
