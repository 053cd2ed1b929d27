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
  // Coarse tables (a third of every axis): the fit's own, so the truth is exactly representable.
  constexpr double kScale = 0.35;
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

// The shared scans (one clear day, sun zenith 49 to 21 deg): an atmosphere fitted on the 09:30,
// 10:30 and 11:45 scans predicts the 12:45 one. Bounds: luminance RMS 10 % and |dxy| median 0.01
// (the targets), shape RMS 10 % (its target is 7 %, which the fitted scans themselves miss:
// 6-9 %, docs/validation.md). The search's tables (resolution 0.5) are 0.24 % from the full ones
// in luminance there, so the fit here is the search alone; the prediction uses full tables.
TEST(AtmosphereFit, ThreeScansPredictTheFourth) {
  const std::string dir = std::string(SKYRENDER_SOURCE_DIR) + "/data/measured-sky/";
  AtmosphereFitOptions o;
  for (const char* scan : {"kider_2013-05-27_0930.csv", "kider_2013-05-27_1030.csv", "kider_2013-05-27_1145.csv"})
    o.skies.push_back(without_sun_neighbourhood(read_measured_sky(dir + scan), 10.0));
  o.altitude_m = 0.0;
  o.full_resolution_scale = 0.5;
  const AtmosphereFitResult r = fit_atmosphere(o);
  const std::vector<MeasuredSky> held_out = {without_sun_neighbourhood(read_measured_sky(dir + "kider_2013-05-27_1245.csv"), 10.0)};
  const FitFigures f = fit_figures(evaluate_skies(held_out, 0.0, r.atmosphere, 1.0, ""));
  std::printf("fitted on three: tau %.4f alpha %.3f albedo %.3f g %.3f (%d evaluations; fitted scans: RMS %.1f %%, shape %.1f %%)\n"
              "12:45 predicted: %d samples, luminance RMS %.2f %%, shape RMS %.2f %%, |dxy| median %.4f, zenith %.3f\n",
              aerosol_optical_depth_550(r.atmosphere), r.atmosphere.angstrom_alpha, r.atmosphere.aerosol_single_scattering_albedo,
              r.atmosphere.aerosol_g, r.search_evaluations, 100 * r.all.luminance_rms, 100 * r.all.shape_rms, f.samples,
              100 * f.luminance_rms, 100 * f.shape_rms, f.dxy_median, f.zenith_ratio);
  EXPECT_EQ(f.samples, 78);
  EXPECT_LT(f.luminance_rms, 0.10);
  EXPECT_LT(f.shape_rms, 0.10);
  EXPECT_LT(f.dxy_median, 0.01);
}

}  // namespace
}  // namespace skyrender
