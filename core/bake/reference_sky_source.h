#pragma once
// The bake's real sky source: the reference solver (core/radiative) asked directly for the
// spectral sky radiance of each direction. ReferenceModel would also build its per-frame view
// table at every prepare(), which the bake never reads; this adapter skips it.
#include <memory>
#include <string>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/sky/atmosphere_model.h"

namespace skyrender {

// One solver for `parameters` at `turbidity` (its tables precomputed here: seconds).
std::unique_ptr<AtmosphereModel> make_reference_sky_source(const AtmosphereParameters& parameters, double turbidity);

// What identifies the solver's answers in the LUT's input hash.
std::string reference_sky_source_version();

}  // namespace skyrender
