// The conventions every RGB model shares: the radiometric -> Rgb scaling, the phase functions,
// Preetham's scattering coefficients and his Appendix 1 sun.
#include <cmath>

#include <gtest/gtest.h>

#include "core/common/earth.h"
#include "core/sky/analytic/beer_lambert.h"
#include "core/sky/analytic/exponential_optical_depth.h"
#include "core/sky/analytic/phase_functions.h"
#include "core/sky/analytic/preetham_sunlight.h"
#include "core/sky/analytic/rgb_wavelengths.h"
#include "core/sky/analytic/scattering_coefficients.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {


TEST(RgbConvention, UnattenuatedSunMapsToItsExactRgb) {
  const Rgb expected = spectrum_to_rgb(solar_irradiance_W_m2_nm());
  ChannelValues e{};
  for (std::size_t c = 0; c < 3; ++c) e[c] = sample_at(solar_irradiance_W_m2_nm(), kRgbWavelengths_nm[c]);
  const Rgb got = spectral_radiance_to_rgb(e);
  EXPECT_NEAR(got.r, expected.r, 1e-5 * std::abs(expected.r));
  EXPECT_NEAR(got.g, expected.g, 1e-5 * std::abs(expected.g));
  EXPECT_NEAR(got.b, expected.b, 1e-5 * std::abs(expected.b));
  // And the scale is linear: half the radiance, half the Rgb.
  const Rgb half = spectral_radiance_to_rgb({0.5 * e[0], 0.5 * e[1], 0.5 * e[2]});
  EXPECT_NEAR(half.g, 0.5f * expected.g, 1e-5 * std::abs(expected.g));
}

// Integral of a phase function over the sphere by the midpoint rule in cos(theta).
template <class F>
double sphere_integral(F p) {
  const int n = 200000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double mu = -1.0 + (i + 0.5) * 2.0 / n;
    sum += p(mu) * 2.0 / n;
  }
  return 2.0 * kPi * sum;
}

TEST(PhaseFunctions, AreNormalisedOverTheSphere) {
  EXPECT_NEAR(sphere_integral([](double mu) { return rayleigh_phase_per_sr(mu); }), 1.0, 1e-6);
  for (double g : {0.0, 0.5, 0.8, 0.9})
    EXPECT_NEAR(sphere_integral([g](double mu) { return henyey_greenstein_phase_per_sr(mu, g); }), 1.0, 1e-4) << g;
}

TEST(PhaseFunctions, HenyeyGreensteinHasAsymmetryG) {
  // The mean cosine of HG is g by construction: a check that the exponent is 1.5.
  const double g = 0.8;
  EXPECT_NEAR(sphere_integral([g](double mu) { return mu * henyey_greenstein_phase_per_sr(mu, g); }), g, 1e-4);
  EXPECT_TRUE(std::isfinite(henyey_greenstein_phase_per_sr(1.0, 0.999999)));
}

TEST(ScatteringCoefficients, RayleighFromRefractiveIndexMatchesThePrintedFormula) {
  // 8 pi^3 (n^2-1)^2 (6+3p) / (3 N lambda^4 (6-7p)), typed again here.
  const double n2m1 = 1.0003 * 1.0003 - 1.0, lambda = 550e-9;
  const double expected = 8.0 * kPi * kPi * kPi * n2m1 * n2m1 * (6.0 + 3.0 * 0.035) /
                          (3.0 * 2.545e25 * lambda * lambda * lambda * lambda * (6.0 - 7.0 * 0.035));
  EXPECT_NEAR(rayleigh_beta_from_refractive_index_per_m(550.0), expected, 1e-9 * expected);
  // An independent figure: the reference atmosphere's 1.24062e-6 * 0.55^-4 m^-1 (within 1%).
  EXPECT_NEAR(rayleigh_beta_from_refractive_index_per_m(550.0), 1.24062e-6 / std::pow(0.55, 4.0), 0.01 * 1.359e-5);
  // lambda^-4.
  EXPECT_NEAR(rayleigh_beta_from_refractive_index_per_m(440.0) / rayleigh_beta_from_refractive_index_per_m(550.0),
              std::pow(550.0 / 440.0, 4.0), 1e-9);
}

TEST(ScatteringCoefficients, MieFromTurbidityHasTheHazeOfTheTurbidityDefinition) {
  // Preetham's T = (t_m + t_h) / t_m: haze vertical optical depth (T - 1) tau_R. With a 1.2 km haze
  // scale height, the CGS reading of the formula gives that within 20% at every turbidity; the SI
  // reading would be 100 times larger.
  const double tau_R = rayleigh_beta_from_refractive_index_per_m(550.0) * 8000.0;
  for (double T : {2.0, 3.0, 6.0, 10.0}) {
    const double tau_M = mie_beta_from_turbidity_per_m(T, 550.0) * 1200.0;
    EXPECT_NEAR(tau_M / ((T - 1.0) * tau_R), 1.0, 0.2) << T;
  }
  // Junge v = 4: lambda^-2, times the ratio of the K factors.
  EXPECT_NEAR(mie_beta_from_turbidity_per_m(3.0, 440.0) / mie_beta_from_turbidity_per_m(3.0, 680.0),
              std::pow(680.0 / 440.0, 2.0) * mie_k_factor(440.0) / mie_k_factor(680.0), 1e-9);
  EXPECT_GT(mie_beta_from_turbidity_per_m(1.0, 550.0), 0.0);
}

