#pragma once
// `hoffman-preetham`: Hoffman & Preetham 2002, "Rendering Outdoor Light Scattering in Real Time",
// reproduced faithfully: single scattering of sunlight in a homogeneous (constant, sea-level
// density) atmosphere,
//   L = L0 Fex(s) + Lin(s, theta),
//   Fex(s)        = exp(-(beta_R + beta_M) s),
//   Lin(s, theta) = (beta_R(theta) + beta_M(theta)) / (beta_R + beta_M) * E_sun * (1 - Fex(s)),
// evaluated per pixel at the three RGB wavelengths of rgb_wavelengths.h. The choices and what the
// published ports did instead are documented in hoffman_preetham_model.cpp and docs/baselines.md.
#include <memory>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/sky/atmosphere_model.h"

namespace skyrender {

// Uses from the parameters: aerosol_g (the Henyey-Greenstein asymmetry), ground_albedo and
// rayleigh_scale_height_m (the thickness of the homogeneous sky dome). Turbidity comes per frame
// from SkyConditions; beta_R and beta_M come from the paper's own formulas, not from the parameters.
std::unique_ptr<AtmosphereModel> make_hoffman_preetham_model(const AtmosphereParameters& parameters);

// The sky-dome distance (m) that the model's sky uses for a view of cosine-zenith mu: the length of
// the view ray from the ground sphere (radius R) to the top of a homogeneous atmosphere of
// thickness H (the Rayleigh scale height), mu clamped to >= 0:
//   s_dome = -R mu + sqrt(R^2 mu^2 + 2 R H + H^2)   (H at the zenith, sqrt(2RH + H^2) = 319 km at
// the horizontal for R = 6360 km, H = 8 km). Exposed for tests.
double hoffman_preetham_dome_distance_m(double mu, double ground_radius_m, double dome_thickness_m);

}  // namespace skyrender
