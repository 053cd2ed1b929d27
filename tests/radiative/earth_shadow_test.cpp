// The reference solver where the view ray crosses the Earth's shadow (label slow): observers at
// 1-20 km, the sun 88-96 deg from their zenith, views toward, across and away from the sun, above
// and below the horizontal, against the independent Monte Carlo (monte_carlo.h) at 400, 550 and
// 700 nm. Those rays pass, 100-250 km away, through air whose sun has set, lit only by light
// scattered from the sunlit air above: the scattering density of orders >= 2 there falls by
// orders of magnitude within a few degrees of sun angle. With the tables' sun nodes 5.2 deg apart
// (solver version 5) the solver was up to +49 % too bright at 400 nm and +36 % at 550 nm in this
// geometry (observer 6 km, sun 90 deg, views at 180 deg from the sun: linear interpolation across
// the terminator); the nodes are now 0.5 deg apart over 88-96 deg (TableGrid, sun warp).
//
// Targets (issue "the reference right in the Earth's shadow"): no view worse than 5 %, RMS over
// all views and bands within 3 %. Each view is asserted within 5 % plus 2 standard errors of the
// tracer (its own noise, 0.3-2 % at 150 000 paths); the RMS, from which the tracer's variance is
// subtracted, within 3 %.
#include "monte_carlo.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include <gtest/gtest.h>

#include "core/common/math_constants.h"
#include "core/radiative/reference_solver.h"
#include "core/spectral/spectrum.h"

namespace skyrender {
namespace {

struct View {
  double z_m, sun_zenith_deg, view_zenith_deg, azimuth_from_sun_deg;
};

TEST(EarthShadow, ReferenceAgreesWithTheMonteCarloThroughTheShadow) {
  AtmosphereParameters p;  // the reference atmosphere, T = 3
  SolverSettings settings;
  settings.cache_dir = SKYRENDER_TEST_TABLE_DIR;  // the suite's shared tables (tests/radiative/CMakeLists.txt)
  const ReferenceSolver solver(Atmosphere(p), settings);
  const Atmosphere& a = solver.atmosphere();
  const View views[] = {
      // Observer in the shadow's edge, sun 2 deg below its horizon: the whole sky is twilight.
      {1000, 92, 88, 180}, {1000, 92, 92, 180}, {1000, 92, 90, 90}, {1000, 92, 90, 0},
      // The geometry: sun on the horizon from 6 km, rays crossing the shadow far away.
      {6000, 90, 88, 180}, {6000, 90, 90, 180}, {6000, 90, 92, 180}, {6000, 90, 92, 90}, {6000, 90, 90, 0},
      // Sun just above the horizon from 12 km; 20 km with the sun below the horizon.
      {12000, 88, 91, 180}, {12000, 88, 92, 90}, {20000, 94, 90, 0}, {20000, 94, 92, 0},
  };
  double sum_sq = 0.0, sum_var = 0.0;
  int n = 0;
  for (const View& v : views) {
    const double r = a.ground_radius_m() + v.z_m, th = v.view_zenith_deg * kDegToRad, ts = v.sun_zenith_deg * kDegToRad;
    const double mu = std::cos(th), mu_s = std::cos(ts);
    const double nu = mu * mu_s + std::sin(th) * std::sin(ts) * std::cos(v.azimuth_from_sun_deg * kDegToRad);
    const Spectrum L = solver.sky_radiance(r, mu, mu_s, nu);
    for (std::size_t band : {4u, 19u, 34u}) {  // 400, 550, 700 nm
      const testing::MonteCarloEstimate e = testing::monte_carlo_radiance(a, r, mu, mu_s, nu, band, 150000, 29, 100000);
      const double rel = L[band] / e.mean - 1.0, se = e.standard_error / e.mean;
      std::printf("z %5.0f sun %4.1f view %5.1f/%5.1f %3.0f nm: solver %.4e  MC %.4e +- %.2f %%  (%+.2f %%)\n", v.z_m, v.sun_zenith_deg,
                  v.view_zenith_deg, v.azimuth_from_sun_deg, wavelength_nm(band), L[band], e.mean, 100.0 * se, 100.0 * rel);
      EXPECT_LT(std::abs(rel), 0.05 + 2.0 * se) << "z " << v.z_m << " sun " << v.sun_zenith_deg << " view " << v.view_zenith_deg << "/"
                                                << v.azimuth_from_sun_deg << " band " << band;
      sum_sq += rel * rel;
      sum_var += se * se;
      ++n;
    }
  }
  const double rms = std::sqrt(std::max(0.0, sum_sq - sum_var) / n);
  std::printf("RMS (tracer variance removed) %.2f %% over %d views and bands\n", 100.0 * rms, n);
  EXPECT_LT(rms, 0.03);
}

}  // namespace
}  // namespace skyrender
