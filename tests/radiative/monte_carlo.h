#pragma once
// An independent check of the reference solver: a spectral Monte Carlo path tracer of the same
// atmosphere (tests only). It shares nothing with the solver but the Atmosphere's coefficients and
// exact optical depth (themselves tested against independent quadratures):
//   * free paths by delta tracking against a constant majorant (unbiased for any density profile),
//   * at each real collision, weight *= single-scattering albedo, next-event estimation of the sun
//     (transmittance from the Atmosphere's column table, 0 below the local horizon), then a new direction sampled from the
//     Rayleigh / Cornette-Shanks mixture (Cornette-Shanks by rejection from Henyey-Greenstein),
//   * at the Lambertian ground: next-event estimation of the sun, then a cosine-weighted bounce
//     (weight *= albedo),
//   * Russian roulette on low weights (unbiased).
// Each path has its own random stream seeded by its index, and paths are summed in chunks in a
// fixed order, so the estimate does not depend on thread count.
#include <cstdint>
#include <vector>

#include "core/atmosphere/atmosphere.h"

namespace skyrender::testing {

struct MonteCarloEstimate {
  double mean = 0.0;            // radiance at the wavelength, W m^-2 sr^-1 nm^-1
  double standard_error = 0.0;  // of the mean
};

// Radiance seen from radius r_m along (mu, mu_s, nu) at wavelength index `band`, sky or ground.
// max_events = 1 gives single scattering (and direct-sun ground reflection) only.
MonteCarloEstimate monte_carlo_radiance(const Atmosphere& atmosphere, double r_m, double mu, double mu_s, double nu,
                                        std::size_t band, std::uint64_t paths, std::uint64_t seed = 1,
                                        int max_events = 1000);

// `count` scattering-angle cosines drawn by the tracer's own Cornette-Shanks sampler (asymmetry g),
// for checking it against the phase function.
std::vector<double> cornette_shanks_cosines(double g, std::size_t count, std::uint64_t seed = 1);

}  // namespace skyrender::testing
