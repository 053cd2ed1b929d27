// The reference solver against analytic limits, conservation, symmetry and its own consistency.
#include "core/common/math_constants.h"
#include "core/radiative/reference_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "core/common/atomic_file.h"
#include "core/radiative/multiple_scattering.h"
#include "core/radiative/table_cache.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

constexpr double kDeg = kPi / 180.0;

// nu of a view (zenith theta, azimuth phi from the sun's) with the sun at zenith theta_s.
double nu_of(double theta, double phi, double theta_s) {
  return std::cos(theta) * std::cos(theta_s) + std::sin(theta) * std::sin(theta_s) * std::cos(phi);
}

// Solvers shared by the tests of this binary, through the suite's table cache (each set of tables
// is precomputed once in the suite, whichever test or process needs it first). Tests of
// consistency rather than accuracy use coarser tables (scale 0.6) to stay fast. The tests of the
// precomputation itself (thread count, the disk cache) build theirs below.
const ReferenceSolver& solver(const AtmosphereParameters& p, int orders = 0, double scale = 1.0) {
  static std::map<std::string, std::unique_ptr<ReferenceSolver>> cache;
  const std::string key = scattering_cache_key(p, TableSizes::scaled(scale), orders);
  auto& s = cache[key];
  if (!s) {
    SolverSettings settings;
    settings.scattering_orders = orders;
    settings.resolution_scale = scale;
    settings.cache_dir = SKYRENDER_TEST_TABLE_DIR;
    s = std::make_unique<ReferenceSolver>(Atmosphere(p), settings);
  }
  return *s;
}

AtmosphereParameters reference(double T) {
  AtmosphereParameters p;
  p.turbidity = T;
  return p;
}

// An optically thin atmosphere (1e-4 of the reference's molecules, aerosols at T = 3, no ozone,
// black ground): every order beyond the first and all extinction vanish to ~1e-4, so
//   L = E_sun [beta_R(0) P_R(nu) N_R + beta_a,sca(0) P_M(nu) N_a] over the sunlit part of the ray,
// N the columns of relative density. The reference integral here is an independent fine trapezoid
// with the shadow tested at every point.
AtmosphereParameters thin() {
  AtmosphereParameters p;
  p.rayleigh_beta_1um_per_m *= 1e-4;
  p.turbidity = 3.0;
  p.ozone_column_du = 0.0;
  p.ground_albedo = 0.0;
  return p;
}

double thin_single_scattering(const Atmosphere& a, double r, double mu, double mu_s, double nu, std::size_t band) {
  const double d = a.distance_to_boundary_m(r, mu);
  const int n = 400000;
  const double h = d / n;
  double nr = 0.0, na = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = i * h, w = (i == 0 || i == n) ? 0.5 * h : h;
    const double rt = std::sqrt(t * t + 2 * r * mu * t + r * r);
    const double must = (r * mu_s + t * nu) / rt;
    if (a.ray_hits_ground(rt, must)) continue;  // in the Earth's shadow
    nr += w * a.molecular_density(rt - a.ground_radius_m());
    na += w * a.aerosol_density(rt - a.ground_radius_m());
  }
  const double esun = solar_irradiance_W_m2_nm()[band];
  return esun * (a.rayleigh_scattering_ground()[band] * Atmosphere::rayleigh_phase(nu) * nr +
                 a.aerosol_extinction_ground()[band] * a.aerosol_single_scattering_albedo() * a.aerosol_phase(nu) * na);
}

