// The Musgrave transparency against numeric quadrature, for altitude differences from 0 to 30 km.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sky/perez_lut/musgrave_transparency.h"

namespace skyrender {
namespace {

// (1 / (z2 - z1)) int_z1^z2 exp(-z/H) dz by composite 8-point Gauss-Legendre on 64 panels.
double quadrature_mean_density(double z1, double z2, double H) {
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const int panels = 64;
  const double h = (z2 - z1) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = z1 + (p + 0.5) * h;
    for (int i = 0; i < 4; ++i)
      sum += w[i] * (std::exp(-(mid - 0.5 * h * x[i]) / H) + std::exp(-(mid + 0.5 * h * x[i]) / H));
  }
  return 0.5 * sum / panels;  // = (h/2) sum / (z2 - z1)
}

TEST(MusgraveTransparency, MatchesQuadratureFromZeroTo30Km) {
  for (double H : {8000.0, 1200.0})
    for (double z1 : {0.0, 3000.0, 30000.0})
      for (double dz : {-30000.0, -5000.0, -1000.0, -1.0, -1e-6, 1e-6, 1e-3, 1.0, 999.0, 1001.0, 5000.0, 30000.0}) {
        const double z2 = z1 + dz;
        const double exact = quadrature_mean_density(z1, z2, H);
        const double ours = mean_exponential_density(z1, z2, H);
        EXPECT_NEAR(ours, exact, 1e-13 * exact + 1e-300) << "H=" << H << " z1=" << z1 << " dz=" << dz;
      }
}

TEST(MusgraveTransparency, ExactAndStableForTinyAltitudeDifferences) {
  // z2 - z1 = 0, 1e-9 km (1e-6 m) and 1e-12 m: the limit exp(-z1/H), to the last digits, with no
  // switch of formula.
  for (double H : {8000.0, 1200.0})
    for (double z1 : {0.0, 1234.5, 30000.0}) {
      const double limit = std::exp(-z1 / H);
      EXPECT_DOUBLE_EQ(mean_exponential_density(z1, z1, H), limit);
      for (double dz : {1e-6, -1e-6, 1e-12}) {
        // Taylor: <rho> = limit (1 - dz/(2H) + ...).
        const double taylor = limit * (1.0 - dz / (2.0 * H));
        EXPECT_NEAR(mean_exponential_density(z1, z1 + dz, H), taylor, 1e-15 * limit) << dz;
      }
    }
  // The naive form (exp(-z1/H) - exp(-z2/H)) H / dz loses every digit at 1e-12 m; ours does not.
  const double naive = (std::exp(-1000.0 / 8000.0) - std::exp(-(1000.0 + 1e-12) / 8000.0)) * 8000.0 / 1e-12;
  EXPECT_GT(std::abs(naive / std::exp(-1000.0 / 8000.0) - 1.0), 1e-4);
}

TEST(MusgraveTransparency, OpticalDepthIsLinearInLengthAndEps0) {
  const double tau = musgrave_optical_depth(1e-5, 10000.0, 0.0, 0.0, 8000.0);
  EXPECT_DOUBLE_EQ(tau, 1e-5 * 10000.0);  // at the ground, horizontal: eps0 d
  EXPECT_DOUBLE_EQ(musgrave_optical_depth(2e-5, 10000.0, 100.0, 900.0, 8000.0),
                   2.0 * musgrave_optical_depth(1e-5, 10000.0, 100.0, 900.0, 8000.0));
  // Symmetric in the ends: the mean density over [z1, z2] is that over [z2, z1].
  EXPECT_NEAR(mean_exponential_density(100.0, 9000.0, 8000.0), mean_exponential_density(9000.0, 100.0, 8000.0), 1e-15);
}

TEST(MeanOfExp, LimitsAndSeries) {
  EXPECT_EQ(mean_of_exp_over(0.0), 1.0);
  EXPECT_NEAR(mean_of_exp_over(1e-8), 1.0 - 0.5e-8, 1e-16);
  EXPECT_NEAR(mean_of_exp_over(50.0), 1.0 / 50.0, 1e-16);  // (1 - e^-50) / 50
  EXPECT_TRUE(std::isfinite(mean_of_exp_over(-30000.0 / 1200.0)));
}

}  // namespace
}  // namespace skyrender

namespace skyrender {
namespace {

TEST(MeanOfExp, FloatFormAgreesWithTheDoubleFormEverywhere) {
  // Across the switch at |u| = 0.1 and from 30 km below to 30 km above with H = 1.2 km (u = 25).
  for (double u = -25.0; u <= 25.0; u += 0.001) {
    const double exact = mean_of_exp_over(u);
    EXPECT_NEAR(mean_of_exp_over_f(static_cast<float>(u)), exact, 2e-6 * exact) << u;
  }
  for (float u : {0.0f, 1e-12f, -1e-12f, 0.0999999f, 0.1f, -0.1f})
    EXPECT_NEAR(mean_of_exp_over_f(u), mean_of_exp_over(u), 1e-6 * mean_of_exp_over(u)) << u;  // the stated bound
}

}  // namespace
}  // namespace skyrender
