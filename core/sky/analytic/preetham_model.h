#pragma once
// `preetham`: Preetham, Shirley & Smits 1999, "A Practical Analytic Model for Daylight": the Perez
// sky with the paper's turbidity-linear coefficients and zenith formulas (preetham_sky.h), and the
// paper's aerial perspective (single scattering of sunlight through exponentially thinning air and
// haze, flat Earth). A ground-observer model; how it is evaluated at altitude and below the
// horizon, and where it refuses, is in preetham_model.cpp and docs/baselines.md.
#include <memory>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/sky/atmosphere_model.h"

namespace skyrender {

// Uses from the parameters: the scale heights of molecules and aerosols, aerosol_g (its Mie phase
// stand-in), ground_albedo and ground_radius_m.
std::unique_ptr<AtmosphereModel> make_preetham_model(const AtmosphereParameters& parameters);

}  // namespace skyrender
