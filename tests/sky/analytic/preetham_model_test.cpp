// Preetham, Shirley & Smits 1999: the published coefficients and zenith formulas (values worked by
// hand from the printed tables), the zenith normalisation, the refusals of the failure ranges,
// the aerial perspective against an independent quadrature, and the hard cases.
#include "core/sky/analytic/preetham_model.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/sky/analytic/preetham_sky.h"
#include "core/sky/analytic/scattering_coefficients.h"
#include "core/spectral/color.h"
#include "model_test_support.h"

namespace skyrender {
namespace {

using model_test::at_turbidity;
using model_test::conditions;
using model_test::finite_non_negative;
using model_test::kDeg;
using model_test::view_dir;

TEST(PreethamSky, PerezCoefficientsAtTurbidityTwo) {
  // Worked by hand from the paper's table, T = 2 (e.g. A_Y = 0.1787 * 2 - 1.4630 = -1.1056).
  const PreethamPerez p = preetham_perez_coefficients(2.0);
  EXPECT_NEAR(p.Y.A, -1.1056, 1e-12);
  EXPECT_NEAR(p.Y.B, -0.2833, 1e-12);
  EXPECT_NEAR(p.Y.C, 5.2797, 1e-12);
  EXPECT_NEAR(p.Y.D, -2.3359, 1e-12);
  EXPECT_NEAR(p.Y.E, 0.2363, 1e-12);
  EXPECT_NEAR(p.x.A, -0.2978, 1e-12);
  EXPECT_NEAR(p.x.B, -0.1322, 1e-12);
  EXPECT_NEAR(p.x.C, 0.2117, 1e-12);
  EXPECT_NEAR(p.x.D, -1.0271, 1e-12);
  EXPECT_NEAR(p.x.E, 0.0386, 1e-12);
  EXPECT_NEAR(p.y.A, -0.2942, 1e-12);
  EXPECT_NEAR(p.y.B, -0.1808, 1e-12);
  EXPECT_NEAR(p.y.C, 0.1944, 1e-12);
  EXPECT_NEAR(p.y.D, -1.7419, 1e-12);
  EXPECT_NEAR(p.y.E, 0.0311, 1e-12);
}

TEST(PreethamSky, ZenithFormulas) {
  // Sun at the zenith, theta_s = 0: only the constant column of the chromaticity matrices is left,
  // x_z = 0.00394 T + 0.25886, y_z = 0.00516 T + 0.26688.
  EXPECT_NEAR(preetham_zenith_x(2.0, 0.0), 0.26674, 1e-12);
  EXPECT_NEAR(preetham_zenith_y(2.0, 0.0), 0.27720, 1e-12);
  // theta_s = 1 rad: x_z = sum over the matrix times T^2, T, 1 (all columns weigh 1), T = 3.
  const double x1 = 9 * (0.00166 - 0.00375 + 0.00209) + 3 * (-0.02903 + 0.06377 - 0.03202 + 0.00394) +
                    (0.11693 - 0.21196 + 0.06052 + 0.25886);
  EXPECT_NEAR(preetham_zenith_x(3.0, 1.0), x1, 1e-12);
  // Horizon sun: chi = 0, Y_z = 2.4192 - 0.2155 T kcd/m^2.
  EXPECT_NEAR(preetham_zenith_luminance_kcd_m2(4.0, 0.5 * kPi), 2.4192 - 0.862, 1e-12);
  // T = 2, theta_s = 30 deg: chi = (4/9 - 1/60)(pi - pi/3).
  const double chi = (4.0 / 9.0 - 2.0 / 120.0) * (2.0 * kPi / 3.0);
  EXPECT_NEAR(preetham_zenith_luminance_kcd_m2(2.0, kPi / 6.0), 3.1196 * std::tan(chi) + 1.9882, 1e-9);
}

TEST(PreethamModel, ZenithIsTheZenithFormulaAndSkyIsSymmetric) {
  auto model = make_preetham_model(AtmosphereParameters{});
  for (double T : {2.0, 4.0, 9.0})
    for (double sun : {10.0, 45.0, 80.0}) {
      model = make_preetham_model(at_turbidity(T));
      model->prepare(conditions(0.0, sun));
      const Yxy zen = to_Yxy(to_xyz(model->sky_radiance(view_dir(0, 0))));
      EXPECT_NEAR(zen.Y, 1000.0 * preetham_zenith_luminance_kcd_m2(T, sun * kDeg), 1e-4 * zen.Y) << T << " " << sun;
      EXPECT_NEAR(zen.x, preetham_zenith_x(T, sun * kDeg), 2e-4);
      EXPECT_NEAR(zen.y, preetham_zenith_y(T, sun * kDeg), 2e-4);
      const Rgb a = model->sky_radiance(view_dir(70, 50)), b = model->sky_radiance(view_dir(70, -50));
      EXPECT_NEAR(a.g, b.g, 1e-5f * a.g);
      // Brighter towards the sun than away from it (the circumsolar term C exp(D gamma)).
      EXPECT_GT(luminance(model->sky_radiance(view_dir(sun + 5.0, 0))),
                luminance(model->sky_radiance(view_dir(sun + 5.0, 180))));
    }
}

TEST(PreethamModel, RefusesTheKnownFailureRanges) {
  auto model = make_preetham_model(AtmosphereParameters{});
  EXPECT_TRUE(make_preetham_model(at_turbidity(1.0))->refuse(conditions(0.0, 0.0)).has_value());   // Y_z < 0
  EXPECT_TRUE(make_preetham_model(at_turbidity(1.1))->refuse(conditions(0.0, 60.0)).has_value());  // B_Y > 0
  EXPECT_TRUE(make_preetham_model(at_turbidity(1.5))->refuse(conditions(0.0, 60.0)).has_value());  // F_Y(0, theta_s) < 0
  EXPECT_TRUE(make_preetham_model(at_turbidity(1.7))->refuse(conditions(0.0, 60.0)).has_value());  // F_Y(0, theta_s) near 0
  EXPECT_TRUE(model->refuse(conditions(0.0, 95.0)).has_value());  // sun below the horizon
  EXPECT_TRUE(make_preetham_model(at_turbidity(11.5))->refuse(conditions(0.0, 90.0)).has_value()); // Y_z < 0 at a horizon sun
  EXPECT_FALSE(make_preetham_model(at_turbidity(1.9))->refuse(conditions(0.0, 60.0)).has_value());
  EXPECT_FALSE(make_preetham_model(at_turbidity(10.0))->refuse(conditions(30e3, 90.0)).has_value());
  // Where it accepts, the luminance is positive in every sky direction (the guards are enough).
  for (double T : {1.85, 2.0, 6.0, 10.0})
    for (double sun : {0.0, 30.0, 60.0, 89.0, 90.0}) {
      ASSERT_FALSE(make_preetham_model(at_turbidity(T))->refuse(conditions(0.0, sun)).has_value()) << T << " " << sun;
      model = make_preetham_model(at_turbidity(T));
      model->prepare(conditions(0.0, sun));
      for (double zen = 0.0; zen <= 90.0; zen += 5.0)
        for (double az = 0.0; az <= 180.0; az += 15.0)
          EXPECT_GT(luminance(model->sky_radiance(view_dir(zen, az))), 0.0f) << T << " " << sun << " " << zen;
    }
}

TEST(PreethamModel, AerialPerspectiveMatchesAQuadratureOfTheExponentialDensity) {
  const AtmosphereParameters p;
  const double h0 = 500.0, T = 3.0;
  auto model = make_preetham_model(at_turbidity(T, p));
  model->prepare(conditions(h0, 40.0));
  for (double zen : {0.0, 60.0, 90.0, 100.0}) {
    const glm::dvec3 v = view_dir(zen, 0);
    const double s = zen > 90.0 ? h0 / -v.z : 20e3;  // down to the flat ground, or 20 km
    // Midpoint quadrature of beta_R rho_R + beta_M rho_M along the flat-Earth ray, 550 nm.
    const int n = 20000;
    double tau = 0.0;
    for (int i = 0; i < n; ++i) {
      const double z = h0 + (i + 0.5) * s / n * v.z;
      tau += (rayleigh_beta_from_refractive_index_per_m(550.0) * std::exp(-z / 8000.0) +
              mie_beta_from_turbidity_per_m(T, 550.0) * std::exp(-z / 1200.0)) * s / n;
    }
    EXPECT_NEAR(-std::log(model->segment(v, s).transmittance.g), tau, 1e-5 * tau) << zen;
  }
  const SegmentLight zero = model->segment(view_dir(80, 0), 0.0);
  EXPECT_EQ(zero.transmittance, Rgb{1.0f});
  EXPECT_EQ(zero.inscatter, Rgb{0.0f});
}

TEST(PreethamModel, GroundBelowTheHorizonIsLitBySunAndSky) {
  auto model = make_preetham_model(AtmosphereParameters{});  // albedo 0.1
  model->prepare(conditions(1.0, 30.0));
  const SegmentLight seg = model->segment(view_dir(180, 0), 1.0);
  const Rgb ground = (model->sky_radiance(view_dir(180, 0)) - seg.inscatter) / seg.transmittance.g;
  // Lambert: L_ground = albedo / pi * (E_sun cos(theta_s) + E_sky), and E_sky >= pi * (the darkest
  // sky luminance), so the ground is at least albedo times the darkest sky.
  double min_sky = 1e30;
  for (double zen = 0.0; zen < 90.0; zen += 5.0)
    for (double az = 0.0; az <= 180.0; az += 15.0)
      min_sky = std::min<double>(min_sky, luminance(model->sky_radiance(view_dir(zen, az))));
  EXPECT_GT(luminance(ground), 0.1 * min_sky);
  // Sun at the horizon: no direct light on the ground, only the sky; the ground is then between
  // albedo times the darkest and the brightest sky luminance.
  model->prepare(conditions(1.0, 90.0));
  const SegmentLight seg90 = model->segment(view_dir(180, 0), 1.0);
  const double g90 = luminance((model->sky_radiance(view_dir(180, 0)) - seg90.inscatter) / seg90.transmittance.g);
  double lo = 1e30, hi = 0.0;
  for (double zen = 2.5; zen < 90.0; zen += 5.0)
    for (double az = 0.0; az <= 180.0; az += 7.5) {
      const double L = luminance(model->sky_radiance(view_dir(zen, az)));
      lo = std::min(lo, L);
      hi = std::max(hi, L);
    }
  EXPECT_GT(g90, 0.1 * lo);
  EXPECT_LT(g90, 0.1 * hi);
}

TEST(PreethamModel, FiniteAndNonNegativeAtTheHardCases) {
  auto model = make_preetham_model(AtmosphereParameters{});
  for (double T : {1.85, 3.0, 10.0})
    for (double alt : {0.0, 30e3})
      for (double sun : {0.0, 45.0, 89.99, 90.0}) {
        model = make_preetham_model(at_turbidity(T));
        const SkyConditions c = conditions(alt, sun);
        ASSERT_FALSE(model->refuse(c).has_value()) << T << " " << sun;
        model->prepare(c);
        for (const glm::dvec3& v : model_test::hard_views(sun)) {
          EXPECT_TRUE(finite_non_negative(model->sky_radiance(v))) << T << " " << alt << " " << sun;
          for (double d : {0.0, 1e-3, 1.0, 600e3, std::numeric_limits<double>::infinity(), std::nan("")}) {
            const SegmentLight s = model->segment(v, d);
            EXPECT_TRUE(finite_non_negative(s.transmittance) && finite_non_negative(s.inscatter)) << d;
          }
        }
      }
  // Refused conditions prepared anyway still give finite numbers (clamped into the domain).
  model = make_preetham_model(at_turbidity(0.5));
  model->prepare(conditions(0.0, 120.0));
  EXPECT_TRUE(finite_non_negative(model->sky_radiance(view_dir(30, 0))));
}

}  // namespace
}  // namespace skyrender
