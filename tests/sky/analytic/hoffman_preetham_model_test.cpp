// Hoffman & Preetham 2002: hand-computed values from the printed formulas, the s = 0 and s -> inf
// limits, the semigroup property of a homogeneous medium, symmetry and the hard cases.
#include "core/sky/analytic/hoffman_preetham_model.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/sky/analytic/rgb_wavelengths.h"
#include "core/spectral/spectral_data.h"
#include "model_test_support.h"

namespace skyrender {
namespace {

using model_test::at_turbidity;
using model_test::conditions;
using model_test::finite_non_negative;
using model_test::view_dir;

// The green channel (550 nm) of the paper's formulas, typed again from the printed equations, at
// turbidity T, sun zenith theta_s, scattering angle cosine cos_t, distance s, g = 0.8.
struct HandGreen {
  double fex, lin, sun;  // dimensionless, Rgb units, E_sun in Rgb units
};
HandGreen hand_green(double T, double theta_s, double cos_t, double s_m) {
  const double lambda = 550e-9, n2m1 = 1.0003 * 1.0003 - 1.0;
  const double bR = 8 * kPi * kPi * kPi * n2m1 * n2m1 * 6.105 / (3 * 2.545e25 * std::pow(lambda, 4) * 5.755);
  const double K = 0.679 - 20.0 * 0.009 / 95.0;  // K at 550 nm between 475 and 570 nm
  const double bM = 100.0 * 0.434 * (0.6544 * T - 0.6510) * 1e-16 * kPi * std::pow(2 * kPi / 5.5e-5, 2) * K;
  const double g = 0.8;
  const double pR = 3.0 / (16 * kPi) * (1 + cos_t * cos_t);
  const double pM = (1 - g * g) / (4 * kPi * std::pow(1 + g * g - 2 * g * cos_t, 1.5));
  const double deg = theta_s * 180 / kPi;
  const double m = 1.0 / (std::cos(theta_s) + 0.15 * std::pow(93.885 - deg, -1.253));
  const double tau_sun = 0.008735 * std::pow(0.55, -4.08) + (0.04608 * T - 0.04586) * std::pow(0.55, -1.3) +
                         0.35 * sample_at(ozone_cross_section_m2(), 550.0) * 1e4 * 2.687e19;
  const double e0 = sample_at(solar_irradiance_W_m2_nm(), 550.0);
  const double k = spectrum_to_rgb(solar_irradiance_W_m2_nm()).g / e0;
  const double E = k * e0 * std::exp(-m * tau_sun);
  const double fex = std::exp(-(bR + bM) * s_m);
  return {fex, (bR * pR + bM * pM) / (bR + bM) * E * (1 - fex), E};
}

TEST(HoffmanPreetham, SegmentMatchesHandComputedFormulas) {
  auto model = make_hoffman_preetham_model(AtmosphereParameters{});
  for (double T : {2.0, 3.0, 8.0}) {
    const double theta_s = 50.0 * model_test::kDeg;
    model = make_hoffman_preetham_model(at_turbidity(T));
    model->prepare(conditions(0.0, 50.0));
    for (const glm::dvec3 v : {view_dir(90, 0), view_dir(60, 120), view_dir(50, 0)}) {
      const double cos_t = v.x * std::sin(theta_s) + v.z * std::cos(theta_s);
      for (double s : {100.0, 5e3, 40e3}) {
        const HandGreen h = hand_green(T, theta_s, cos_t, s);
        const SegmentLight seg = model->segment(v, s);
        EXPECT_NEAR(seg.transmittance.g, h.fex, 1e-6) << T << " " << s;
        EXPECT_NEAR(seg.inscatter.g, h.lin, 1e-5 * h.lin) << T << " " << s;
      }
    }
  }
}

TEST(HoffmanPreetham, ZeroLengthIsTransparentAndDark) {
  auto model = make_hoffman_preetham_model(AtmosphereParameters{});
  model->prepare(conditions(1000.0, 30.0));
  const SegmentLight seg = model->segment(view_dir(80, 10), 0.0);
  EXPECT_EQ(seg.transmittance, Rgb{1.0f});
  EXPECT_EQ(seg.inscatter, Rgb{0.0f});
  // 1 mm: first order in s, Lin = phase-weighted beta * E * s (relative error ~ tau / 2).
  const SegmentLight mm = model->segment(view_dir(80, 10), 1e-3);
  const SegmentLight m1 = model->segment(view_dir(80, 10), 1.0);
  EXPECT_GT(mm.inscatter.b, 0.0f);
  EXPECT_NEAR(mm.inscatter.b * 1e3f, m1.inscatter.b, 1e-3 * m1.inscatter.b);
}

TEST(HoffmanPreetham, LongPathSaturatesAtPhaseRatioTimesSun) {
  auto model = make_hoffman_preetham_model(AtmosphereParameters{});
  model->prepare(conditions(0.0, 40.0));
  const glm::dvec3 v = view_dir(85, 70);
  const double cos_t = v.x * std::sin(40 * model_test::kDeg) + v.z * std::cos(40 * model_test::kDeg);
  const HandGreen inf = hand_green(3.0, 40 * model_test::kDeg, cos_t, 1e12);
  const SegmentLight seg = model->segment(v, 600e3);
  EXPECT_LT(seg.transmittance.r, 1e-6f);
  EXPECT_NEAR(seg.inscatter.g, inf.lin, 1e-5 * inf.lin);
}

TEST(HoffmanPreetham, HomogeneousMediumComposesSegments) {
  // Constant density and a constant source: Lin(a + b) = Lin(a) + Fex(a) Lin(b), Fex(a+b) = Fex(a) Fex(b).
  auto model = make_hoffman_preetham_model(at_turbidity(4.0));
  model->prepare(conditions(0.0, 70.0));
  const glm::dvec3 v = view_dir(88, 20);
  const SegmentLight a = model->segment(v, 3e3), b = model->segment(v, 7e3), ab = model->segment(v, 10e3);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(ab.transmittance[c], a.transmittance[c] * b.transmittance[c], 1e-6);
    EXPECT_NEAR(ab.inscatter[c], a.inscatter[c] + a.transmittance[c] * b.inscatter[c], 1e-5 * ab.inscatter[c]);
  }
}

TEST(HoffmanPreetham, SkyIsTheSegmentToTheHomogeneousDomeAndSymmetricInAzimuth) {
  const AtmosphereParameters p;
  auto model = make_hoffman_preetham_model(p);
  model->prepare(conditions(0.0, 60.0));
  EXPECT_NEAR(hoffman_preetham_dome_distance_m(1.0, p.ground_radius_m, 8000.0), 8000.0, 1e-6);
  EXPECT_NEAR(hoffman_preetham_dome_distance_m(0.0, p.ground_radius_m, 8000.0), std::sqrt(2 * 6360e3 * 8e3 + 64e6), 1e-6);
  for (double zen : {0.0, 30.0, 75.0, 90.0}) {
    const glm::dvec3 v = view_dir(zen, 40);
    const double s = hoffman_preetham_dome_distance_m(v.z, p.ground_radius_m, 8000.0);
    EXPECT_EQ(model->sky_radiance(v), model->segment(v, s).inscatter);
    const Rgb mirrored = model->sky_radiance(view_dir(zen, -40));
    EXPECT_NEAR(mirrored.g, model->sky_radiance(v).g, 1e-6f * model->sky_radiance(v).g);
  }
  // At turbidity 1 the haze is negligible (c = 0.0034e-16) and the zenith is Rayleigh-blue; at
  // turbidity 3 the constant sea-level haze over the 8 km dome (optical depth 1.3) whitens it.
  model = make_hoffman_preetham_model(at_turbidity(1.0, p));
  model->prepare(conditions(0.0, 30.0));
  const Rgb clear = model->sky_radiance(view_dir(0, 0));
  EXPECT_GT(clear.b, 2.0f * clear.r);
  model = make_hoffman_preetham_model(at_turbidity(3.0, p));
  model->prepare(conditions(0.0, 30.0));
  const Rgb hazy = model->sky_radiance(view_dir(0, 0));
  EXPECT_GT(hazy.r / hazy.b, clear.r / clear.b);
}

TEST(HoffmanPreetham, BelowTheHorizonSeesTheSunlitGround) {
  AtmosphereParameters p;  // albedo 0.1
  auto model = make_hoffman_preetham_model(p);
  model->prepare(conditions(1.0, 30.0));
  // Straight down from 1 m: L0 Fex + Lin with L0 = albedo / pi * E_sun * cos(theta_s) (Lambert).
  const double E = hand_green(3.0, 30 * model_test::kDeg, 0.0, 0.0).sun;
  const Rgb down = model->sky_radiance(view_dir(180, 0));
  const SegmentLight seg = model->segment(view_dir(180, 0), 1.0);
  const double ground = (down.g - seg.inscatter.g) / seg.transmittance.g;
  EXPECT_NEAR(ground, 0.1 / kPi * E * std::cos(30 * model_test::kDeg), 1e-4 * ground);
  // Between the horizontal and the geometric horizon of an elevated observer: the horizontal sky.
  model->prepare(conditions(10e3, 30.0));
  const double horizontal_dome_m = hoffman_preetham_dome_distance_m(0.0, p.ground_radius_m, 8000.0);
  EXPECT_EQ(model->sky_radiance(view_dir(91, 0)), model->segment(view_dir(91, 0), horizontal_dome_m).inscatter);
}

TEST(HoffmanPreetham, SunBelowTheHorizonGivesABlackSky) {
  auto model = make_hoffman_preetham_model(AtmosphereParameters{});
  model->prepare(conditions(0.0, 95.0));
  EXPECT_EQ(model->sky_radiance(view_dir(60, 0)), Rgb{0.0f});
}

TEST(HoffmanPreetham, FiniteAndNonNegativeAtTheHardCases) {
  auto model = make_hoffman_preetham_model(AtmosphereParameters{});
  for (double T : {1.0, 3.0, 10.0})
    for (double alt : {0.0, 30e3})
      for (double sun : {0.0, 45.0, 89.99, 90.0, 90.01, 100.0, 180.0}) {
        model = make_hoffman_preetham_model(at_turbidity(T));
        const SkyConditions c = conditions(alt, sun);
        ASSERT_FALSE(model->refuse(c).has_value());
        model->prepare(c);
        for (const glm::dvec3& v : model_test::hard_views(sun)) {
          EXPECT_TRUE(finite_non_negative(model->sky_radiance(v))) << T << " " << alt << " " << sun;
          for (double d : {0.0, 1e-3, 1.0, 600e3, std::numeric_limits<double>::infinity(), std::nan("")}) {
            const SegmentLight s = model->segment(v, d);
            EXPECT_TRUE(finite_non_negative(s.transmittance) && finite_non_negative(s.inscatter));
            EXPECT_LE(s.transmittance.r, 1.0f);
          }
        }
      }
}

TEST(HoffmanPreetham, RefusesTurbidityBelowOneAndRebuildsOnlyOnChange) {
  auto model = make_hoffman_preetham_model(AtmosphereParameters{});
  EXPECT_TRUE(make_hoffman_preetham_model(at_turbidity(0.9))->refuse(conditions(0.0, 30.0)).has_value());
  EXPECT_TRUE(model->prepare(conditions(0.0, 30.0)));
  EXPECT_FALSE(model->prepare(conditions(0.0, 30.0)));
  EXPECT_TRUE(model->prepare(conditions(0.0, 31.0)));
  EXPECT_EQ(model->rebuild_count(), 2u);
}

}  // namespace
}  // namespace skyrender
