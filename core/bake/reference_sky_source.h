#pragma once
// The bake's real sky source: the reference solver (core/radiative) asked directly for the
// spectral sky radiance of each direction. ReferenceModel would also build its per-frame view
// table at every prepare(), which the bake never reads; this adapter skips it.
#include <filesystem>
#include <memory>
#include <string>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/sky/atmosphere_model.h"

namespace skyrender {

// One solver for `parameters` at `turbidity` (its tables precomputed here: seconds). The bake
// passes no `cache_dir` (a bake must not depend on what an earlier run left behind); the tests that
// measure the shipped LUT against the solver share the tables of their atmospheres through one.
std::unique_ptr<AtmosphereModel> make_reference_sky_source(const AtmosphereParameters& parameters, double turbidity,
                                                           const std::filesystem::path& cache_dir = {});

// What identifies the solver's answers in the LUT's input hash.
std::string reference_sky_source_version();

}  // namespace skyrender
