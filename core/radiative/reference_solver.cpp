#include "core/radiative/reference_solver.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "core/common/error.h"
#include "core/common/file_lock.h"
#include "core/radiative/multiple_scattering.h"
#include "core/radiative/table_cache.h"

namespace skyrender {

std::string reference_solver_version() {
  const TableSizes t;
  return "skyrender reference solver v" + std::to_string(kScatteringSolverVersion) + " tables r" + std::to_string(t.r) +
         " mu_s" + std::to_string(t.mu_s) + " mu" + std::to_string(t.mu) + " phi" + std::to_string(t.phi) + " quad " +
         std::to_string(t.quad_up) + "+" + std::to_string(t.quad_limb) + "+" + std::to_string(t.quad_down) + "x" +
         std::to_string(t.quad_phi);
}

ReferenceSolver::ReferenceSolver(const Atmosphere& atmosphere, const SolverSettings& settings)
    : atm_(atmosphere), settings_(settings) {
  if (settings.scattering_orders < 0) throw InputError("reference solver: scattering_orders must be >= 0 (0 = converged)");
  if (!(settings.resolution_scale > 0.0) || settings.resolution_scale > 8.0)
    throw InputError("reference solver: resolution_scale must be in (0, 8]");
  const TableSizes sizes = settings.table_sizes ? *settings.table_sizes : TableSizes::scaled(settings.resolution_scale);
  if (sizes.phi != sizes.quad_phi / 2 + 1 || sizes.quad_phi % 2 != 0 || sizes.r < 2 || sizes.mu_s < 2 || sizes.mu < 2)
    throw InputError("reference solver: table sizes must have phi = quad_phi / 2 + 1, quad_phi even, >= 2 nodes per axis");
  grid_ = std::make_unique<TableGrid>(sizes, atm_.ground_radius_m(), atm_.top_radius_m());
  const std::string key = scattering_cache_key(atm_.parameters(), sizes, settings.scattering_orders);
  // Held while the tables are read or computed and written: another process that needs the same
  // tables meanwhile waits for them instead of computing them too.
  std::optional<CacheEntryLock> lock;
  if (!settings.cache_dir.empty()) {
    lock.emplace(scattering_cache_file(settings.cache_dir, key));
    if (auto cached = load_cached_tables(settings.cache_dir, key); cached && cached->sizes == sizes) {
      tables_ = std::move(*cached);
      from_cache_ = true;
    }
  }
  if (!from_cache_) {
    ScatteringReport report;
    tables_ = precompute_scattering(atm_, sizes, settings.scattering_orders, &report);
    orders_computed_ = report.orders_computed;
    if (!settings.cache_dir.empty()) store_cached_tables(settings.cache_dir, key, tables_);
  }
  rays_ = std::make_unique<RayIntegrator>(atm_, *grid_, 1.0);
  sources_.single_scattering = true;
  sources_.ground_direct_sun = true;
  sources_.field = tables_.has_multiple_scattering() ? &tables_ : nullptr;
  sources_.ground_sky = &tables_.ground_sky_irradiance;
}

RayAnswer ReferenceSolver::integrate_single_scattering(double r_m, double mu, double mu_s, double nu, double length_m,
                                                      const RayStepObserver* observer) const {
  LightSources single;
  single.single_scattering = true;
  return rays_->integrate(r_m, mu, mu_s, nu, length_m, single, false, observer);
}

RayAnswer ReferenceSolver::integrate(double r_m, double mu, double mu_s, double nu, double length_m, bool include_ground,
                                     const RayStepObserver* observer, const std::vector<double>* stops) const {
  return rays_->integrate(r_m, mu, mu_s, nu, length_m, sources_, include_ground, observer, stops);
}

Spectrum ReferenceSolver::sky_radiance(double r_m, double mu, double mu_s, double nu) const {
  return integrate(r_m, mu, mu_s, nu, 1e30, true).inscatter.to_spectrum();
}

SegmentSpectrum ReferenceSolver::segment(double r_m, double mu, double mu_s, double nu, double length_m) const {
  const RayAnswer a = integrate(r_m, mu, mu_s, nu, std::max(0.0, length_m), false);
  SegmentSpectrum s;
  s.inscatter = a.inscatter.to_spectrum();
  // The march stops where the view is opaque; the exact columns then give the (tiny) value.
  s.transmittance = a.transmittance.max() > 0.0f ? a.transmittance.to_spectrum() : atm_.transmittance(r_m, mu, a.length_m);
  return s;
}

FloatSpectrum ReferenceSolver::sky_irradiance_f(double r_m, double mu_s) const {
  const TableSizes& n = grid_->sizes();
  const double u = grid_->r_index(r_m), v = grid_->mu_s_index(mu_s);
  const int i = std::min(static_cast<int>(u), n.r - 2), j = std::min(static_cast<int>(v), n.mu_s - 2);
  const float fu = static_cast<float>(u - i), fv = static_cast<float>(v - j);
  FloatSpectrum e(0.0f);
  auto at = [&](int a, int b) -> const FloatSpectrum& { return tables_.sky_irradiance[static_cast<std::size_t>(a) * n.mu_s + b]; };
  e.add_scaled(at(i, j), (1 - fu) * (1 - fv));
  e.add_scaled(at(i + 1, j), fu * (1 - fv));
  e.add_scaled(at(i, j + 1), (1 - fu) * fv);
  e.add_scaled(at(i + 1, j + 1), fu * fv);
  return e;
}

Spectrum ReferenceSolver::sky_irradiance(double r_m, double mu_s) const { return sky_irradiance_f(r_m, mu_s).to_spectrum(); }

Spectrum ReferenceSolver::sun_irradiance(double r_m, double mu_s) const { return rays_->sun_irradiance(r_m, mu_s).to_spectrum(); }

}  // namespace skyrender
