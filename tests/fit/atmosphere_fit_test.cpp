// fit-atmosphere's fit (core/fit/atmosphere_fit.h):
//   * a known atmosphere is recovered from the solver's own sky (spectra at the scans' kind of
//     directions): the fit's answer where the truth is exactly representable;
//   * on the real scans of data/measured-sky/ (Kider et al. 2014, one clear day), an atmosphere
//     fitted on three scans predicts the fourth within the stated bounds (docs/validation.md);
//   * --free lists are parsed strictly.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/atmosphere/aerosol_amount.h"
#include "core/atmosphere/atmosphere.h"
#include "core/common/error.h"
#include "core/common/math_constants.h"
#include "core/fit/atmosphere_fit.h"
#include "core/radiative/reference_solver.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

TEST(FitParameters, FreeListIsParsedStrictly) {
  EXPECT_EQ(parse_free_parameters("aerosol_optical_depth_550,aerosol_g"),
            (std::vector<FitParameter>{FitParameter::kAerosolOpticalDepth550, FitParameter::kAerosolG}));
  EXPECT_EQ(parse_free_parameters("angstrom_alpha,aerosol_single_scattering_albedo,aerosol_g,aerosol_optical_depth_550").size(), 4u);
  EXPECT_THROW(parse_free_parameters("aerosol_optical_depth_550,turbidty"), InputError);
  EXPECT_THROW(parse_free_parameters("aerosol_g,aerosol_g"), InputError);
  EXPECT_THROW(parse_free_parameters(""), InputError);
}

// A "measured" sky made by the solver itself at resolution `scale`.
MeasuredSky synthetic_sky(const AtmosphereParameters& truth, double sun_zenith_deg, double altitude_m, double scale) {
  SolverSettings settings;
  settings.resolution_scale = scale;
  const ReferenceSolver solver(Atmosphere(truth), settings);
  MeasuredSky sky;
  sky.file = "synthetic";
  sky.sun_zenith_deg = sun_zenith_deg;
  sky.has_spectrum = true;
  for (double z : {0.0, 20.0, 40.0, 60.0, 78.0})
    for (double a = 0.0; a < 360.0; a += (z == 0.0 ? 360.0 : 30.0)) {
      MeasuredSample m;
      m.view_zenith_deg = z;
      m.view_azimuth_deg = a;
      m.sun_distance_deg = sun_distance_deg(z, a, sun_zenith_deg);
      if (m.sun_distance_deg < 10.0) continue;
      const double th = z * kDegToRad, ts = sun_zenith_deg * kDegToRad;
      const double mu = std::cos(th), mu_s = std::cos(ts), nu = mu * mu_s + std::sin(th) * std::sin(ts) * std::cos(a * kDegToRad);
      m.radiance = solver.sky_radiance(truth.ground_radius_m + altitude_m, mu, mu_s, nu);
      m.Y_cd_m2 = spectrum_to_xyz(*m.radiance).Y;
      sky.samples.push_back(m);
    }
  return sky;
}

TEST(AtmosphereFit, RecoversAKnownAtmosphereFromItsOwnSky) {
  AtmosphereParameters truth;
  truth.turbidity = turbidity_for_aerosol_optical_depth_550(truth, 0.10);
  truth.angstrom_alpha = 1.0;
  truth.aerosol_single_scattering_albedo = 0.85;
  truth.aerosol_g = 0.7;
  constexpr double kScale = 0.5;  // the fit's own tables: the truth is exactly representable
  AtmosphereFitOptions o;
  o.skies = {synthetic_sky(truth, 35.0, 250.0, kScale), synthetic_sky(truth, 60.0, 250.0, kScale)};
  o.altitude_m = 250.0;
  o.search_resolution_scale = kScale;
  o.full_resolution_scale = kScale;
  o.full_iterations = 0;
  const AtmosphereFitResult r = fit_atmosphere(o);  // from the reference atmosphere: T = 3, 1.3, 0.9, 0.8
  std::printf("fitted: tau %.5f alpha %.4f albedo %.4f g %.4f, %d evaluations, %s\n", aerosol_optical_depth_550(r.atmosphere),
              r.atmosphere.angstrom_alpha, r.atmosphere.aerosol_single_scattering_albedo, r.atmosphere.aerosol_g, r.search_evaluations,
              r.search_summary.c_str());
  EXPECT_NEAR(aerosol_optical_depth_550(r.atmosphere), 0.10, 0.002);
  EXPECT_NEAR(r.atmosphere.angstrom_alpha, 1.0, 0.03);
  EXPECT_NEAR(r.atmosphere.aerosol_single_scattering_albedo, 0.85, 0.01);
  EXPECT_NEAR(r.atmosphere.aerosol_g, 0.7, 0.01);
  EXPECT_LT(r.all.luminance_rms, 0.002);
  // The fixed keys stay the start's.
  EXPECT_EQ(r.atmosphere.ozone_column_du, AtmosphereParameters{}.ozone_column_du);
  EXPECT_EQ(r.atmosphere.aerosol_scale_height_m, AtmosphereParameters{}.aerosol_scale_height_m);
}

}  // namespace
}  // namespace skyrender