TEST(ReferenceSolver, ThinAtmosphereMatchesAnalyticSingleScattering) {
  const ReferenceSolver& s = solver(thin());
  const Atmosphere& a = s.atmosphere();
  struct Case {
    double z_m, theta_s_deg, theta_deg, phi_deg;
  };
  // Includes the horizon, a view towards the sun's aureole, and twilight from 30 km with part of
  // the ray in the Earth's shadow.
  for (const Case c : {Case{0, 30, 0, 0}, Case{0, 30, 60, 0}, Case{0, 30, 35, 0}, Case{0, 60, 89, 180},
                       Case{6000, 80, 70, 90}, Case{30000, 95, 92, 0}, Case{30000, 95, 80, 180}}) {
    const double r = a.ground_radius_m() + c.z_m, mu = std::cos(c.theta_deg * kDeg), mu_s = std::cos(c.theta_s_deg * kDeg);
    const double nu = nu_of(c.theta_deg * kDeg, c.phi_deg * kDeg, c.theta_s_deg * kDeg);
    const Spectrum L = s.sky_radiance(r, mu, mu_s, nu);
    for (std::size_t band : {4u, 19u, 40u}) {
      const double expected = thin_single_scattering(a, r, mu, mu_s, nu, band);
      EXPECT_NEAR(L[band] / expected, 1.0, 3e-3) << "z " << c.z_m << " sun " << c.theta_s_deg << " view " << c.theta_deg
                                                 << "/" << c.phi_deg << " band " << band;
    }
  }
}

// Pure Rayleigh scattering has a phase function symmetric in nu -> -nu: in the thin limit two
// views with the same zenith angle and opposite nu see the same radiance (up to the sphericity
// of the ray, < 0.1 % at these angles).
TEST(ReferenceSolver, ThinRayleighSkyIsSymmetricUnderNuMirror) {
  AtmosphereParameters p = thin();
  p.turbidity = 1.0;
  const ReferenceSolver& s = solver(p);
  const double r = s.atmosphere().ground_radius_m(), theta_s = 50 * kDeg, mu_s = std::cos(theta_s);
  for (double theta_deg : {30.0, 50.0, 70.0}) {
    for (double phi_deg : {60.0, 90.0, 120.0}) {
      const double th = theta_deg * kDeg, nu = nu_of(th, phi_deg * kDeg, theta_s);
      // The azimuth whose nu is -nu: cos phi' = -(2 mu mu_s) / (sin theta sin theta_s) - cos phi.
      const double cphi2 = -2.0 * std::cos(th) * mu_s / (std::sin(th) * std::sin(theta_s)) - std::cos(phi_deg * kDeg);
      if (std::abs(cphi2) > 1.0) continue;
      const double nu2 = nu_of(th, std::acos(cphi2), theta_s);
      ASSERT_NEAR(nu2, -nu, 1e-12);
      const Spectrum a = s.sky_radiance(r, std::cos(th), mu_s, nu), b = s.sky_radiance(r, std::cos(th), mu_s, nu2);
      EXPECT_NEAR(a[19] / b[19], 1.0, 1e-3) << theta_deg << " " << phi_deg;
    }
  }
}

