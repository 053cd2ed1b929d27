// The reference atmosphere against the sanity figures of docs/spec/reference-atmosphere.md, the published
// US Standard Atmosphere 1976 densities, and independent quadratures of optical depth.
#include "core/atmosphere/atmosphere.h"

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include <tbb/parallel_for.h>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/common/math_constants.h"

namespace skyrender {
namespace {

std::size_t index_of(double lambda_nm) { return static_cast<std::size_t>((lambda_nm - kLambdaMin_nm) / kLambdaStep_nm); }

AtmosphereParameters with_turbidity(double T) {
  AtmosphereParameters p;
  p.turbidity = T;
  return p;
}

// Vertical optical depth from the ground to the top, split by constituent through the columns.
TEST(Atmosphere, VerticalRayleighDepthsMatchTheSpec) {
  const Atmosphere a(with_turbidity(1.0));
  const double top = a.top_radius_m() - a.ground_radius_m();
  const Spectrum tau = a.optical_depth(a.ground_radius_m(), 1.0, top);
  const OpticalColumns c = a.columns(a.ground_radius_m(), 1.0, top);
  auto rayleigh = [&](double l) { return a.rayleigh_scattering_ground()[index_of(l)] * c.molecular_m; };
  // The spec's figures integrate exp(-z/8 km) to infinity; the 60 km top removes e^-7.5 = 5.5e-4 of them.
  // Undo that truncation and compare with the printed figures to half a unit of their last digit.
  const double untruncated = 1.0 / (1.0 - std::exp(-7.5));
  EXPECT_NEAR(rayleigh(550) * untruncated, 0.10846, 0.000005);
  EXPECT_NEAR(rayleigh(400) * untruncated, 0.38769, 0.000005);
  EXPECT_NEAR(rayleigh(700) * untruncated, 0.04134, 0.000005);
  EXPECT_NEAR(c.molecular_m, 8000.0 * (1.0 - std::exp(-7.5)), 1e-6);
  // Turbidity 1 has no aerosols: the total is Rayleigh plus ozone.
  EXPECT_NEAR(tau[index_of(550)], rayleigh(550) + a.ozone_absorption_peak()[index_of(550)] * c.ozone_m, 1e-12);
}

TEST(Atmosphere, OzoneColumnMatchesTheSpec) {
  const Atmosphere a(with_turbidity(3.0));
  const OpticalColumns c = a.columns(a.ground_radius_m(), 1.0, a.top_radius_m() - a.ground_radius_m());
  EXPECT_NEAR(c.ozone_m, 15000.0, 1e-6);  // the tent's area
  EXPECT_NEAR(a.ozone_absorption_peak()[index_of(600)] * c.ozone_m, 0.0405, 0.00005);
  EXPECT_NEAR(a.ozone_absorption_peak()[index_of(550)] * c.ozone_m, 0.02821, 0.000005);
}

TEST(Atmosphere, AerosolDepthFollowsTurbidityAndAngstrom) {
  const Atmosphere a(with_turbidity(4.0));
  const OpticalColumns c = a.columns(a.ground_radius_m(), 1.0, a.top_radius_m() - a.ground_radius_m());
  const double tau550 = a.aerosol_extinction_ground()[index_of(550)] * c.aerosol_m;
  EXPECT_NEAR(tau550, 3.0 * 0.10846, 1e-5);
  const double tau400 = a.aerosol_extinction_ground()[index_of(400)] * c.aerosol_m;
  EXPECT_NEAR(tau400 / tau550, std::pow(400.0 / 550.0, -1.3), 1e-12);
  EXPECT_NEAR(a.aerosol_scattering(0.0)[10] / a.aerosol_extinction(0.0)[10], 0.9, 1e-15);
}

TEST(Atmosphere, ZenithTransmittanceAtTurbidity2MatchesTheSpec) {
  const Atmosphere a(with_turbidity(2.0));
  const double exact = a.transmittance(a.ground_radius_m(), 1.0, 60e3)[index_of(550)];
  EXPECT_NEAR(exact, 0.7826, 0.0001);
  EXPECT_NEAR(a.transmittance_to_top(a.ground_radius_m(), 1.0)[index_of(550)], exact, 1e-9);
}

// A horizontal ray from the ground crosses ~900 km of air: compare the split Gauss-Legendre rule
// with a plain trapezoid rule on a 1 m grid (an independent, slow quadrature).
TEST(Atmosphere, HorizontalRayOpticalDepthMatchesIndependentQuadrature) {
  for (double z0 : {0.0, 5000.0, 30000.0}) {
    const Atmosphere a(with_turbidity(6.0));
    const double r = a.ground_radius_m() + z0;
    const double d = a.distance_to_top_m(r, 0.0);
    const OpticalColumns c = a.columns(r, 0.0, d);
    const int n = static_cast<int>(d);
    const double h = d / n;
    double m = 0, ae = 0, o = 0;
    for (int i = 0; i <= n; ++i) {
      const double t = i * h, w = (i == 0 || i == n) ? 0.5 * h : h;
      const double z = std::sqrt(t * t + r * r) - a.ground_radius_m();
      m += w * a.molecular_density(z);
      ae += w * a.aerosol_density(z);
      o += w * a.ozone_density(z);
    }
    EXPECT_NEAR(c.molecular_m / m, 1.0, 1e-7) << z0;
    EXPECT_NEAR(c.aerosol_m / ae, 1.0, 1e-7) << z0;
    EXPECT_NEAR(c.ozone_m / o, 1.0, 1e-6) << z0;
  }
}

// Along a downward ray that grazes 200 m above the ground: the column of [0, d1 + d2] is the sum
// of [0, d1] and of [d1, d1 + d2] started from the point at d1, and the reversed ray gives the same.
TEST(Atmosphere, OpticalDepthIsAdditiveAndSymmetric) {
  const Atmosphere a(with_turbidity(3.0));
  const double r = a.ground_radius_m() + 20e3;
  const double p = a.ground_radius_m() + 200.0;           // impact parameter
  const double mu = -std::sqrt(1.0 - (p / r) * (p / r));  // grazes at 200 m
  const double d1 = 350e3, d2 = 400e3;
  const Spectrum whole = a.optical_depth(r, mu, d1 + d2);
  // The point at d1 and its direction cosine there.
  const double r1 = std::sqrt(d1 * d1 + 2 * r * mu * d1 + r * r);
  const double mu1 = (r * mu + d1) / r1;
  const Spectrum sum = a.optical_depth(r, mu, d1) + a.optical_depth(r1, mu1, d2);
  // Reversed: from the far end back along the ray.
  const double r2 = std::sqrt((d1 + d2) * (d1 + d2) + 2 * r * mu * (d1 + d2) + r * r);
  const double mu2 = -(r * mu + d1 + d2) / r2;
  const Spectrum reversed = a.optical_depth(r2, mu2, d1 + d2);
  for (std::size_t i = 0; i < kSpectrumSamples; i += 7) {
    EXPECT_NEAR(sum[i] / whole[i], 1.0, 1e-9);
    EXPECT_NEAR(reversed[i] / whole[i], 1.0, 1e-9);
  }
}

// The table of columns against the exact quadrature over the directions that see the sky,
// including the grazing ones, at T = 10 (the worst: aerosols are the thinnest layer). Stated
// accuracy: transmittance within 5e-4 absolute everywhere; optical depth within 0.1 % relative
// (of max(tau, 0.01)) from altitudes up to 12 km, within 1.5 % above (rays whose perigee grazes the
// 40 km top of the ozone tent, where the ozone column has a kink in mu).
TEST(Atmosphere, TransmittanceTableMatchesExactQuadrature) {
  const Atmosphere a(with_turbidity(10.0));
  double worst_tau_low = 0.0, worst_tau_high = 0.0, worst_abs = 0.0;
  for (double z : {0.0, 150.0, 1000.0, 3000.0, 12000.0, 30000.0, 59000.0}) {
    const double r = a.ground_radius_m() + z;
    for (int k = 0; k <= 400; ++k) {
      const double mu = -0.2 + 1.2 * k / 400.0;
      if (a.ray_hits_ground(r, mu)) {
        EXPECT_EQ(a.transmittance_to_top(r, mu)[20], 0.0);
        continue;
      }
      const Spectrum tau = a.optical_depth(r, mu, a.distance_to_top_m(r, mu));
      const Spectrum table = a.transmittance_to_top(r, mu);
      for (std::size_t i = 0; i < kSpectrumSamples; i += 4) {
        const double e = std::abs(-std::log(table[i]) - tau[i]) / std::max(tau[i], 0.01);
        (z <= 12000.0 ? worst_tau_low : worst_tau_high) = std::max(z <= 12000.0 ? worst_tau_low : worst_tau_high, e);
        worst_abs = std::max(worst_abs, std::abs(table[i] - std::exp(-tau[i])));
      }
    }
  }
  EXPECT_LT(worst_tau_low, 1e-3);
  EXPECT_LT(worst_tau_high, 1.5e-2);
  EXPECT_LT(worst_abs, 5e-4);
  std::printf("transmittance table (T=10): optical depth error %.2e (z <= 12 km), %.2e (above); transmittance %.2e\n",
              worst_tau_low, worst_tau_high, worst_abs);
}

TEST(Atmosphere, PhaseFunctionsAreNormalised) {
  const Atmosphere a(with_turbidity(3.0));
  // integral over the sphere = 2 pi * integral over cos in [-1, 1]; Simpson on 20001 points.
  const int n = 20000;
  double sr = 0, sa = 0;
  for (int i = 0; i <= n; ++i) {
    const double c = -1.0 + 2.0 * i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sr += w * Atmosphere::rayleigh_phase(c);
    sa += w * a.aerosol_phase(c);
  }
  const double k = 2.0 * kPi * (2.0 / n) / 3.0;
  EXPECT_NEAR(sr * k, 1.0, 1e-9);
  EXPECT_NEAR(sa * k, 1.0, 1e-6);
  EXPECT_GT(a.aerosol_phase(1.0), 50.0 * a.aerosol_phase(-1.0));  // strongly forward (g = 0.8)
}

// US Standard Atmosphere 1976, Table I (geometric altitude): density / sea-level density.
TEST(Atmosphere, Us1976ProfileMatchesPublishedDensities) {
  AtmosphereParameters p;
  p.molecular_profile = MolecularProfile::kUs1976;
  const Atmosphere a(p);
  const double rho0 = 1.2250;
  EXPECT_NEAR(a.molecular_density(10000.0), 0.41351 / rho0, 0.002 * 0.41351 / rho0);
  EXPECT_NEAR(a.molecular_density(20000.0), 0.088910 / rho0, 0.002 * 0.088910 / rho0);
  EXPECT_NEAR(a.molecular_density(30000.0), 0.018410 / rho0, 0.002 * 0.018410 / rho0);
  EXPECT_NEAR(a.molecular_density(50000.0), 1.0269e-3 / rho0, 0.002 * 1.0269e-3 / rho0);
  // Its vertical Rayleigh depth at 550 nm: the US 1976 column is ~8.4 km of sea-level air.
  const OpticalColumns c = a.columns(a.ground_radius_m(), 1.0, 60e3);
  EXPECT_GT(c.molecular_m, 8000.0);
  EXPECT_LT(c.molecular_m, 8800.0);
}

TEST(Atmosphere, WithTurbidityOnlyChangesAerosols) {
  const Atmosphere a(with_turbidity(2.0));
  const Atmosphere b = a.with_turbidity(8.0);
  const Atmosphere fresh(with_turbidity(8.0));
  EXPECT_EQ(&a.column_table(), &b.column_table());
  EXPECT_EQ(b.aerosol_extinction(0.0), fresh.aerosol_extinction(0.0));
  EXPECT_EQ(b.rayleigh_scattering(0.0), a.rayleigh_scattering(0.0));
  EXPECT_THROW(a.with_turbidity(0.5), InputError);
}

// The table of columns computes a row when first read (optical_column_table.h): read from many
// threads at once, in another order, it gives the bits of a table read row after row from one
// thread; and it outlives the Atmosphere that created it (a copy holds it: under the sanitizers a
// row computed through a dangling Atmosphere is a use after free).
TEST(Atmosphere, ColumnTableReadConcurrentlyGivesTheSameBits) {
  std::vector<std::pair<double, double>> at;
  for (int i = 0; i <= 40; ++i)
    for (int k = 0; k <= 60; ++k) at.emplace_back(AtmosphereParameters{}.ground_radius_m + 100e3 * (i / 40.0) * (i / 40.0), -0.3 + 1.3 * k / 60.0);
  const Atmosphere serial(with_turbidity(3.0));
  std::vector<OpticalColumns> expected;
  for (const auto& [r, mu] : at) expected.push_back(serial.column_table().to_top(r, mu));

  auto creator = std::make_unique<Atmosphere>(with_turbidity(3.0));  // on the heap: freed memory, which the sanitizers see
  const Atmosphere copy = creator->with_turbidity(5.0);
  creator.reset();
  std::vector<OpticalColumns> got(at.size());
  tbb::parallel_for(std::size_t{0}, at.size(), [&](std::size_t n) {
    const std::size_t idx = at.size() - 1 - (n * 7919) % at.size();  // a scattered order (7919 is prime to the count)
    got[idx] = copy.column_table().to_top(at[idx].first, at[idx].second);
  });
  for (std::size_t n = 0; n < at.size(); ++n) {
    EXPECT_EQ(got[n].molecular_m, expected[n].molecular_m) << n;
    EXPECT_EQ(got[n].aerosol_m, expected[n].aerosol_m) << n;
    EXPECT_EQ(got[n].ozone_m, expected[n].ozone_m) << n;
  }
}

TEST(Atmosphere, BadParametersThrowInputError) {
  AtmosphereParameters p;
  p.turbidity = 0.9;
  EXPECT_THROW(Atmosphere{p}, InputError);
  p = {};
  p.top_radius_m = p.ground_radius_m;
  EXPECT_THROW(Atmosphere{p}, InputError);
}

TEST(Atmosphere, ZeroLengthAndBoundaryRaysAreFinite) {
  const Atmosphere a(with_turbidity(10.0));
  EXPECT_EQ(a.optical_depth(a.ground_radius_m(), 0.3, 0.0)[0], 0.0);
  for (double mu : {-1.0, -1e-9, 0.0, 1e-9, 1.0}) {
    for (double z : {0.0, 30000.0, 60000.0}) {
      const Spectrum t = a.transmittance_to_top(a.ground_radius_m() + z, mu);
      for (double v : t.v) EXPECT_TRUE(std::isfinite(v) && v >= 0.0 && v <= 1.0);
    }
  }
}

}  // namespace
}  // namespace skyrender
