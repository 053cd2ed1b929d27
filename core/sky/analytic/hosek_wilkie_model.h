#pragma once
// `hosek-wilkie`: Hosek & Wilkie 2012, "An Analytic Model for Full Spectral Sky-Dome Radiance"
// (ACM TOG 31(4)), its CIE XYZ version, from the published coefficients (version 1.4a, 3-clause
// BSD; data/hosek_wilkie/, embedded at build time). A ground-level sky with no aerial perspective
// of its own; it carries Preetham's (preetham_aerial_perspective.h). The formula, the units and
// every choice are in hosek_wilkie_model.cpp and docs/baselines.md.
#include <array>
#include <memory>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/sky/atmosphere_model.h"

namespace skyrender {

// The highest observer altitude the model answers (m); why: hosek_wilkie_model.cpp.
inline constexpr double kHosekWilkieMaxObserverAltitude_m = 2000.0;

// Uses from the parameters: turbidity (1..10, else refused), ground_albedo (0..1, the blend between
// the data's albedo 0 and 1, and the ground below the horizon), and for the aerial perspective the
// scale heights, aerosol_g and ground_radius_m.
std::unique_ptr<AtmosphereModel> make_hosek_wilkie_model(const AtmosphereParameters& parameters);

// The quintic Bernstein blend of six control points P_k at s in [0, 1]:
//   B(s) = sum_{k=0..5} C(5, k) (1 - s)^(5 - k) s^k P_k,  B(0) = P_0, B(1) = P_5.
double quintic_bernstein_blend(const std::array<double, 6>& control_points, double s);

// The blend variable of the data: s = (elevation / (pi / 2))^(1/3), elevation = pi/2 - sun zenith,
// clamped to [0, 1].
double hosek_wilkie_elevation_parameter(double sun_zenith_rad);

}  // namespace skyrender
