// Convergence of the reference solver (label slow): the sky radiance changes by less than 0.5 %
// (luminance) when the tables are refined (every table axis doubled, the incoming quadrature
// made 1.5 times finer in each dimension) and when the orders are doubled (the converged answer,
// which ends in a geometric-tail estimate, against twice as many explicit orders and no tail).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/common/math_constants.h"
#include "core/radiative/reference_solver.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {


struct View {
  double z_m, theta_s_deg, theta_deg, phi_deg;
};
constexpr View kViews[] = {{0, 30, 0, 0},    {0, 30, 60, 180}, {0, 30, 85, 90},   {0, 70, 45, 0},  {0, 70, 88, 180},
                           {0, 70, 100, 0},  {6000, 50, 30, 90}, {6000, 50, 80, 0}, {6000, 50, 120, 180}};

double luminance_of(const ReferenceSolver& s, const View& v) {
  const double r = s.atmosphere().ground_radius_m() + v.z_m, th = v.theta_deg * kDegToRad, ts = v.theta_s_deg * kDegToRad;
  const double nu = std::cos(th) * std::cos(ts) + std::sin(th) * std::sin(ts) * std::cos(v.phi_deg * kDegToRad);
  return spectrum_to_xyz(s.sky_radiance(r, std::cos(th), std::cos(ts), nu)).Y;
}

// Solver version 2 failed here at the ground near the horizon (-0.67 % at 85 deg, -0.79 % at 88 deg):
// refining one axis at a time showed the ground segment of the incoming quadrature responsible, that of
// the coarse quadrature of orders >= 3 (3 Gauss-Legendre nodes on [-1, mu_horizon]), which version 5
// crowds toward the horizon with 4 nodes (docs/reference-solver.md, "Convergence"). Measured with
// version 5: every view within 0.33 % (+0.33 % at 25 deg from a sun at 70 deg, -0.30 % at 85 deg,
// -0.27 % at 88 deg, 6 km within 0.06 %). The refined tables take ~9 times the default's
// precomputation (~150 s of CPU).
TEST(ReferenceSolverConvergence, RefinedTablesChangeRadianceBelowHalfAPercent) {
  AtmosphereParameters p;
  p.turbidity = 3.0;
  const Atmosphere a(p);
  SolverSettings shared;
  shared.cache_dir = SKYRENDER_TEST_TABLE_DIR;  // the default tables: the suite's shared ones
  const ReferenceSolver base(a, shared);
  SolverSettings fine;
  TableSizes n;
  n.r *= 2;
  n.mu_s *= 2;
  n.mu *= 2;
  n.quad_up = n.quad_up * 3 / 2;
  n.quad_limb = n.quad_limb * 3 / 2;
  n.quad_down = n.quad_down * 3 / 2;
  n.quad_phi = n.quad_phi * 3 / 2;
  n.phi = n.quad_phi / 2 + 1;
  fine.table_sizes = n;
  const ReferenceSolver refined(a, fine);
  for (const View& v : kViews) {
    const double l0 = luminance_of(base, v), l1 = luminance_of(refined, v);
    std::printf("z %5.0f sun %2.0f view %5.1f/%5.1f: %.2f -> %.2f cd/m2 (%+.2f %%)\n", v.z_m, v.theta_s_deg, v.theta_deg,
                v.phi_deg, l0, l1, 100.0 * (l0 / l1 - 1.0));
    EXPECT_NEAR(l0 / l1, 1.0, 0.005) << v.z_m << " " << v.theta_s_deg << " " << v.theta_deg << " " << v.phi_deg;
  }
}

TEST(ReferenceSolverConvergence, DoubledOrdersChangeRadianceBelowHalfAPercent) {
  AtmosphereParameters p;
  p.turbidity = 6.0;
  const Atmosphere a(p);
  const ReferenceSolver converged(a, SolverSettings{});
  ASSERT_GT(converged.orders_computed(), 2);
  SolverSettings more;
  more.scattering_orders = 2 * converged.orders_computed();
  const ReferenceSolver doubled(a, more);
  for (const View& v : kViews) {
    const double l0 = luminance_of(converged, v), l1 = luminance_of(doubled, v);
    EXPECT_NEAR(l0 / l1, 1.0, 0.005) << v.z_m << " " << v.theta_s_deg << " " << v.theta_deg << " " << v.phi_deg;
  }
}

}  // namespace
}  // namespace skyrender