TEST(PreethamSunlight, KastenAirMassLimits) {
  EXPECT_NEAR(kasten_air_mass(0.0), 1.0 / (1.0 + 0.15 * std::pow(93.885, -1.253)), 1e-12);
  // Plane-parallel 1/cos within 0.5% at 60 deg; about 36.5 at the horizon (Kasten 1966).
  EXPECT_NEAR(kasten_air_mass(kPi / 3.0), 2.0, 0.01);
  EXPECT_NEAR(kasten_air_mass(kPi / 2.0), 1.0 / (0.15 * std::pow(3.885, -1.253)), 1e-9);
  EXPECT_GT(kasten_air_mass(kPi / 2.0), 35.0);
  EXPECT_LT(kasten_air_mass(kPi / 2.0), 38.0);
  EXPECT_TRUE(std::isfinite(kasten_air_mass(kPi)));
}

TEST(PreethamSunlight, TransmittanceFollowsAppendixOne) {
  // At 550 nm, T = 2, sun at the zenith: Rayleigh 0.008735 * 0.55^-4.08, aerosol
  // (0.04608*2 - 0.04586) 0.55^-1.3, ozone 0.35 cm * sigma * Loschmidt.
  const double m = kasten_air_mass(0.0);
  const double tau = 0.008735 * std::pow(0.55, -4.08) + (0.04608 * 2.0 - 0.04586) * std::pow(0.55, -1.3) +
                     0.35 * sample_at(ozone_cross_section_m2(), 550.0) * 1e4 * 2.687e19;
  EXPECT_NEAR(preetham_sun_transmittance(2.0, 0.0, 550.0), std::exp(-m * tau), 1e-12);
  // Redder at low sun, darker when hazier, zero below the horizontal.
  EXPECT_GT(preetham_sun_transmittance(3.0, 1.4, 680.0), preetham_sun_transmittance(3.0, 1.4, 440.0));
  EXPECT_LT(preetham_sun_transmittance(6.0, 0.5, 550.0), preetham_sun_transmittance(2.0, 0.5, 550.0));
  EXPECT_EQ(preetham_sun_transmittance(3.0, kPi / 2.0 + 1e-6, 550.0), 0.0);
  EXPECT_GT(preetham_sun_transmittance(3.0, kPi / 2.0, 680.0), 0.0);
}

// The float per-pixel form against the double one over every depth a frame meets (1 mm of air to
// far beyond opaque): both parts within 1e-5 relative (fast_exp's bound), across the series switch.
TEST(BeerLambert, FloatFormMatchesTheDoubleForm) {
  for (double tau = 1e-9; tau < 80.0; tau *= 1.013) {
    const float tf = static_cast<float>(tau);
    const Extinction d = beer_lambert(static_cast<double>(tf));
    const ExtinctionF f = fast_beer_lambert(tf);
    EXPECT_NEAR(f.transmittance, d.transmittance, 1e-5 * d.transmittance + 1e-7) << tau;
    EXPECT_NEAR(f.scattered, d.scattered, 1e-5 * d.scattered) << tau;
  }
  EXPECT_EQ(fast_beer_lambert(0.0f).transmittance, 1.0f);
  EXPECT_EQ(fast_beer_lambert(NAN).scattered, 0.0f);
  EXPECT_EQ(fast_beer_lambert(200.0f).transmittance, 0.0f);
  EXPECT_EQ(fast_beer_lambert(INFINITY).scattered, 1.0f);
}

TEST(BeerLambert, ComplementIsAccurateForTinyAndLargeDepths) {
  // 1 mm of sea-level air: 1 - exp(-tau) = tau (1 - tau/2) to double precision.
  const double tau = 1.36e-8;
  EXPECT_NEAR(beer_lambert(tau).scattered, tau * (1 - tau / 2), 1e-22);
  // Continuous across the switch between the two forms.
  EXPECT_NEAR(beer_lambert(1e-2 * (1 - 1e-12)).scattered, beer_lambert(1e-2).scattered, 1e-14);
  for (double t : {0.0, 1e-9, 0.5, 3.0, 800.0}) {
    EXPECT_NEAR(beer_lambert(t).transmittance, std::exp(-t), 1e-15);
    EXPECT_NEAR(beer_lambert(t).transmittance + beer_lambert(t).scattered, 1.0, 1e-15);
  }
}

TEST(ExponentialPath, FactorIsExactAcrossItsBranchesAndHasTheHorizontalLimit) {
  // (1 - e^-a) / a against the expm1 form, on both sides of the series/exp switch and far out.
  for (double a : {-50.0, -1.0, -1.0001e-3, -0.9999e-3, -1e-7, 1e-7, 0.9999e-3, 1.0001e-3, 2.0, 300.0})
    EXPECT_NEAR(exponential_path_factor(a), -std::expm1(-a) / a, 1e-13 * std::abs(-std::expm1(-a) / a)) << a;
  EXPECT_EQ(exponential_path_factor(0.0), 1.0);
  // Horizontal path: s exp(-z0/H); a vertical climb of 60 km: H (e^-z0/H - e^-z1/H).
  EXPECT_NEAR(equivalent_path_linear_m(1e4, 2e3, 2e3, 1200.0), 1e4 * std::exp(-2e3 / 1200.0), 1e-9);
  EXPECT_NEAR(equivalent_path_linear_m(6e4, 0.0, 6e4, 8000.0), 8000.0 * (1 - std::exp(-7.5)), 1e-9);
  EXPECT_TRUE(std::isfinite(equivalent_path_linear_m(600e3, 30e3, -1e6, 1200.0)));
}

}  // namespace
}  // namespace skyrender
