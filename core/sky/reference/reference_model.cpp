#include "core/sky/reference/reference_model.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/common/error.h"
#include "core/common/fnv1a.h"
#include "core/common/math_constants.h"
#include "core/common/text.h"
#include "core/radiative/table_cache.h"

namespace skyrender {

ReferenceModel::ReferenceModel(const AtmosphereParameters& parameters, const ReferenceModelSettings& settings)
    : base_(parameters), settings_(settings) {}

std::string ReferenceModel::identity() const {
  AtmosphereParameters p = base_.parameters();
  p.turbidity = 0.0;  // per frame, in the metadata
  Fnv1a64 h;
  h.str(scattering_cache_key(p, TableSizes::scaled(settings_.resolution_scale), settings_.scattering_orders));
  char atmosphere[40];
  std::snprintf(atmosphere, sizeof atmosphere, "0x%016llx", static_cast<unsigned long long>(h.value()));
  return "reference solver " + reference_solver_version() + " orders " + std::to_string(settings_.scattering_orders) +
         " resolution " + format_number(settings_.resolution_scale) + " atmosphere " + atmosphere;
}

std::string ReferenceModel::valid_range() const {
  return "reference: observer altitude 0-60 km, sun zenith 0-96 deg, any turbidity >= 1 (validated 1.5-10), "
         "any view direction";
}

std::optional<std::string> ReferenceModel::refuse(const SkyConditions& c) const {
  std::ostringstream why;
  if (!(c.observer_altitude_m >= 0.0 && c.observer_altitude_m <= kMaxAltitude_m))
    why << "reference: observer altitude " << c.observer_altitude_m << " m is outside 0-60000 m";
  else if (!(c.sun_zenith_rad >= 0.0 && c.sun_zenith_rad * 180.0 / kPi <= kMaxSunZenith_deg))
    why << "reference: sun zenith " << c.sun_zenith_rad * 180.0 / kPi << " deg is outside 0-96 deg";
  if (why.str().empty()) return std::nullopt;
  return why.str();
}

bool ReferenceModel::prepare(const SkyConditions& c) {
  if (last_ && *last_ == c) return false;
  if (auto why = refuse(c)) throw InputError(*why);
  if (!solver_) {
    SolverSettings s;
    s.cache_dir = settings_.cache_dir;
    s.scattering_orders = settings_.scattering_orders;
    s.resolution_scale = settings_.resolution_scale;
    solver_ = std::make_unique<ReferenceSolver>(base_, s);
  }
  // The table's nodes are computed as the frame's look-ups read them (view_table.h): a new
  // observer costs what the frame sees, not the whole sphere.
  if (view_) view_->move_observer(c.observer_altitude_m, c.sun_zenith_rad);
  else view_ = std::make_unique<ViewTable>(*solver_, c.observer_altitude_m, c.sun_zenith_rad, settings_.view_table);
  r_m_ = base_.ground_radius_m() + c.observer_altitude_m;
  mu_s_ = std::cos(c.sun_zenith_rad);
  last_ = c;
  ++rebuild_count_;
  return true;
}

void ReferenceModel::geometry(const glm::dvec3& v, double& mu, double& nu) const {
  const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  const glm::dvec3 u = len > 0.0 ? v / len : glm::dvec3(0, 0, 1);
  mu = u.z;
  // The sun at (sin theta_s, 0, cos theta_s).
  nu = u.x * std::sqrt(std::max(0.0, 1.0 - mu_s_ * mu_s_)) + u.z * mu_s_;
}

Rgb ReferenceModel::sky_radiance(const glm::dvec3& view) const { return view_->sky_radiance(view); }

SegmentLight ReferenceModel::segment(const glm::dvec3& view, double length_m) const { return view_->segment(view, length_m); }

std::optional<Spectrum> ReferenceModel::sky_spectrum(const glm::dvec3& view) const {
  double mu, nu;
  geometry(view, mu, nu);
  return solver_->sky_radiance(r_m_, mu, mu_s_, nu);
}

std::optional<SegmentSpectrum> ReferenceModel::segment_spectrum(const glm::dvec3& view, double length_m) const {
  double mu, nu;
  geometry(view, mu, nu);
  return solver_->segment(r_m_, mu, mu_s_, nu, length_m);
}

std::unique_ptr<AtmosphereModel> make_reference_model(const AtmosphereParameters& parameters,
                                                      const ReferenceModelSettings& settings) {
  return std::make_unique<ReferenceModel>(parameters, settings);
}

}  // namespace skyrender
