// Nielsen 2003: the spherical optical lengths against an independent quadrature and the analytic
// vertical and horizontal limits, the modified Rayleigh phase's normalisation, the sun recovered
// from the model against Beer's law, the sky table against the direct path, and the hard cases.
#include "core/sky/analytic/nielsen_model.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/sky/analytic/exponential_optical_depth.h"
#include "core/sky/analytic/hoffman_preetham_model.h"
#include "core/sky/analytic/phase_functions.h"
#include "core/sky/analytic/rgb_wavelengths.h"
#include "core/sky/analytic/scattering_coefficients.h"
#include "core/sky/analytic/spherical_optical_length.h"
#include "model_test_support.h"

namespace skyrender {
namespace {

using model_test::at_turbidity;
using model_test::conditions;
using model_test::finite_non_negative;
using model_test::kDeg;
using model_test::view_dir;
constexpr double R = 6360e3, Rt = 6420e3, HR = 8000.0, HM = 1200.0;

// Midpoint quadrature of exp(-z/H) along the spherical ray, 200000 steps: the independent solution.
double quadrature(double r0, double mu, double d, double H) {
  const int n = 200000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) * d / n;
    const double z = std::sqrt(x * x + 2 * r0 * mu * x + r0 * r0) - R;
    sum += std::exp(-z / H) * d / n;
  }
  return sum;
}

TEST(SphericalOpticalLength, MatchesQuadratureAndAnalyticLimits) {
  // Vertical from the ground to the top: H (1 - exp(-60 km / H)), exact (the altitude is linear).
  const OpticalLengths v = spherical_optical_lengths({R, R, 1.0}, Rt - R, HR, HM, 20e3, 32);
  EXPECT_NEAR(v.rayleigh_m, HR * (1 - std::exp(-60e3 / HR)), 1e-6 * HR);
  EXPECT_NEAR(v.mie_m, HM * (1 - std::exp(-60e3 / HM)), 1e-6 * HM);
  // Horizontal 1 mm at 2 km: exp(-z/H) * 1 mm.
  const OpticalLengths mm = spherical_optical_lengths({R, R + 2e3, 0.0}, 1e-3, HR, HM, 20e3, 32);
  EXPECT_NEAR(mm.mie_m, 1e-3 * std::exp(-2e3 / HM), 1e-12);
  EXPECT_EQ(spherical_optical_lengths({R, R, 0.0}, 0.0, HR, HM, 20e3, 32).rayleigh_m, 0.0);
  // Long grazing paths where the Earth's curvature matters (flat Earth is off by 40% here).
  struct Case { double h0, mu, d; };
  for (const Case c : {Case{30e3, 0.0, 600e3}, Case{10e3, -0.05, 120e3}, Case{0.0, 0.0, 300e3}, Case{5e3, 0.02, 250e3}}) {
    const OpticalLengths s = spherical_optical_lengths({R, R + c.h0, c.mu}, c.d, HR, HM, 20e3, 32);
    const double qR = quadrature(R + c.h0, c.mu, c.d, HR), qM = quadrature(R + c.h0, c.mu, c.d, HM);
    EXPECT_NEAR(s.rayleigh_m, qR, 0.005 * qR) << c.h0 << " " << c.mu;
    EXPECT_NEAR(s.mie_m, qM, 0.01 * qM) << c.h0 << " " << c.mu;
  }
  // Short paths: the flat-Earth closed form (Musgrave) within 0.1%.
  const double mu = -0.3, d = 5e3, h0 = 3e3;
  const OpticalLengths s = spherical_optical_lengths({R, R + h0, mu}, d, HR, HM, 20e3, 32);
  EXPECT_NEAR(s.mie_m, equivalent_path_linear_m(d, h0, h0 + mu * d, HM), 1e-3 * s.mie_m);
}

