#pragma once
// `cie-clear` and `cie-overcast`: luminance distributions of standard skies relative to their
// zenith luminance, for a ground observer, each with a published zenith luminance and a fixed
// chromaticity, and Preetham's aerial perspective (preetham_aerial_perspective.h). Formulas and
// choices: cie_sky_models.cpp and docs/baselines.md.
//   cie-clear:    CIE 1994 / CIE S 011 (ISO 15469) standard clear sky, type 12.
//   cie-overcast: Moon & Spencer 1942 (the CIE standard overcast sky of 1955).
#include <memory>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/sky/atmosphere_model.h"

namespace skyrender {

// The highest observer altitude the two models answer (m); why: cie_sky_models.cpp.
inline constexpr double kCieSkyMaxObserverAltitude_m = 2000.0;

// Uses from the parameters: turbidity (cie-clear's zenith luminance and chromaticity; the aerial
// perspective of both), ground_albedo (the ground below the horizon), the scale heights, aerosol_g
// and ground_radius_m (the aerial perspective).
std::unique_ptr<AtmosphereModel> make_cie_clear_model(const AtmosphereParameters& parameters);
std::unique_ptr<AtmosphereModel> make_cie_overcast_model(const AtmosphereParameters& parameters);

// CIE S 011 type 12 (standard clear sky): gradation a = -1, b = -0.32; indicatrix c = 10, d = -3,
// e = 0.45.
//   phi(Z) = 1 + a exp(b / cos Z)                        (1 at and below the horizon, b < 0)
//   f(x)   = 1 + c (exp(d x) - exp(d pi/2)) + e cos^2 x
//   L(gamma, Z) / L_z = f(gamma) phi(Z) / (f(Z_s) phi(0))
// Z the view's zenith angle, Z_s the sun's, gamma the angle between view and sun (rad).
double cie_clear_gradation(double cos_view_zenith);
double cie_clear_indicatrix(double angle_rad);
double cie_clear_relative_luminance(double cos_view_zenith, double gamma_rad, double sun_zenith_rad);

// Moon & Spencer: L(Z) / L_z = (1 + 2 cos Z) / 3 (cos Z clamped to >= 0).
double cie_overcast_relative_luminance(double cos_view_zenith);

// The overcast zenith luminance (cd m^-2) from the diffuse horizontal illuminance of Krochmann &
// Seidl 1974, E_h = 300 + 21000 sin(h) lx (h the sun's elevation), and the Moon & Spencer
// distribution's own E_h = (7 pi / 9) L_z:  L_z = 9 E_h / (7 pi).
double cie_overcast_zenith_luminance_cd_m2(double sun_zenith_rad);

}  // namespace skyrender
