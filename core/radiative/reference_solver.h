#pragma once
// ReferenceSolver: the ground truth. The spectral radiative transfer of one Atmosphere (one
// turbidity), all orders of scattering, spherical Earth, Lambertian ground:
//   * single scattering exactly along every view ray (ray_integrator.h),
//   * orders >= 2 from precomputed tables (multiple_scattering.h), cached on disk,
//   * the ground seen below the horizon: (albedo / pi) (direct sun + sky irradiance) attenuated,
//     plus the in-scatter in front of it.
//
// Geometry of a view: the observer at radius r_m, mu = cos(view zenith), mu_s = cos(sun zenith),
// nu = cos(angle between the view and the sun). Radiance W m^-2 sr^-1 nm^-1, irradiance
// W m^-2 nm^-1. The sun disc is not part of the sky radiance.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/atmosphere/atmosphere.h"
#include "core/sky/atmosphere_model.h"
#include "core/radiative/ray_integrator.h"
#include "core/radiative/scattering_tables.h"

namespace skyrender {

// What identifies the solver's answers: its method version (kScatteringSolverVersion, bumped with
// every change of what it computes) and its default table sizes. Anything derived from the solver
// and stored (the thesis LUT) hashes this string, so a changed solver makes stored results stale.
std::string reference_solver_version();

struct SolverSettings {
  int scattering_orders = 0;        // 0 = converged; 1 = single scattering; 2 = up to second order; ...
  double resolution_scale = 1.0;    // multiplies every table size (TableSizes::scaled)
  std::filesystem::path cache_dir;  // where tables are cached; empty = no disk cache
  std::optional<TableSizes> table_sizes;  // overrides the scaled default sizes (studies, tests)
};

class ReferenceSolver {
 public:
  // Loads the tables from the cache or precomputes them (and stores them there).
  ReferenceSolver(const Atmosphere& atmosphere, const SolverSettings& settings);
  ReferenceSolver(const ReferenceSolver&) = delete;
  ReferenceSolver& operator=(const ReferenceSolver&) = delete;

  Spectrum sky_radiance(double r_m, double mu, double mu_s, double nu) const;
  // Transmittance and in-scatter of the first length_m metres of the view ray (clipped at the
  // ground; the ground's own radiance is not part of it).
  SegmentSpectrum segment(double r_m, double mu, double mu_s, double nu, double length_m) const;
  // Diffuse sky irradiance on a horizontal surface at radius r (all orders, from the table).
  Spectrum sky_irradiance(double r_m, double mu_s) const;
  // The sun's transmitted irradiance on a surface normal to it (0 below the local horizon).
  Spectrum sun_irradiance(double r_m, double mu_s) const;

  // The float form, for tables built on top (view_table.h).
  RayAnswer integrate(double r_m, double mu, double mu_s, double nu, double length_m, bool include_ground,
                      const RayStepObserver* observer = nullptr, const std::vector<double>* stops = nullptr) const;
  FloatSpectrum sky_irradiance_f(double r_m, double mu_s) const;
  // integrate() with single scattering as the only source (no table of higher orders, no ground):
  // the same steps and columns reach the observer (the march depends on the geometry, the
  // atmosphere and the sun's shadow, not on the sources' tables), without the cost of the
  // scattering density at every node. For builders that need a ray's columns, not its radiance.
  RayAnswer integrate_single_scattering(double r_m, double mu, double mu_s, double nu, double length_m,
                                        const RayStepObserver* observer) const;

  const Atmosphere& atmosphere() const { return atm_; }
  const ScatteringTables& tables() const { return tables_; }
  bool loaded_from_cache() const { return from_cache_; }
  int orders_computed() const { return orders_computed_; }

 private:
  Atmosphere atm_;
  SolverSettings settings_;
  std::unique_ptr<TableGrid> grid_;
  ScatteringTables tables_;
  std::unique_ptr<RayIntegrator> rays_;
  LightSources sources_;
  bool from_cache_ = false;
  int orders_computed_ = 0;
};

}  // namespace skyrender
