// The Perez fit recovers known coefficients from synthetic sky maps (exactly without noise,
// within stated tolerances with 1 % noise) and keeps the sky finite at the horizon.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/common/error.h"
#include "core/bake/bake.h"
#include "core/bake/perez_fit.h"
#include "core/sky/perez_lut/sky_directions.h"
#include "core/bake/synthetic_sky_model.h"

namespace skyrender {
namespace {

constexpr double kDeg = kPi / 180.0;

// A sky map of known coefficients `k` at the thesis's 271 directions, for a ground observer.
std::vector<PerezSample> known_map(const PerezCoefficients& k, double zenith_value, double sun_zenith_rad, double noise,
                                   unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<PerezSample> out;
  for (const SkyDirection& d : make_sky_directions(DirectionSet::kThesis271, 0.0)) {
    const double c = gradation_cosine(HorizonMapping::kRemappedZenith, d.zenith_rad, 0.0);
    const double gamma = angle_to_sun_rad(to_sun_frame(d), sun_zenith_rad);
    const double v = perez_value(k, zenith_value, c, gamma, 1.0, sun_zenith_rad);
    out.push_back({c, gamma, v * (1.0 + noise * u(rng))});
  }
  return out;
}

// Preetham's luminance coefficients at T = 4 (a real clear sky's shape).
const PerezCoefficients kTruthY{0.1787 * 4 - 1.4630, -0.3554 * 4 + 0.4275, -0.0227 * 4 + 5.3251, 0.1206 * 4 - 2.5771,
                                -0.0670 * 4 + 0.3703};

TEST(PerezFit, RecoversKnownLuminanceCoefficientsWithoutNoise) {
  const auto samples = known_map(kTruthY, 5000.0, 45 * kDeg, 0.0, 1);
  const PerezFitProblem p{samples, 5000.0, 1.0, 45 * kDeg, PerezResidual::kRelative};
  const PerezFit fit = fit_perez(p, default_perez_starts(PerezResidual::kRelative));
  ASSERT_TRUE(fit.converged) << fit.message;
  EXPECT_NEAR(fit.coefficients.A, kTruthY.A, 1e-6);
  EXPECT_NEAR(fit.coefficients.B, kTruthY.B, 1e-6);
  EXPECT_NEAR(fit.coefficients.C, kTruthY.C, 1e-5);
  EXPECT_NEAR(fit.coefficients.D, kTruthY.D, 1e-6);
  EXPECT_NEAR(fit.coefficients.E, kTruthY.E, 1e-6);
}

// With 1 % multiplicative noise on 271 directions the fitted sky stays within 1 % RMS of the
// noise-free sky for every sun position and noise draw, and for a sun away from the zenith the
// coefficients come back within 5 % (E, the weakest-determined, within 0.03 absolute). With the sun
// near the zenith gamma ~ theta, and C exp(D gamma) and E cos^2 gamma are nearly collinear, so
// single coefficients are not identifiable there; only the sky is checked.
TEST(PerezFit, RecoversKnownLuminanceCoefficientsWithOnePercentNoise) {
  for (double sun_deg : {10.0, 45.0, 75.0}) {
    for (unsigned seed : {2u, 3u, 4u}) {
      const auto samples = known_map(kTruthY, 5000.0, sun_deg * kDeg, 0.01, seed);
      const PerezFitProblem p{samples, 5000.0, 1.0, sun_deg * kDeg, PerezResidual::kRelative};
      const PerezFit fit = fit_perez(p, default_perez_starts(PerezResidual::kRelative));
      ASSERT_TRUE(fit.converged) << fit.message;
      const PerezCoefficients& k = fit.coefficients;
      if (sun_deg > 30.0) {
      EXPECT_NEAR(k.A, kTruthY.A, 0.05 * std::abs(kTruthY.A)) << sun_deg;
      EXPECT_NEAR(k.B, kTruthY.B, 0.05 * std::abs(kTruthY.B)) << sun_deg;
      EXPECT_NEAR(k.C, kTruthY.C, 0.05 * std::abs(kTruthY.C)) << sun_deg;
      EXPECT_NEAR(k.D, kTruthY.D, 0.05 * std::abs(kTruthY.D)) << sun_deg;
      EXPECT_NEAR(k.E, kTruthY.E, 0.03) << sun_deg;
      }
      const auto clean = known_map(kTruthY, 5000.0, sun_deg * kDeg, 0.0, 1);
      double sq = 0.0;
      for (const PerezSample& s : clean) {
        const double r = perez_value(k, 5000.0, s.gradation_cosine, s.gamma_rad, 1.0, sun_deg * kDeg) / s.value - 1.0;
        sq += r * r;
      }
      EXPECT_LT(std::sqrt(sq / clean.size()), 0.01) << sun_deg;
    }
  }
}

TEST(PerezFit, RecoversChromaticityCoefficientsWithOnePercentNoise) {
  const PerezCoefficients truth{-0.0193 * 4 - 0.2592, -0.0665 * 4 + 0.0008, -0.0004 * 4 + 0.2125, -0.0641 * 4 - 0.8989,
                                -0.0033 * 4 + 0.0452};
  const auto samples = known_map(truth, 0.28, 30 * kDeg, 0.01, 7);
  const PerezFitProblem p{samples, 0.28, 1.0, 30 * kDeg, PerezResidual::kAbsolute};
  const PerezFit fit = fit_perez(p, default_perez_starts(PerezResidual::kAbsolute));
  ASSERT_TRUE(fit.converged) << fit.message;
  // The chromaticity coefficients are weakly determined (x varies by a few per cent over the sky),
  // so the test is on the sky they describe: within 0.002 of the noise-free x everywhere.
  for (const PerezSample& s : known_map(truth, 0.28, 30 * kDeg, 0.0, 1))
    EXPECT_NEAR(perez_value(fit.coefficients, 0.28, s.gradation_cosine, s.gamma_rad, 1.0, 30 * kDeg), s.value, 0.002);
}

TEST(PerezFit, StaysInsideTheFeasibleSet) {
  // A sky that wants a gradation term that goes negative: the fit must stop at the boundary.
  std::vector<PerezSample> samples;
  for (const SkyDirection& d : make_sky_directions(DirectionSet::kThesis271, 0.0)) {
    const double c = gradation_cosine(HorizonMapping::kRemappedZenith, d.zenith_rad, 0.0);
    samples.push_back({c, angle_to_sun_rad(to_sun_frame(d), 0.5), 1.0 + 50.0 * (1.0 - c)});
  }
  const PerezFitProblem p{samples, 1.0, 1.0, 0.5, PerezResidual::kRelative};
  const PerezFit fit = fit_perez(p, default_perez_starts(PerezResidual::kRelative));
  EXPECT_TRUE(perez_feasible(fit.coefficients, 1.0));
}

TEST(PerezFunction, FiniteAndPositiveAtAndBelowTheHorizonInsideTheBounds) {
  // Corners of the box, with A at its feasible minimum.
  for (double B : {kPerezLowerBounds[1], -1e-9, 0.0})
    for (double C : {kPerezLowerBounds[2], kPerezUpperBounds[2]})
      for (double D : {kPerezLowerBounds[3], 0.0})
        for (double E : {kPerezLowerBounds[4], kPerezUpperBounds[4]}) {
          const PerezCoefficients k = make_perez_feasible({-50.0, B, C, D, E}, 1.0);
          ASSERT_TRUE(perez_feasible(k, 1.0));
          const auto p = k.as_array();
          for (double zenith_deg : {0.0, 89.999, 90.0, 95.6, 180.0})
            for (double gamma : {0.0, 1.0, kPi}) {
              const double c = gradation_cosine(HorizonMapping::kRemappedZenith, zenith_deg * kDeg, 0.0977);
              const double f = perez_F(p.data(), c, gamma, std::cos(gamma));
              EXPECT_TRUE(std::isfinite(f) && f > 0.0) << B << " " << C << " " << D << " " << E << " " << zenith_deg;
            }
        }
}

TEST(HorizonMapping, PutsTheGeometricHorizonAtZero) {
  const double h = 30e3;
  const double dip = horizon_dip_rad(h);
  EXPECT_NEAR(dip / kDeg, 5.56, 0.01);  // earth.h: mu_horizon = -0.0977 at 30 km
  EXPECT_NEAR(std::cos(0.5 * kPi + dip), earth::mu_horizon(earth::kGroundRadius_m + h), 1e-12);
  const double horizon = 0.5 * kPi + dip;
  for (HorizonMapping m : {HorizonMapping::kRemappedZenith, HorizonMapping::kCosineOffset}) {
    EXPECT_NEAR(gradation_cosine(m, horizon, dip), kMinGradationCosine, 1e-9) << to_string(m);
    EXPECT_GT(gradation_cosine(m, 0.5 * kPi, dip), 0.05) << to_string(m);  // the horizontal is sky
  }
  EXPECT_DOUBLE_EQ(gradation_cosine(HorizonMapping::kRemappedZenith, 0.0, dip), 1.0);
  EXPECT_NEAR(remapped_zenith_rad(true_zenith_rad(1.234, dip), dip), 1.234, 1e-15);
}

TEST(FitSkyMap, RecoversTheSyntheticSkyAndReportsItsError) {
  auto model = make_synthetic_sky_model(4.0, 0.0);
  const SkyConditions cond{12e3, 60 * kDeg};
  const SkyMap map = simulate_sky_map(*model, cond, DirectionSet::kDense, HorizonMapping::kRemappedZenith);
  const LutCell cell = fit_sky_map(map, nullptr, "test");
  const SyntheticSkyTruth truth = synthetic_sky_truth(4.0, cond);
  EXPECT_NEAR(cell.zenith_Y_cd_m2, truth.zenith.Y, 1e-5 * truth.zenith.Y);
  EXPECT_NEAR(cell.perez[kChannelY].A, truth.perez[0].A, 1e-3);
  EXPECT_NEAR(cell.perez[kChannelY].D, truth.perez[0].D, 1e-3);
  // The source passes through float RGB: ~1e-7 relative.
  EXPECT_LT(cell.fit.max_rel_Y, 1e-5);
  EXPECT_LT(cell.fit.max_abs_dx, 1e-5);
  EXPECT_TRUE(cell.fit.converged);
}

TEST(FitSkyMap, NoisyMapReportsAnRmsErrorNearTheNoise) {
  auto model = make_synthetic_sky_model(3.0, 0.01);
  const SkyMap map =
      simulate_sky_map(*model, {0.0, 30 * kDeg}, DirectionSet::kThesis271, HorizonMapping::kRemappedZenith);
  const LutCell cell = fit_sky_map(map, nullptr, "test");
  // Uniform noise in [-1 %, 1 %] has an RMS of 1/sqrt(3) %. The fit takes V_zenith from the
  // (noisy) zenith sample, which scales the whole fitted sky by that sample's error e_z; the fit's
  // other five coefficients absorb part of that scale. So the RMS lies between the noise floor
  // (0.577 % sqrt(1 - 5/271), less 10 % for the draw) and sqrt(0.577 %^2 + e_z^2) (plus 10 %).
  const double noise_rms = 0.01 / std::sqrt(3.0);
  const double e_z = cell.zenith_Y_cd_m2 / synthetic_sky_truth(3.0, {0.0, 30 * kDeg}).zenith.Y - 1.0;
  EXPECT_GT(cell.fit.rms_rel_Y, 0.9 * noise_rms * std::sqrt(1.0 - 5.0 / 271.0));
  EXPECT_LT(cell.fit.rms_rel_Y, 1.1 * std::sqrt(noise_rms * noise_rms + e_z * e_z));
  EXPECT_LT(cell.fit.max_rel_Y, 0.03);
}

TEST(FitSkyMap, ANonConvergingFitIsAnErrorNamingTheCell) {
  auto model = make_synthetic_sky_model(3.0, 0.0);
  SkyMap map = simulate_sky_map(*model, {0.0, 30 * kDeg}, DirectionSet::kThesis271, HorizonMapping::kRemappedZenith);
  for (PerezSample& s : map.x) s.value = std::nan("");  // a broken simulation
  try {
    fit_sky_map(map, nullptr, cell_name(6000, 3, 45));
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("h=6000 m, T=3, sun zenith=45 deg"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("of x did not converge"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skyrender