// A conservative atmosphere (pure Rayleigh, no ozone) over a ground of albedo 0.1, sun at 30 deg:
// what comes in at the top, E_sun mu_s, leaves upward through the top or is absorbed by the
// ground, (1 - albedo) E_down. In a spherical atmosphere the balance is not exactly local (light
// travels sideways through regions of another sun elevation); 1 % is the stated tolerance.
TEST(ReferenceSolver, EnergyBalanceOfAConservativeAtmosphere) {
  AtmosphereParameters p;
  p.turbidity = 1.0;
  p.ozone_column_du = 0.0;
  const ReferenceSolver& s = solver(p);
  const Atmosphere& a = s.atmosphere();
  const double mu_s = std::cos(30 * kDeg), Rt = a.top_radius_m(), Rg = a.ground_radius_m();
  // Upward flux at the top: radiance looking down from R_t (mu < 0), Gauss-Legendre in mu split
  // at the horizon, trapezoid in azimuth.
  const double mu_h = -std::sqrt(1.0 - (Rg / Rt) * (Rg / Rt));
  auto gl = [](int n, double lo, double hi, std::vector<double>& x, std::vector<double>& w) {
    // 16-point rule scaled.
    static const double X[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                                0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
    static const double W[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
                                0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};
    (void)n;
    for (int i = 0; i < 8; ++i)
      for (int sgn : {-1, 1}) {
        x.push_back(0.5 * (lo + hi) + 0.5 * (hi - lo) * sgn * X[i]);
        w.push_back(0.5 * (hi - lo) * W[i]);
      }
  };
  std::vector<double> mx, mw;
  gl(16, -1.0, mu_h, mx, mw);
  gl(16, mu_h, 0.0, mx, mw);
  const int nphi = 36;
  for (std::size_t band : {4u, 19u, 34u}) {
    double up = 0.0;
    for (std::size_t i = 0; i < mx.size(); ++i) {
      for (int k = 0; k < nphi; ++k) {
        const double phi = 2 * kPi * (k + 0.5) / nphi, mu = mx[i];
        const double nu = mu * mu_s + std::sqrt(1 - mu * mu) * std::sqrt(1 - mu_s * mu_s) * std::cos(phi);
        up += mw[i] * (2 * kPi / nphi) * std::abs(mu) * s.sky_radiance(Rt, mu, mu_s, nu)[band];
      }
    }
    const double e_in = solar_irradiance_W_m2_nm()[band] * mu_s;
    const double e_down = s.sun_irradiance(Rg, mu_s)[band] * mu_s + s.sky_irradiance(Rg, mu_s)[band];
    const double out = up + (1.0 - p.ground_albedo) * e_down;
    std::printf("band %zu: in %.5f, up %.5f, ground absorbs %.5f, balance %.4f\n", band, e_in, up,
                (1.0 - p.ground_albedo) * e_down, out / e_in);
    EXPECT_NEAR(out / e_in, 1.0, 0.01) << band;
  }
}

// The sky irradiance table against the quadrature of the solver's own radiance over the upper
// hemisphere at the ground (midpoint rule, 64 x 96 directions): within 1 %.
TEST(ReferenceSolver, SkyIrradianceIsTheHemisphereIntegralOfSkyRadiance) {
  const ReferenceSolver& s = solver(reference(3.0));
  const double Rg = s.atmosphere().ground_radius_m();
  for (double theta_s_deg : {0.0, 45.0, 75.0}) {
    const double mu_s = std::cos(theta_s_deg * kDeg);
    const int nmu = 64, nphi = 96;
    double e = 0.0;
    for (int i = 0; i < nmu; ++i) {
      const double mu = (i + 0.5) / nmu;  // midpoint in mu
      for (int k = 0; k < nphi; ++k) {
        const double phi = 2 * kPi * (k + 0.5) / nphi;
        const double nu = mu * mu_s + std::sqrt(1 - mu * mu) * std::sqrt(1 - mu_s * mu_s) * std::cos(phi);
        e += mu * (1.0 / nmu) * (2 * kPi / nphi) * s.sky_radiance(Rg, mu, mu_s, nu)[19];
      }
    }
    std::printf("sun %g: table/quadrature %.4f\n", theta_s_deg, s.sky_irradiance(Rg, mu_s)[19] / e);
    EXPECT_NEAR(s.sky_irradiance(Rg, mu_s)[19] / e, 1.0, 0.01) << theta_s_deg;
  }
}

TEST(ReferenceSolver, SunIrradianceIsTheTransmittedSolarSpectrum) {
  const ReferenceSolver& s = solver(reference(3.0), 0, 0.6);
  const Atmosphere& a = s.atmosphere();
  const double r = a.ground_radius_m() + 1000.0, mu_s = std::cos(40 * kDeg);
  const Spectrum e = s.sun_irradiance(r, mu_s);
  const Spectrum t = a.transmittance(r, mu_s, a.distance_to_top_m(r, mu_s));
  for (std::size_t i = 0; i < kSpectrumSamples; i += 5) EXPECT_NEAR(e[i] / (solar_irradiance_W_m2_nm()[i] * t[i]), 1.0, 1e-3);
  EXPECT_EQ(s.sun_irradiance(a.ground_radius_m(), std::cos(91 * kDeg))[19], 0.0);  // below the horizon
}

// Seen from the ground, a view below the horizon ends on the ground: the sky radiance is the
// segment's in-scatter plus the ground's radiance times the segment's transmittance, and a zero
// segment is transparent and dark.
TEST(ReferenceSolver, SegmentsComposeWithTheGround) {
  const ReferenceSolver& s = solver(reference(3.0), 0, 0.6);
  const Atmosphere& a = s.atmosphere();
  const double r = a.ground_radius_m() + 3000.0, mu = std::cos(95 * kDeg), mu_s = std::cos(40 * kDeg);
  const double nu = nu_of(95 * kDeg, 30 * kDeg, 40 * kDeg);
  const double d = a.distance_to_ground_m(r, mu);
  const SegmentSpectrum seg = s.segment(r, mu, mu_s, nu, 2.0 * d);  // clipped at the ground
  const Spectrum sky = s.sky_radiance(r, mu, mu_s, nu);
  const double mu_s_ground = (r * mu_s + d * nu) / a.ground_radius_m();
  const Spectrum e = s.sun_irradiance(a.ground_radius_m(), mu_s_ground) * mu_s_ground + s.sky_irradiance(a.ground_radius_m(), mu_s_ground);
  const Spectrum ground = e * (a.parameters().ground_albedo / kPi);
  const Spectrum exact_t = a.transmittance(r, mu, d);
  for (std::size_t i = 0; i < kSpectrumSamples; i += 6) {
    EXPECT_NEAR(seg.transmittance[i] / exact_t[i], 1.0, 1e-5);
    EXPECT_NEAR((seg.inscatter[i] + ground[i] * seg.transmittance[i]) / sky[i], 1.0, 5e-3);
  }
  const SegmentSpectrum zero = s.segment(r, mu, mu_s, nu, 0.0);
  EXPECT_EQ(zero.transmittance[10], 1.0);
  EXPECT_EQ(zero.inscatter[10], 0.0);
  // A longer segment holds more in-scatter and less transmittance.
  const SegmentSpectrum half = s.segment(r, mu, mu_s, nu, 0.5 * d);
  EXPECT_LT(half.inscatter[19], seg.inscatter[19]);
  EXPECT_GT(half.transmittance[19], seg.transmittance[19]);
}

// More orders add light everywhere; second order is most of what the higher ones add.
TEST(ReferenceSolver, OrdersAddLightMonotonically) {
  const ReferenceSolver& s1 = solver(reference(3.0), 1, 0.6);
  const ReferenceSolver& s2 = solver(reference(3.0), 2, 0.6);
  const ReferenceSolver& sc = solver(reference(3.0), 0, 0.6);
  const double r = s1.atmosphere().ground_radius_m() + 1000.0, mu_s = std::cos(50 * kDeg);
  for (double th : {0.0, 45.0, 85.0, 100.0}) {
    for (double ph : {0.0, 90.0, 180.0}) {
      const double mu = std::cos(th * kDeg), nu = nu_of(th * kDeg, ph * kDeg, 50 * kDeg);
      const double l1 = s1.sky_radiance(r, mu, mu_s, nu)[19], l2 = s2.sky_radiance(r, mu, mu_s, nu)[19],
                   lc = sc.sky_radiance(r, mu, mu_s, nu)[19];
      EXPECT_LT(l1, l2) << th << " " << ph;
      EXPECT_LT(l2, lc) << th << " " << ph;
      EXPECT_GT(l2 - l1, lc - l2) << th << " " << ph;
    }
  }
}

// Hard cases: the sun at and below the horizon, horizontal rays, 30 and 60 km, turbidity 10.
TEST(ReferenceSolver, HardCasesAreFiniteAndNonNegative) {
  const ReferenceSolver& s = solver(reference(10.0), 0, 0.6);
  const Atmosphere& a = s.atmosphere();
  for (double z : {0.0, 30000.0, 60000.0}) {
    const double r = a.ground_radius_m() + z;
    const double mu_h = -std::sqrt(std::max(0.0, 1.0 - std::pow(a.ground_radius_m() / r, 2)));
    for (double ts : {0.0, 89.9, 90.0, 93.0, 96.0}) {
      for (double mu : {1.0, 0.3, 1e-6, 0.0, -1e-6, mu_h + 1e-9, mu_h, mu_h - 1e-9, -0.5, -1.0}) {
        for (double ph : {0.0, 90.0, 180.0}) {
          const double mu_s = std::cos(ts * kDeg);
          const double nu = mu * mu_s + std::sqrt(1 - mu * mu) * std::sin(ts * kDeg) * std::cos(ph * kDeg);
          const Spectrum L = s.sky_radiance(r, mu, mu_s, nu);
          const SegmentSpectrum g = s.segment(r, mu, mu_s, nu, 5000.0);
          const SegmentSpectrum g0 = s.segment(r, mu, mu_s, nu, 0.0);
          for (std::size_t i = 0; i < kSpectrumSamples; ++i) {
            ASSERT_TRUE(std::isfinite(L[i]) && L[i] >= 0.0) << z << " " << ts << " " << mu;
            ASSERT_TRUE(std::isfinite(g.inscatter[i]) && g.inscatter[i] >= 0.0);
            ASSERT_TRUE(std::isfinite(g.transmittance[i]) && g.transmittance[i] >= 0.0 && g.transmittance[i] <= 1.0);
            ASSERT_EQ(g0.transmittance[i], 1.0);
          }
        }
      }
      const Spectrum e = s.sky_irradiance(r, std::cos(ts * kDeg));
      for (double v : e.v) ASSERT_TRUE(std::isfinite(v) && v >= 0.0);
    }
  }
}

// The tables do not depend on the number of threads (each node is computed alone; every sum runs
// in a fixed order).
TEST(ReferenceSolver, TablesAreIndependentOfThreadCount) {
  const Atmosphere a(reference(4.0));
  const TableSizes n = TableSizes::scaled(0.5);
  std::string one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = precompute_scattering(a, n, 3).serialize();
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = precompute_scattering(a, n, 3).serialize();
  }
  EXPECT_TRUE(one == two);
}

