#include "core/bake/reference_sky_source.h"

#include <algorithm>
#include <cmath>

#include "core/atmosphere/atmosphere.h"
#include "core/radiative/reference_solver.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

// The solver's settings for the bake: converged multiple scattering at full table resolution.
SolverSettings bake_solver_settings(const std::filesystem::path& cache_dir) {
  SolverSettings s;
  s.scattering_orders = 0;
  s.resolution_scale = 1.0;
  s.cache_dir = cache_dir;
  return s;
}

class ReferenceSkySource final : public AtmosphereModel {
 public:
  ReferenceSkySource(const AtmosphereParameters& p, double turbidity, const std::filesystem::path& cache_dir)
      : solver_(Atmosphere(p).with_turbidity(turbidity), bake_solver_settings(cache_dir)), ground_radius_m_(p.ground_radius_m) {}

  std::string_view name() const override { return "reference"; }
  std::string valid_range() const override { return "the reference solver's"; }
  bool prepare(const SkyConditions& c) override {
    if (prepared_ && c == conditions_) return false;
    conditions_ = c;
    prepared_ = true;
    r_m_ = ground_radius_m_ + c.observer_altitude_m;
    mu_s_ = std::cos(c.sun_zenith_rad);
    ++rebuild_count_;
    return true;
  }
  Rgb sky_radiance(const glm::dvec3& v) const override { return spectrum_to_rgb(*sky_spectrum(v)); }
  SegmentLight segment(const glm::dvec3&, double) const override { return {}; }  // not used by the bake
  std::optional<Spectrum> sky_spectrum(const glm::dvec3& v) const override {
    // nu = cos(view, sun) with the sun at (sin theta_s, 0, cos theta_s).
    const double nu = v.x * std::sqrt(std::max(0.0, 1.0 - mu_s_ * mu_s_)) + v.z * mu_s_;
    return solver_.sky_radiance(r_m_, v.z, mu_s_, std::clamp(nu, -1.0, 1.0));
  }

 private:
  ReferenceSolver solver_;
  double ground_radius_m_;
  bool prepared_ = false;
  SkyConditions conditions_;
  double r_m_ = 0.0, mu_s_ = 1.0;
};

}  // namespace

std::unique_ptr<AtmosphereModel> make_reference_sky_source(const AtmosphereParameters& parameters, double turbidity,
                                                           const std::filesystem::path& cache_dir) {
  return std::make_unique<ReferenceSkySource>(parameters, turbidity, cache_dir);
}

std::string reference_sky_source_version() {
  // The solver's own version (its method and default tables) and the bake's settings of it; not
  // the project version, so that a release that leaves the solver alone keeps the shipped LUT.
  return reference_solver_version() + ", orders=converged, resolution=1";
}

}  // namespace skyrender
