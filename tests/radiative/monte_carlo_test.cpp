// The independent check (label slow): the solver's spectral radiance against the Monte Carlo path
// tracer of the same atmosphere (monte_carlo.h) at a handful of directions, altitudes, sun angles
// and turbidities, sky and ground. The solver must agree within 3 standard errors of the tracer,
// the standard error floored at 0.5 % of the radiance: the resolution this test is built for (a
// 1.5 % discrepancy fails it), since 400 000 paths give 0.1-0.8 % depending on the view and the
// solver's own discretisation error, measured at up to ~0.5 % for T <= 6 (docs/reference-solver.md),
// is not statistical. Also: the tracer itself reproduces the exact
// single-scattering limit (max_events = 1), which checks the tracer against the solver's exact
// part before the full comparison is trusted.
#include "monte_carlo.h"

#include <algorithm>
#include <utility>
#include <vector>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include <gtest/gtest.h>

#include "core/common/math_constants.h"
#include "core/radiative/reference_solver.h"

namespace skyrender {
namespace {


struct Case {
  double turbidity, z_m, theta_s_deg, theta_deg, phi_deg;
};

const ReferenceSolver& solver(double T, int orders) {
  static std::map<std::pair<double, int>, std::unique_ptr<ReferenceSolver>> cache;
  auto& s = cache[{T, orders}];
  if (!s) {
    AtmosphereParameters p;
    p.turbidity = T;
    SolverSettings settings;
    settings.scattering_orders = orders;
    settings.cache_dir = SKYRENDER_TEST_TABLE_DIR;  // the suite's shared tables (tests/radiative/CMakeLists.txt)
    s = std::make_unique<ReferenceSolver>(Atmosphere(p), settings);
  }
  return *s;
}

// model_tolerance = 0: within 3 standard errors floored at 0.5 % (the file comment); > 0: within 3
// standard errors plus model_tolerance (a fraction) of the radiance.
void compare(const Case& c, int orders, std::uint64_t paths, double model_tolerance = 0.0) {
  const ReferenceSolver& s = solver(c.turbidity, orders);
  const Atmosphere& a = s.atmosphere();
  const double r = a.ground_radius_m() + c.z_m, th = c.theta_deg * kDegToRad, ts = c.theta_s_deg * kDegToRad;
  const double mu = std::cos(th), mu_s = std::cos(ts);
  const double nu = mu * mu_s + std::sin(th) * std::sin(ts) * std::cos(c.phi_deg * kDegToRad);
  const Spectrum L = s.sky_radiance(r, mu, mu_s, nu);
  for (std::size_t band : {4u, 19u, 34u}) {  // 400, 550, 700 nm
    const testing::MonteCarloEstimate e =
        testing::monte_carlo_radiance(a, r, mu, mu_s, nu, band, paths, 17, orders == 0 ? 100000 : orders);
    std::printf("T %4.1f z %5.0f sun %4.1f view %5.1f/%5.1f %3.0f nm: solver %.5e  MC %.5e +- %.2f %%  (%+.2f sigma)\n",
                c.turbidity, c.z_m, c.theta_s_deg, c.theta_deg, c.phi_deg, wavelength_nm(band), L[band], e.mean,
                100.0 * e.standard_error / e.mean, (L[band] - e.mean) / e.standard_error);
    const double tolerance = model_tolerance > 0.0 ? 3.0 * e.standard_error + model_tolerance * e.mean
                                                   : 3.0 * std::max(e.standard_error, 0.005 * e.mean);
    EXPECT_NEAR(L[band], e.mean, tolerance)
        << "T " << c.turbidity << " z " << c.z_m << " sun " << c.theta_s_deg << " view " << c.theta_deg << "/" << c.phi_deg
        << " band " << band;
  }
}

// The tracer's Cornette-Shanks sampler (rejection from Henyey-Greenstein) against the phase
// function: 4 million cosines in 100 bins of cos(theta) plus the forward peak's bins in theta,
// each count within 4 standard deviations (Poisson) of the phase function's integral over the bin,
// and chi^2 over the 100 bins below its 99.9 % point for 99 degrees of freedom (148.2).
TEST(MonteCarlo, CornetteShanksSamplerFollowsThePhaseFunction) {
  const Atmosphere a{AtmosphereParameters{}};
  const double g = a.parameters().aerosol_g;
  constexpr std::size_t kSamples = 4000000;
  const std::vector<double> c = testing::cornette_shanks_cosines(g, kSamples, 3);
  // Expected count in [c0, c1]: N * 2 pi * integral of P over it (midpoint rule, 2000 pieces).
  auto expected = [&](double c0, double c1) {
    double e = 0.0;
    for (int k = 0; k < 2000; ++k) e += a.aerosol_phase(c0 + (c1 - c0) * (k + 0.5) / 2000) * (c1 - c0) / 2000;
    return 2.0 * kPi * e * static_cast<double>(kSamples);
  };
  auto count = [&](double c0, double c1) {
    return static_cast<double>(std::count_if(c.begin(), c.end(), [&](double v) { return v > c0 && v <= c1; }));
  };
  double chi2 = 0.0;
  for (int b = 0; b < 100; ++b) {
    const double c0 = -1.0 + 0.02 * b, c1 = c0 + 0.02;
    const double n = count(b == 0 ? -2.0 : c0, c1), e = expected(c0, c1);
    chi2 += (n - e) * (n - e) / e;
    EXPECT_NEAR(n, e, 4.0 * std::sqrt(e)) << "cos bin " << b;
  }
  EXPECT_LT(chi2, 148.2);
  for (auto [t0_deg, t1_deg] : {std::pair{0.0, 1.0}, {1.0, 2.0}, {2.0, 5.0}, {5.0, 10.0}, {10.0, 20.0}}) {
    const double c0 = std::cos(t1_deg * kDegToRad), c1 = std::cos(t0_deg * kDegToRad), e = expected(c0, c1);
    EXPECT_NEAR(count(c0, c1), e, 4.0 * std::sqrt(e)) << t0_deg << "-" << t1_deg << " deg";
  }
}

TEST(MonteCarlo, SingleScatteringLimitAgreesWithTheExactSolverPart) {
  for (const Case c : {Case{3, 0, 60, 45, 180}, Case{10, 0, 45, 80, 90}, Case{6, 30000, 93, 91, 0}}) compare(c, 1, 400000);
}

TEST(MonteCarlo, AllOrdersAgreeWithTheSolver) {
  for (const Case c : {Case{3, 0, 60, 0, 0}, Case{3, 0, 60, 45, 180}, Case{3, 0, 60, 100, 0}, Case{6, 0, 70, 60, 120},
                       Case{2, 6000, 80, 85, 0}, Case{6, 30000, 30, 60, 90}, Case{1.5, 0, 20, 30, 0}})
    compare(c, 0, 400000);
}

// Turbidity 10, the thickest haze, where multiple scattering is ~90 % of the sky radiance at 400 nm:
// 1 M paths (standard error 0.2-0.35 %), tolerance 3 standard errors plus a model tolerance of 1 %
// of the radiance, the solver's measured discretisation error there (docs/reference-solver.md,
// "Accuracy": up to -1.2 % near the horizon, shrinking as the tables are refined). Until solver
// version 2 this failed by +2 % (Simpson's rule on too long internal ray intervals, and A_M
// interpolated linearly across the aureole's steep tail).
TEST(MonteCarlo, TurbidityTenAgreesWithTheSolver) {
  for (const Case c : {Case{10, 0, 45, 30, 180}, Case{10, 0, 45, 80, 90}}) compare(c, 0, 1000000, 0.01);
}

}  // namespace
}  // namespace skyrender