// The disk cache: the first solver writes the file, the second reads it and answers the same;
// a corrupt file is recomputed.
TEST(ReferenceSolver, TablesAreCachedOnDisk) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "skyrender-cache-test";
  std::filesystem::remove_all(dir);
  SolverSettings s;
  s.cache_dir = dir;
  s.resolution_scale = 0.5;
  s.scattering_orders = 2;
  const Atmosphere a(reference(2.5));
  const ReferenceSolver first(a, s);
  EXPECT_FALSE(first.loaded_from_cache());
  const std::string key = scattering_cache_key(a.parameters(), TableSizes::scaled(0.5), 2);
  ASSERT_TRUE(std::filesystem::exists(scattering_cache_file(dir, key)));
  const ReferenceSolver second(a, s);
  EXPECT_TRUE(second.loaded_from_cache());
  const double r = a.ground_radius_m() + 500.0;
  EXPECT_EQ(first.sky_radiance(r, 0.5, 0.6, 0.2), second.sky_radiance(r, 0.5, 0.6, 0.2));
  EXPECT_TRUE(first.tables().serialize() == second.tables().serialize());
  // Another turbidity is another file.
  const ReferenceSolver third(a.with_turbidity(3.5), s);
  EXPECT_FALSE(third.loaded_from_cache());
  // Corrupt the first file: it is ignored and rewritten.
  write_file_atomically(scattering_cache_file(dir, key), "garbage");
  const ReferenceSolver fourth(a, s);
  EXPECT_FALSE(fourth.loaded_from_cache());
  EXPECT_EQ(first.sky_radiance(r, 0.5, 0.6, 0.2), fourth.sky_radiance(r, 0.5, 0.6, 0.2));
  // A file one byte short, or one byte long: ignored and rewritten as well.
  const std::string good = read_file(scattering_cache_file(dir, key));
  for (const std::string& bad : {good.substr(0, good.size() - 1), good + "x"}) {
    write_file_atomically(scattering_cache_file(dir, key), bad);
    const ReferenceSolver again(a, s);
    EXPECT_FALSE(again.loaded_from_cache()) << bad.size() << " of " << good.size() << " bytes";
    EXPECT_TRUE(read_file(scattering_cache_file(dir, key)) == good);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace skyrender

namespace skyrender {
namespace {

// The precomputation's own rays (step kInternalStepScale) against rays with a tenth of that step,
// at T = 10 (the thickest haze, where Simpson's rule on the exponentially falling integrand errs
// most), single scattering (the same integrand shape as every order's): within 0.2 % at every
// tested ray from the ground and from 1 km. The former step 1.5 gave up to +0.33 % here (and up to
// +2 % on the rays of the orders >= 2, whose source is not dimmed by the sun's transmittance), an
// excess each order fed into the next (docs/reference-solver.md, "Accuracy").
TEST(ReferenceSolver, InternalRayStepIsConvergedInTheThickestHaze) {
  const Atmosphere a(reference(10.0));
  const TableSizes n;
  const TableGrid grid(n, a.ground_radius_m(), a.top_radius_m());
  const RayIntegrator coarse(a, grid, kInternalStepScale), fine(a, grid, 0.1 * kInternalStepScale);
  LightSources sun;
  sun.single_scattering = true;
  sun.ground_direct_sun = true;
  const double theta_s = 45 * kDeg;
  double worst = 0.0;
  for (double z_m : {0.0, 1000.0}) {
    for (double theta_deg : {0.0, 30.0, 60.0, 80.0, 89.0, 100.0}) {
      if (z_m == 0.0 && theta_deg > 90.0) continue;  // from the ground, the ground alone
      for (double phi_deg : {0.0, 90.0, 180.0}) {
        const double th = theta_deg * kDeg, nu = nu_of(th, phi_deg * kDeg, theta_s), r = a.ground_radius_m() + z_m;
        const FloatSpectrum lc = coarse.integrate(r, std::cos(th), std::cos(theta_s), nu, 1e30, sun, true).inscatter;
        const FloatSpectrum lf = fine.integrate(r, std::cos(th), std::cos(theta_s), nu, 1e30, sun, true).inscatter;
        for (std::size_t band : {0u, 4u, 19u, 34u}) {
          worst = std::max(worst, std::abs(lc.v[band] / lf.v[band] - 1.0));
          EXPECT_NEAR(lc.v[band] / lf.v[band], 1.0, 2e-3) << z_m << " " << theta_deg << " " << phi_deg << " band " << band;
        }
      }
    }
  }
  std::printf("internal step %.2f against %.3f: worst %.3f %%\n", kInternalStepScale, 0.1 * kInternalStepScale, 100.0 * worst);
}

}  // namespace
}  // namespace skyrender

namespace skyrender {
namespace {

// The precomputation reads its rays of orders >= 3 from traces (RayIntegrator::trace, read): the
// same nodes, columns and table reads as integrate(), so the same bits, for sources without single
// scattering, whole rays and clipped ones, with and without the ground, above and below the horizon
// and with the sun below it.
TEST(ReferenceSolver, TracedRaysGiveTheBitsOfIntegrate) {
  const ReferenceSolver& s = solver(reference(3.0), 3, 0.6);
  const Atmosphere& a = s.atmosphere();
  const TableGrid grid(s.tables().sizes, a.ground_radius_m(), a.top_radius_m());
  const RayIntegrator rays(a, grid, kInternalStepScale);
  LightSources field;
  field.field = &s.tables();
  field.ground_sky = &s.tables().ground_sky_irradiance;
  std::vector<TracedNode> nodes;
  int compared = 0, bright = 0;
  for (double z_m : {0.0, 1000.0, 30000.0}) {
    for (double theta_deg : {0.0, 45.0, 85.0, 89.9, 90.0, 95.0, 120.0, 180.0}) {
      for (double theta_s_deg : {30.0, 89.0, 100.0}) {
        for (double length_m : {1e30, 5000.0}) {
          for (bool ground : {true, false}) {
            const double th = theta_deg * kDeg, ts = theta_s_deg * kDeg, r = a.ground_radius_m() + z_m;
            const double nu = nu_of(th, 60 * kDeg, ts);
            const RayAnswer direct = rays.integrate(r, std::cos(th), std::cos(ts), nu, length_m, field, ground);
            const TracedRay ray = rays.trace(r, std::cos(th), std::cos(ts), nu, length_m, ground, nodes);
            const FloatSpectrum read = rays.read(ray, nodes, field);
            if (direct.inscatter.max() > 0.0f) ++bright;  // not when it starts on the ground looking down
            for (std::size_t i = 0; i < kSpectrumSamples; ++i)
              ASSERT_EQ(read.v[i], direct.inscatter.v[i]) << z_m << " " << theta_deg << " " << theta_s_deg << " " << length_m << " band " << i;
            ++compared;
          }
        }
      }
    }
  }
  EXPECT_EQ(compared, 3 * 8 * 3 * 2 * 2);
  EXPECT_EQ(bright, compared - 3 * 3 * 2);  // dark: from the ground looking down (3 zeniths), the ground left out
}

}  // namespace
}  // namespace skyrender
