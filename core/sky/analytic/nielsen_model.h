#pragma once
// `nielsen`: Nielsen 2003, "Real Time Rendering of Atmospheric Scattering Effects for Flight
// Simulators" (MSc thesis, DTU IMM): Hoffman & Preetham's form with optical lengths that depend on
// the altitudes along the path,
//   Fex = exp(-(beta_R s_R + beta_M s_M)),
//   Lin = (beta_R(theta) + beta_M(theta)) / (beta_R + beta_M) * E_sun * (1 - Fex),
// s_R, s_M the sea-level-equivalent path lengths through molecules and haze of exponential density
// over the spherical Earth (spherical_optical_length.h), and his modified Rayleigh phase
// 1 + cos^2(theta) / 2. What the public record did not give is marked RECONSTRUCTED in
// nielsen_model.cpp and listed in docs/baselines.md.
#include <memory>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/sky/atmosphere_model.h"

namespace skyrender {

// Uses from the parameters: the radii, the scale heights, aerosol_g and ground_albedo.
std::unique_ptr<AtmosphereModel> make_nielsen_model(const AtmosphereParameters& parameters);

// His modified Rayleigh phase, normalised to 1 over the sphere: int (1 + mu^2/2) dOmega = 14 pi / 3,
// so p = 3 / (14 pi) (1 + cos^2(theta) / 2).
double nielsen_rayleigh_phase_per_sr(double cos_theta);

}  // namespace skyrender