TEST(Nielsen, ModifiedRayleighPhaseIsNormalised) {
  double sum = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) sum += nielsen_rayleigh_phase_per_sr(-1.0 + (i + 0.5) * 2.0 / n) * 2.0 / n;
  EXPECT_NEAR(2 * kPi * sum, 1.0, 1e-9);
  // Flatter than Rayleigh's: forward/side ratio 1.5, not 2.
  EXPECT_NEAR(nielsen_rayleigh_phase_per_sr(1.0) / nielsen_rayleigh_phase_per_sr(0.0), 1.5, 1e-12);
}

TEST(Nielsen, AtSeaLevelShortPathsAttenuateLikeHoffmanPreetham) {
  auto n = make_nielsen_model(AtmosphereParameters{});
  auto hp = make_hoffman_preetham_model(AtmosphereParameters{});
  n->prepare(conditions(0.0, 40.0));
  hp->prepare(conditions(0.0, 40.0));
  const SegmentLight a = n->segment(view_dir(90, 30), 100.0), b = hp->segment(view_dir(90, 30), 100.0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.transmittance[c], b.transmittance[c], 1e-5);
  // And the air thins with altitude: the same 10 km horizontal path is clearer at 6 km.
  const SegmentLight low = n->segment(view_dir(90, 0), 10e3);
  n->prepare(conditions(6e3, 40.0));
  const SegmentLight high = n->segment(view_dir(90, 0), 10e3);
  EXPECT_GT(high.transmittance.b, low.transmittance.b);
  EXPECT_NEAR(-std::log(high.transmittance.g),
              rayleigh_beta_from_refractive_index_per_m(550.0) * 10e3 * std::exp(-6e3 / HR) +
                  mie_beta_from_turbidity_per_m(3.0, 550.0) * 10e3 * std::exp(-6e3 / HM),
              0.01 * -std::log(high.transmittance.g));
}

// E_sun recovered from a segment: Lin = ratio * E_sun * (1 - Fex). The segment is long enough for
// 1 - Fex to be resolved in float (the Rgb's precision).
double recovered_sun_green(const AtmosphereModel& m, const glm::dvec3& view, const glm::dvec3& sun, double d_m) {
  const SegmentLight s = m.segment(view, d_m);
  const double cos_t = glm::dot(view, sun);
  const double bR = rayleigh_beta_from_refractive_index_per_m(550.0), bM = mie_beta_from_turbidity_per_m(3.0, 550.0);
  const double ratio = (bR * nielsen_rayleigh_phase_per_sr(cos_t) + bM * henyey_greenstein_phase_per_sr(cos_t, 0.8)) / (bR + bM);
  return s.inscatter.g / (ratio * (1.0 - s.transmittance.g));
}

TEST(Nielsen, SunIsExtraterrestrialAtTheTopAndBeerLawBelow) {
  auto m = make_nielsen_model(AtmosphereParameters{});
  const double k_e0 = rgb_per_spectral_unit()[1] * extraterrestrial_irradiance_at_rgb_W_m2_nm()[1];
  m->prepare(conditions(60e3, 0.0));
  EXPECT_NEAR(recovered_sun_green(*m, view_dir(90, 0), {0, 0, 1}, 200e3), k_e0, 2e-3 * k_e0);
  // Sun at the zenith from the ground: the vertical column, exact.
  m->prepare(conditions(0.0, 0.0));
  const double tau = rayleigh_beta_from_refractive_index_per_m(550.0) * HR * (1 - std::exp(-60e3 / HR)) +
                     mie_beta_from_turbidity_per_m(3.0, 550.0) * HM;
  EXPECT_NEAR(recovered_sun_green(*m, view_dir(90, 0), {0, 0, 1}, 100.0), k_e0 * std::exp(-tau), 2e-3 * k_e0 * std::exp(-tau));
}

