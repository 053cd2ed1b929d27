#include "core/sky/precomputed/precomputed_model.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/fnv1a.h"
#include "core/common/math_constants.h"
#include "core/radiative/reference_solver.h"
#include "core/radiative/table_cache.h"

namespace skyrender {
namespace {

TableAxes main_axes(const PrecomputedSizes& s) { return {s.r, s.mu_s, s.phi, s.mu}; }
TableAxes mie_axes(const PrecomputedSizes& s) { return {s.mie_r, s.mie_mu_s, s.mie_phi, s.mie_mu}; }

std::string hex64(std::uint64_t v) {
  char b[24];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

}  // namespace

PrecomputedModel::PrecomputedModel(const AtmosphereParameters& parameters, const PrecomputedModelSettings& settings)
    : atm_(parameters), settings_(settings) {}

std::string PrecomputedModel::table_key() const {
  return "skyrender precomputed tables v" + std::to_string(kPrecomputedTablesVersion) + " " + settings_.sizes.describe() +
         " min_sun_cosine " + std::to_string(settings_.sizes.min_sun_cosine) + " from " + reference_solver_version() + " | " +
         scattering_cache_key(atm_.parameters(), TableSizes::scaled(settings_.reference_resolution_scale), 0);
}

std::string PrecomputedModel::identity() const {
  return "precomputed v" + std::to_string(kPrecomputedTablesVersion) + " tables " + settings_.sizes.describe() + " from " +
         reference_solver_version() + " atmosphere 0x" + hex64(fnv1a64(scattering_cache_key(atm_.parameters(), TableSizes::scaled(settings_.reference_resolution_scale), 0)));
}

std::string PrecomputedModel::valid_range() const {
  return "precomputed: observer altitude 0-60 km, sun zenith 0-100 deg (tables to 102 deg), any view direction and "
         "segment length, the atmosphere of the scene";
}

std::optional<std::string> PrecomputedModel::refuse(const SkyConditions& c) const {
  std::ostringstream why;
  if (!(c.observer_altitude_m >= 0.0 && c.observer_altitude_m <= kMaxAltitude_m))
    why << "precomputed: observer altitude " << c.observer_altitude_m << " m is outside 0-60000 m";
  else if (!(c.sun_zenith_rad >= 0.0 && c.sun_zenith_rad * 180.0 / kPi <= kMaxSunZenith_deg))
    why << "precomputed: sun zenith " << c.sun_zenith_rad * 180.0 / kPi << " deg is outside 0-100 deg";
  if (why.str().empty()) return std::nullopt;
  return why.str();
}

void PrecomputedModel::load_or_build() {
  const auto start = std::chrono::steady_clock::now();
  const std::string key = table_key();
  const PrecomputedSizes& s = settings_.sizes;
  const std::size_t want_main = 3 * main_axes(s).count(), want_mie = 3 * mie_axes(s).count();
  const std::size_t want_depth = 3 * static_cast<std::size_t>(s.trans_r) * s.trans_mu;
  const std::filesystem::path file =
      settings_.cache_dir.empty() ? std::filesystem::path() : settings_.cache_dir / ("precomputed-" + hex64(fnv1a64(key)) + ".bin");
  if (!file.empty() && std::filesystem::exists(file)) {
    try {
      PrecomputedTables t = PrecomputedTables::deserialize(read_file(file), key, file.string());
      if (t.rest.size() == want_main && t.ground.size() == want_main && t.mie.size() == want_mie && t.depth.size() == want_depth) {
        t.sizes = s;
        t.radii = {atm_.ground_radius_m(), atm_.top_radius_m()};
        t.aerosol_g = atm_.parameters().aerosol_g;
        tables_ = std::make_unique<PrecomputedTables>(std::move(t));
        from_cache_ = true;
      }
    } catch (const InputError&) {
      // unreadable or of other inputs: rebuilt and rewritten below
    }
  }
  if (!tables_) {
    SolverSettings ss;
    ss.cache_dir = settings_.cache_dir;
    ss.resolution_scale = settings_.reference_resolution_scale;
    const ReferenceSolver solver(atm_, ss);
    tables_ = std::make_unique<PrecomputedTables>(build_precomputed_tables(solver, s));
    if (!file.empty()) {
      std::filesystem::create_directories(settings_.cache_dir);
      write_file_atomically(file, tables_->serialize(key));
    }
  }
  const BrunetonRadii& b = tables_->radii;
  rest_ = std::make_unique<TableReader>(tables_->rest, main_axes(s), b, s.min_sun_cosine);
  ground_ = std::make_unique<TableReader>(tables_->ground, main_axes(s), b, s.min_sun_cosine);
  mie_ = std::make_unique<TableReader>(tables_->mie, mie_axes(s), b, s.min_sun_cosine);
  build_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool PrecomputedModel::prepare(const SkyConditions& c) {
  if (last_ && *last_ == c) return false;
  if (auto why = refuse(c)) throw InputError(*why);
  if (!tables_) load_or_build();
  r_m_ = std::clamp(atm_.ground_radius_m() + c.observer_altitude_m, atm_.ground_radius_m(), atm_.top_radius_m());
  mu_s_ = std::cos(c.sun_zenith_rad);
  sin_s_ = std::sin(c.sun_zenith_rad);
  last_ = c;
  ++rebuild_count_;
  return true;
}

// P_M(nu), Cornette-Shanks: 3/(8 pi) (1 - g^2)/(2 + g^2) (1 + nu^2) / (1 + g^2 - 2 g nu)^1.5.
static double cornette_shanks(double g, double nu) {
  const double g2 = g * g, x = 1.0 + g2 - 2.0 * g * nu;
  return 3.0 / (8.0 * kPi) * (1.0 - g2) / (2.0 + g2) * (1.0 + nu * nu) / (x * std::sqrt(x));
}

void PrecomputedModel::air(double r, double mu, double mu_s, double nu, bool meets_ground, float phase, float out[3]) const {
  float m[3];
  rest_->read(r, mu, mu_s, nu, meets_ground, out);
  mie_->read(r, mu, mu_s, nu, meets_ground, m);
  for (int k = 0; k < 3; ++k) out[k] += phase * m[k];
}

// tau(r, mu): bilinear in (u_r, x_mu) of the sky half's mapping.
void PrecomputedModel::depth_to_top(double r, double mu, float out[3]) const {
  const PrecomputedSizes& s = tables_->sizes;
  const BrunetonRadii& b = tables_->radii;
  const double H = b.horizon_top_m();
  int ir, imu;
  float wr, wmu;
  axis_cell(static_cast<float>(unit_from_radius(r, b.ground_m, H)), s.trans_r, ir, wr);
  axis_cell(static_cast<float>(unit_from_view_cosine(r, mu, false, b.ground_m, b.top_m, H)), s.trans_mu, imu, wmu);
  const float* p0 = tables_->depth.data() + 3 * (static_cast<std::size_t>(ir) * s.trans_mu + imu);
  const float* p1 = p0 + 3 * s.trans_mu;
  for (int k = 0; k < 3; ++k)
    out[k] = (p0[k] * (1.0f - wmu) + p0[k + 3] * wmu) * (1.0f - wr) + (p1[k] * (1.0f - wmu) + p1[k + 3] * wmu) * wr;
}

void PrecomputedModel::sky_of(double mu, double nu, float out[3]) const {
  const bool meets = ray_meets_ground(r_m_, mu, atm_.ground_radius_m());
  const float phase = static_cast<float>(cornette_shanks(tables_->aerosol_g, nu));
  air(r_m_, mu, mu_s_, nu, meets, phase, out);
  if (meets) {
    float g[3];
    ground_->read(r_m_, mu, mu_s_, nu, true, g);
    for (int k = 0; k < 3; ++k) out[k] += g[k];
  }
  for (int k = 0; k < 3; ++k) out[k] = std::max(out[k], 0.0f);
}

// One ray's segment of length d (already clipped), read in the half of `meets_ground`:
//   y: r_y = sqrt(d^2 + 2 r mu d + r^2), mu_y = (r mu + d) / r_y, mu_s_y = (r mu_s + d nu) / r_y;
//   tau(x, y) = tau(r, mu) - tau(r_y, mu_y) upward, tau(r_y, -mu_y) - tau(r, -mu) for rays to the ground;
//   S(x, y) = max(S(x) - T(x, y) S(y), 0).
void PrecomputedModel::segment_along(double mu, double nu, double d, bool meets_ground, float phase, float transmittance[3],
                                     float inscatter[3]) const {
  const double r = r_m_, Rg = atm_.ground_radius_m();
  const double r_y = std::clamp(std::sqrt(std::max(0.0, d * d + 2.0 * r * mu * d + r * r)), Rg, atm_.top_radius_m());
  const double mu_y = std::clamp((r * mu + d) / r_y, -1.0, 1.0);
  const double mu_s_y = std::clamp((r * mu_s_ + d * nu) / r_y, -1.0, 1.0);
  float tx[3], ty[3];
  if (meets_ground) {
    depth_to_top(r_y, -mu_y, ty);
    depth_to_top(r, -mu, tx);
    for (int k = 0; k < 3; ++k) transmittance[k] = std::exp(-std::max(0.0f, ty[k] - tx[k]));
  } else {
    depth_to_top(r, mu, tx);
    depth_to_top(r_y, mu_y, ty);
    for (int k = 0; k < 3; ++k) transmittance[k] = std::exp(-std::max(0.0f, tx[k] - ty[k]));
  }
  float sx[3], sy[3];
  air(r, mu, mu_s_, nu, meets_ground, phase, sx);
  air(r_y, mu_y, mu_s_y, nu, meets_ground, phase, sy);
  for (int k = 0; k < 3; ++k) inscatter[k] = std::max(0.0f, sx[k] - transmittance[k] * sy[k]);
}

void PrecomputedModel::segment_of(double mu, double nu, double length_m, float transmittance[3], float inscatter[3]) const {
  for (int k = 0; k < 3; ++k) transmittance[k] = 1.0f, inscatter[k] = 0.0f;
  if (!(length_m > 0.0)) return;
  const double r = r_m_, Rg = atm_.ground_radius_m();
  const bool meets = ray_meets_ground(r, mu, Rg);
  const double d = std::min(length_m, atm_.distance_to_boundary_m(r, mu));
  if (!(d > 0.0)) return;
  const float phase = static_cast<float>(cornette_shanks(tables_->aerosol_g, nu));
  const double q = Rg / r, mu_h = -std::sqrt(std::max(0.0, 1.0 - q * q));
  const double eps = settings_.horizon_band;
  if (std::abs(mu - mu_h) >= eps) {
    segment_along(mu, nu, d, meets, phase, transmittance, inscatter);
    return;
  }
  // Near the horizon: the blend of the rays mu_h - eps (to the ground) and mu_h + eps (to the top)
  // of the same length, weight a = (mu - mu_h + eps) / (2 eps) (Bruneton & Neyret 2008).
  const float a = static_cast<float>((mu - mu_h + eps) / (2.0 * eps));
  float t0[3], s0[3], t1[3], s1[3];
  segment_along(mu_h - eps, nu, d, true, phase, t0, s0);
  segment_along(mu_h + eps, nu, d, false, phase, t1, s1);
  for (int k = 0; k < 3; ++k) {
    transmittance[k] = t0[k] * (1.0f - a) + t1[k] * a;
    inscatter[k] = s0[k] * (1.0f - a) + s1[k] * a;
  }
}

Rgb PrecomputedModel::sky_radiance(const glm::dvec3& v) const {
  const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  const glm::dvec3 u = len > 0.0 ? v / len : glm::dvec3(0, 0, 1);
  float c[3];
  sky_of(u.z, u.x * sin_s_ + u.z * mu_s_, c);
  return {c[0], c[1], c[2]};
}

SegmentLight PrecomputedModel::segment(const glm::dvec3& v, double length_m) const {
  const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  const glm::dvec3 u = len > 0.0 ? v / len : glm::dvec3(0, 0, 1);
  float t[3], s[3];
  segment_of(u.z, u.x * sin_s_ + u.z * mu_s_, length_m, t, s);
  SegmentLight out;
  out.transmittance = {t[0], t[1], t[2]};
  out.inscatter = {s[0], s[1], s[2]};
  return out;
}

void PrecomputedModel::sky_radiance_batch(const ViewBatch& views, RgbBatch& radiance) const {
  for (int i = 0; i < views.count; ++i) radiance.set(i, sky_radiance(glm::dvec3(views.x[i], views.y[i], views.z[i])));
}

void PrecomputedModel::segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const {
  for (int i = 0; i < views.count; ++i) {
    const SegmentLight s = segment(glm::dvec3(views.x[i], views.y[i], views.z[i]), views.length_m[i]);
    transmittance.set(i, s.transmittance);
    inscatter.set(i, s.inscatter);
  }
}

std::unique_ptr<AtmosphereModel> make_precomputed_model(const AtmosphereParameters& parameters,
                                                        const PrecomputedModelSettings& settings) {
  return std::make_unique<PrecomputedModel>(parameters, settings);
}

}  // namespace skyrender
