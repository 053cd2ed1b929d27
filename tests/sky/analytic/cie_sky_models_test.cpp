// cie-clear (CIE S 011 type 12) and cie-overcast (Moon & Spencer): values of the standard's
// formula worked by hand, the zenith luminances and chromaticities chosen, the overcast ratios and
// its illuminance relation by quadrature, symmetry, monotonicity, finiteness, refusals.
#include "core/sky/analytic/cie_sky_models.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/sky/analytic/preetham_sky.h"
#include "core/spectral/color.h"
#include "model_test_support.h"

namespace skyrender {
namespace {

using model_test::finite_non_negative;
using model_test::kDeg;
using model_test::view_dir;

AtmosphereParameters atmosphere(double turbidity) {
  AtmosphereParameters a;
  a.turbidity = turbidity;
  return a;
}

SkyConditions at(double altitude_m, double sun_zenith_deg) {
  SkyConditions c;
  c.observer_altitude_m = altitude_m;
  c.sun_zenith_rad = sun_zenith_deg * kDeg;
  return c;
}

double Y_of(Rgb c) { return to_Yxy(to_xyz(c)).Y; }

TEST(CieClear, RelativeLuminanceWorkedByHand) {
  // Sun at the zenith, a view at the horizon: phi(90) = 1, f(90 deg) = 1 + 10 (e^{-3 pi/2} -
  // e^{-3 pi/2}) + 0.45 cos^2(90) = 1; f(Z_s = 0) = 1 + 10 (1 - e^{-4.712389}) + 0.45 = 11.360167;
  // phi(0) = 1 - e^{-0.32} = 0.273851. L / L_z = 1 / (11.360167 * 0.273851) = 0.321441.
  EXPECT_NEAR(cie_clear_relative_luminance(0.0, 0.5 * kPi, 0.0), 0.321441, 1e-6);
  EXPECT_NEAR(cie_clear_indicatrix(0.0), 11.360167, 1e-6);
  EXPECT_NEAR(cie_clear_gradation(1.0), 0.273851, 1e-6);
  // Sun 60 deg from the zenith, view at Z = 60 deg, 90 deg in azimuth away: cos gamma = cos^2 60 =
  // 0.25, gamma = 1.318116 rad; f(gamma) = 1 + 10 (e^{-3.954348} - e^{-4.712389}) + 0.45 * 0.0625
  // = 1 + 10 (0.019171 - 0.008983) + 0.028125 = 1.130004; phi(60) = 1 - e^{-0.64} = 0.472708;
  // f(60 deg) = 1 + 10 (e^{-pi} - e^{-4.712389}) + 0.45 * 0.25 = 1 + 10 (0.043214 - 0.008983) +
  // 0.1125 = 1.454806. L / L_z = 1.130004 * 0.472708 / (1.454806 * 0.273851) = 1.340766.
  EXPECT_NEAR(cie_clear_relative_luminance(0.5, std::acos(0.25), 60.0 * kDeg), 1.340766, 2e-6);
  // The zenith is L_z by construction, for any sun.
  for (const double sun : {0.0, 30.0, 75.0}) EXPECT_NEAR(cie_clear_relative_luminance(1.0, sun * kDeg, sun * kDeg), 1.0, 1e-12);
  // At and below the horizon the gradation is 1 (b < 0).
  EXPECT_EQ(cie_clear_gradation(0.0), 1.0);
  EXPECT_EQ(cie_clear_gradation(-0.3), 1.0);
}

TEST(CieClear, ZenithIsPreethamsAndTheSkyIsSymmetric) {
  for (const double T : {2.0, 4.0, 8.0}) {
    auto model = make_cie_clear_model(atmosphere(T));
    for (const double sun : {10.0, 45.0, 80.0, 90.0}) {
      ASSERT_FALSE(model->refuse(at(0.0, sun)));
      model->prepare(at(0.0, sun));
      const Yxy zen = to_Yxy(to_xyz(model->sky_radiance(view_dir(0, 0))));
      EXPECT_NEAR(zen.Y, 1000.0 * preetham_zenith_luminance_kcd_m2(T, sun * kDeg), 1e-4 * zen.Y) << T << " " << sun;
      EXPECT_NEAR(zen.x, preetham_zenith_x(T, sun * kDeg), 2e-4);
      EXPECT_NEAR(zen.y, preetham_zenith_y(T, sun * kDeg), 2e-4);
      // A view elsewhere: the standard's ratio times the zenith.
      const glm::dvec3 v = view_dir(70.0, 40.0);
      const double cos_gamma = v.x * std::sin(sun * kDeg) + v.z * std::cos(sun * kDeg);
      EXPECT_NEAR(Y_of(model->sky_radiance(v)), zen.Y * cie_clear_relative_luminance(v.z, std::acos(cos_gamma), sun * kDeg), 2e-4 * zen.Y);
      for (const double az : {20.0, 90.0, 150.0}) {
        const Rgb a = model->sky_radiance(view_dir(60.0, az)), b = model->sky_radiance(view_dir(60.0, -az));
        EXPECT_NEAR(a.g, b.g, 1e-5f * a.g);
      }
      EXPECT_GT(Y_of(model->sky_radiance(view_dir(std::min(sun + 5.0, 89.0), 0))), Y_of(model->sky_radiance(view_dir(std::min(sun + 5.0, 89.0), 180))));
    }
  }
}

TEST(CieOvercast, MoonSpencerRatiosAndMonotonic) {
  EXPECT_DOUBLE_EQ(cie_overcast_relative_luminance(0.0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(cie_overcast_relative_luminance(1.0), 1.0);
  auto model = make_cie_overcast_model(atmosphere(3.0));
  for (const double sun : {0.0, 40.0, 89.0}) {
    model->prepare(at(0.0, sun));
    const double zenith = Y_of(model->sky_radiance(view_dir(0, 0)));
    EXPECT_NEAR(Y_of(model->sky_radiance(view_dir(90, 0))) / zenith, 1.0 / 3.0, 1e-5);
    double previous = 0.0;
    for (double zen = 90.0; zen >= 0.0; zen -= 5.0) {  // brightening toward the zenith, the same in every azimuth
      const double L = Y_of(model->sky_radiance(view_dir(zen, 0)));
      EXPECT_GT(L, previous) << zen;
      EXPECT_NEAR(Y_of(model->sky_radiance(view_dir(zen, 137))), L, 1e-5 * L);
      previous = L;
    }
    // D65 over the dome.
    const Yxy c = to_Yxy(to_xyz(model->sky_radiance(view_dir(50, 20))));
    EXPECT_NEAR(c.x, 0.3127, 2e-4);
    EXPECT_NEAR(c.y, 0.3290, 2e-4);
  }
}

TEST(CieOvercast, ZenithLuminanceHoldsKrochmannsIlluminance) {
  // E_h = 300 + 21000 sin h lx: 21300 lx with the sun at the zenith, 300 lx at the horizon. The
  // distribution's own E_h, int L cos Z dOmega over the hemisphere, by a quadrature here (midpoint,
  // 2000 rings), must give it back through L_z.
  for (const double sun : {0.0, 30.0, 90.0}) {
    const double E_expected = 300.0 + 21000.0 * std::cos(sun * kDeg);
    const double Lz = cie_overcast_zenith_luminance_cd_m2(sun * kDeg);
    double E = 0.0;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
      const double Z = (i + 0.5) * 0.5 * kPi / n;
      E += Lz * (1.0 + 2.0 * std::cos(Z)) / 3.0 * std::cos(Z) * 2.0 * kPi * std::sin(Z) * 0.5 * kPi / n;
    }
    EXPECT_NEAR(E, E_expected, 1e-5 * E_expected) << sun;
  }
  EXPECT_NEAR(cie_overcast_zenith_luminance_cd_m2(0.0), 9.0 * 21300.0 / (7.0 * kPi), 1e-9);
}

TEST(CieOvercast, FarTerrainFadesIntoTheHorizonSky) {
  auto model = make_cie_overcast_model(atmosphere(3.0));
  model->prepare(at(100.0, 40.0));
  const glm::dvec3 v = view_dir(90.0, 70.0);
  const SegmentLight far = model->segment(v, 1e7);
  const Rgb horizon = model->sky_radiance(v);
  EXPECT_LT(far.transmittance.g, 1e-3f);
  EXPECT_NEAR(far.inscatter.g, horizon.g, 2e-3f * horizon.g);
  const SegmentLight none = model->segment(v, 0.0);
  EXPECT_EQ(none.inscatter, Rgb(0.0f));
  EXPECT_EQ(none.transmittance, Rgb(1.0f));
}

TEST(CieSkies, FiniteAndNonNegativeEverywhere) {
  for (const double T : {1.2, 3.0, 10.0})
    for (auto make : {&make_cie_clear_model, &make_cie_overcast_model}) {
      auto model = make(atmosphere(T));
      for (const double h : {0.0, 1e-3, 2000.0})
        for (const double sun : {0.0, 45.0, 89.0, 90.0}) {
          if (model->refuse(at(h, sun))) continue;
          model->prepare(at(h, sun));
          for (const glm::dvec3& v : model_test::hard_views(sun)) {
            EXPECT_TRUE(finite_non_negative(model->sky_radiance(v))) << model->name() << " " << T << " " << h << " " << sun;
            for (const double d : {0.0, 1e-3, 6e5, 1e7}) {
              const SegmentLight s = model->segment(v, d);
              EXPECT_TRUE(finite_non_negative(s.transmittance) && s.transmittance.g <= 1.0f);
              EXPECT_TRUE(finite_non_negative(s.inscatter));
            }
          }
        }
    }
}

TEST(CieSkies, Refusals) {
  auto clear = make_cie_clear_model(atmosphere(3.0));
  auto overcast = make_cie_overcast_model(atmosphere(3.0));
  for (AtmosphereModel* m : {clear.get(), overcast.get()}) {
    EXPECT_FALSE(m->refuse(at(0.0, 90.0))) << m->name();
    EXPECT_FALSE(m->refuse(at(2000.0, 0.0))) << m->name();
    EXPECT_TRUE(m->refuse(at(0.0, 90.5))) << m->name();
    EXPECT_TRUE(m->refuse(at(2001.0, 30.0))) << m->name();
    EXPECT_TRUE(m->refuse(at(-1.0, 30.0))) << m->name();
    EXPECT_TRUE(m->refuse(at(0.0, std::numeric_limits<double>::quiet_NaN()))) << m->name();
  }
  // Preetham's zenith luminance is negative for T = 1 with the sun high: cie-clear refuses it.
  EXPECT_TRUE(make_cie_clear_model(atmosphere(1.0))->refuse(at(0.0, 0.0)));
  EXPECT_TRUE(make_cie_overcast_model(atmosphere(0.9))->refuse(at(0.0, 0.0)));
  EXPECT_FALSE(make_cie_overcast_model(atmosphere(1.0))->refuse(at(0.0, 0.0)));
}

}  // namespace
}  // namespace skyrender