TEST(Nielsen, SunSetsLaterAtAltitude) {
  auto m = make_nielsen_model(AtmosphereParameters{});
  m->prepare(conditions(0.0, 93.0));
  EXPECT_EQ(m->sky_radiance(view_dir(60, 0)), Rgb{0.0f});
  m->prepare(conditions(30e3, 93.0));  // the horizon dips 5.6 deg at 30 km
  EXPECT_GT(luminance(m->sky_radiance(view_dir(60, 0))), 0.0f);
  m->prepare(conditions(30e3, 97.0));
  EXPECT_EQ(m->sky_radiance(view_dir(60, 0)), Rgb{0.0f});
}

TEST(Nielsen, SkyTableAgreesWithTheDirectPath) {
  auto m = make_nielsen_model(AtmosphereParameters{});
  for (double alt : {0.0, 12e3, 30e3}) {
    m->prepare(conditions(alt, 70.0));
    const double r0 = R + alt;
    const double mu_h = earth::mu_horizon(r0);
    for (double zen : {0.0, 30.0, 60.0, 80.0, 88.0, 89.5, 90.0}) {
      const glm::dvec3 v = view_dir(zen, 45);
      if (v.z < mu_h) continue;
      const double d = -r0 * v.z + std::sqrt(r0 * r0 * (v.z * v.z - 1) + Rt * Rt);
      const Rgb direct = m->segment(v, d).inscatter, table = m->sky_radiance(v);
      EXPECT_NEAR(table.b, direct.b, 0.01 * direct.b) << alt << " " << zen;
    }
    // Below the horizon: the ground is Lambertian, so the recovered ground radiance is the same
    // through two different paths.
    auto ground_of = [&](double zen) {
      const glm::dvec3 v = view_dir(zen, 10);
      const double disc = r0 * r0 * (v.z * v.z - 1) + R * R;
      const double d = -r0 * v.z - std::sqrt(std::max(0.0, disc));
      const SegmentLight s = m->segment(v, d);
      return (m->sky_radiance(v).g - s.inscatter.g) / s.transmittance.g;
    };
    if (alt > 0.0) {
      EXPECT_NEAR(ground_of(120.0), ground_of(180.0), 0.01 * ground_of(180.0)) << alt;
    }
  }
}

TEST(Nielsen, FiniteAndNonNegativeAtTheHardCases) {
  auto model = make_nielsen_model(AtmosphereParameters{});
  for (double T : {1.0, 3.0, 10.0})
    for (double alt : {0.0, 30e3, 60e3})
      for (double sun : {0.0, 45.0, 89.99, 90.0, 90.01, 95.0, 180.0}) {
        model = make_nielsen_model(at_turbidity(T));
        const SkyConditions c = conditions(alt, sun);
        ASSERT_FALSE(model->refuse(c).has_value());
        model->prepare(c);
        for (const glm::dvec3& v : model_test::hard_views(sun)) {
          EXPECT_TRUE(finite_non_negative(model->sky_radiance(v))) << T << " " << alt << " " << sun;
          for (double d : {0.0, 1e-3, 1.0, 600e3, std::numeric_limits<double>::infinity(), std::nan("")}) {
            const SegmentLight s = model->segment(v, d);
            EXPECT_TRUE(finite_non_negative(s.transmittance) && finite_non_negative(s.inscatter)) << d;
            EXPECT_LE(s.transmittance.g, 1.0f);
          }
        }
      }
  const SegmentLight zero = model->segment(view_dir(30, 0), 0.0);
  EXPECT_EQ(zero.transmittance, Rgb{1.0f});
  EXPECT_EQ(zero.inscatter, Rgb{0.0f});
  EXPECT_TRUE(make_nielsen_model(at_turbidity(0.5))->refuse(conditions(0.0, 30.0)).has_value());
  // Refused conditions prepared anyway still give finite numbers (turbidity clamped to 1).
  model = make_nielsen_model(at_turbidity(0.5));
  model->prepare(conditions(0.0, 30.0));
  EXPECT_TRUE(finite_non_negative(model->sky_radiance(view_dir(30, 0))));
}

}  // namespace
}  // namespace skyrender
