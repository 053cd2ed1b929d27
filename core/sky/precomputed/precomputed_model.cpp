#include "core/sky/precomputed/precomputed_model.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/file_lock.h"
#include "core/common/fnv1a.h"
#include "core/common/math_constants.h"
#include "core/radiative/reference_solver.h"
#include "core/radiative/table_cache.h"
#include "core/radiative/rgb_collapse.h"
#include "core/radiative/float_spectrum.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

TableAxes main_axes(const PrecomputedSizes& s) { return {s.r, s.mu_s, s.phi, s.mu}; }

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
  const std::size_t want_main = 3 * main_axes(s).count();
  const std::filesystem::path file =
      settings_.cache_dir.empty() ? std::filesystem::path() : settings_.cache_dir / ("precomputed-" + hex64(fnv1a64(key)) + ".bin");
  // As the reference solver's tables (core/common/file_lock.h): one process builds, the others wait.
  std::optional<CacheEntryLock> lock;
  if (!file.empty()) lock.emplace(file);
  if (!file.empty() && std::filesystem::exists(file)) {
    try {
      PrecomputedTables t = PrecomputedTables::read(file, key);
      if (t.air.size() == 2 * want_main && t.ground.size() == want_main) {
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
  air_ = std::make_unique<TableReader<6>>(tables_->air, main_axes(s), b, s.min_sun_cosine);
  ground_ = std::make_unique<TableReader<3>>(tables_->ground, main_axes(s), b, s.min_sun_cosine);
  build_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool PrecomputedModel::prepare(const SkyConditions& c) {
  if (last_ && *last_ == c) return false;
  if (auto why = refuse(c)) throw InputError(*why);
  if (!tables_) load_or_build();
  const auto start = std::chrono::steady_clock::now();
  r_m_ = std::clamp(atm_.ground_radius_m() + c.observer_altitude_m, atm_.ground_radius_m(), atm_.top_radius_m());
  mu_s_ = std::cos(c.sun_zenith_rad);
  sin_s_ = std::sin(c.sun_zenith_rad);
  build_frame_tables();
  prepare_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  last_ = c;
  ++rebuild_count_;
  return true;
}

// P_M(nu), Cornette-Shanks: 3/(8 pi) (1 - g^2)/(2 + g^2) (1 + nu^2) / (1 + g^2 - 2 g nu)^1.5.
static double cornette_shanks(double g, double nu) {
  const double g2 = g * g, x = 1.0 + g2 - 2.0 * g * nu;
  return 3.0 / (8.0 * kPi) * (1.0 - g2) / (2.0 + g2) * (1.0 + nu * nu) / (x * std::sqrt(x));
}

void PrecomputedModel::air(double r, double mu, double mu_s, double nu, bool meets_ground, float out[6]) const {
  air_->read(r, mu, mu_s, nu, meets_ground, out);
}

// The transmittance of the segment x -> y from the exact additivity of the optical columns N
// (molecular, aerosol, ozone) along a ray: N(x, y) = N_top(x) - N_top(y) for rays to the top,
// N_top(y, -v) - N_top(x, -v) for rays to the ground (Bruneton's reversal), N_top from the
// atmosphere's own column table (core/atmosphere/optical_column_table.h); then the spectral
// T(lambda) = exp(-tau(lambda)) collapsed to Rgb as the reference collapses it (rgb_transmittance,
// as a dot product). Why not a table of Rgb transmittance to the top: that collapse is not
// multiplicative, so its ratio was 0.925 instead of 0.995 for a 200 m segment 1 deg below the
// horizon at 3 km.
void PrecomputedModel::transmittance_of(double mu, double d, bool meets_ground, float transmittance[3]) const {
  const double r = r_m_;
  const double r_y = std::clamp(std::sqrt(std::max(0.0, d * d + 2.0 * r * mu * d + r * r)), atm_.ground_radius_m(), atm_.top_radius_m());
  const double mu_y = std::clamp((r * mu + d) / r_y, -1.0, 1.0);
  const OpticalColumnTable& columns = atm_.column_table();
  const OpticalColumns n = meets_ground ? columns.to_top(r_y, -mu_y) - columns.to_top(r, -mu)
                                        : columns.to_top(r, mu) - columns.to_top(r_y, mu_y);
  const float nm = static_cast<float>(std::max(0.0, n.molecular_m)), na = static_cast<float>(std::max(0.0, n.aerosol_m)),
              no = static_cast<float>(std::max(0.0, n.ozone_m));
  const Spectrum& bR = atm_.rayleigh_scattering_ground();
  const Spectrum& bA = atm_.aerosol_extinction_ground();
  const Spectrum& bO = atm_.ozone_absorption_peak();
  const RgbWeights& w = rgb_weights();  // rgb_transmittance as a dot product (rgb_collapse.h)
  float acc[3] = {0.0f, 0.0f, 0.0f};
  for (std::size_t i = 0; i < kSpectrumSamples; ++i) {
    const float t = exp_neg(static_cast<float>(bR[i]) * nm + static_cast<float>(bA[i]) * na + static_cast<float>(bO[i]) * no);
    for (int c = 0; c < 3; ++c) acc[c] += w.transmittance[c][i] * t;
  }
  for (int c = 0; c < 3; ++c) transmittance[c] = std::clamp(acc[c], 0.0f, 1.0f);
}

// The in-scatter of one ray's segment of length d (already clipped), read in the half of
// `meets_ground`, given the segment's transmittance T, as its rest and single-Mie parts:
//   y: r_y = sqrt(d^2 + 2 r mu d + r^2), mu_y = (r mu + d) / r_y, mu_s_y = (r mu_s + d nu) / r_y;
//   S(x, y) = S(x) - T(x, y) S(y)   (part by part; the sum is clamped at 0 where it is used).
void PrecomputedModel::inscatter_along(double mu, double nu, double d, bool meets_ground, const float transmittance[3],
                                       float parts[6]) const {
  const double r = r_m_, Rg = atm_.ground_radius_m();
  const double r_y = std::clamp(std::sqrt(std::max(0.0, d * d + 2.0 * r * mu * d + r * r)), Rg, atm_.top_radius_m());
  const double mu_y = std::clamp((r * mu + d) / r_y, -1.0, 1.0);
  const double mu_s_y = std::clamp((r * mu_s_ + d * nu) / r_y, -1.0, 1.0);
  float sx[6], sy[6];
  air(r, mu, mu_s_, nu, meets_ground, sx);
  air(r_y, mu_y, mu_s_y, nu, meets_ground, sy);
  for (int k = 0; k < 6; ++k) parts[k] = sx[k] - transmittance[k % 3] * sy[k];
}

void PrecomputedModel::segment_of(double mu, double nu, double length_m, float transmittance[3], float inscatter[3]) const {
  for (int k = 0; k < 3; ++k) transmittance[k] = 1.0f, inscatter[k] = 0.0f;
  if (!(length_m > 0.0)) return;
  const double r = r_m_, Rg = atm_.ground_radius_m();
  const bool meets = ray_meets_ground(r, mu, Rg);
  const double d = std::min(length_m, atm_.distance_to_boundary_m(r, mu));
  if (!(d > 0.0)) return;
  transmittance_of(mu, d, meets, transmittance);
  const float phase = static_cast<float>(cornette_shanks(tables_->aerosol_g, nu));
  const double q = Rg / r, mu_h = -std::sqrt(std::max(0.0, 1.0 - q * q));
  const double eps = settings_.horizon_band;
  float p[6];
  if (!(std::abs(mu - mu_h) < eps)) {
    inscatter_along(mu, nu, d, meets, transmittance, p);
  } else {
    // Near the horizon: the blend of the rays mu_h - eps (to the ground) and mu_h + eps (to the
    // top) of the same length, weight a = (mu - mu_h + eps) / (2 eps) (Bruneton & Neyret 2008).
    const float a = static_cast<float>((mu - mu_h + eps) / (2.0 * eps));
    float p0[6], p1[6];
    inscatter_along(mu_h - eps, nu, d, true, transmittance, p0);
    inscatter_along(mu_h + eps, nu, d, false, transmittance, p1);
    for (int k = 0; k < 6; ++k) p[k] = p0[k] * (1.0f - a) + p1[k] * a;
  }
  for (int k = 0; k < 3; ++k) inscatter[k] = std::max(0.0f, p[k] + phase * p[k + 3]);
}

void PrecomputedModel::sky_of(double mu, double nu, float out[3]) const {
  const bool meets = ray_meets_ground(r_m_, mu, atm_.ground_radius_m());
  const float phase = static_cast<float>(cornette_shanks(tables_->aerosol_g, nu));
  float a[6], g[3] = {0.0f, 0.0f, 0.0f};
  air(r_m_, mu, mu_s_, nu, meets, a);
  if (meets) ground_->read(r_m_, mu, mu_s_, nu, true, g);
  for (int k = 0; k < 3; ++k) out[k] = std::max(0.0f, a[k] + phase * a[k + 3] + g[k]);
}

// Rows of the transmittance table, quadratic in mu away from the horizon mu_h in each half:
//   sky half    mu = mu_h + (1 - mu_h) x^2,      ground half  mu = mu_h - (1 + mu_h) x^2,
// x = 0 at the horizon. Why not Bruneton's u_mu: linear in the distance to the ray's end, its first
// ground interval spans the nadir to 106 deg at 500 m, and T to the ground at 120 deg came out
// 0.897 instead of 0.849.
static double transmittance_row_cosine(double x, bool ground, double mu_h) {
  return ground ? mu_h - (1.0 + mu_h) * x * x : mu_h + (1.0 - mu_h) * x * x;
}

// The frame tables (frame_tables.h).
void PrecomputedModel::build_frame_tables() {
  const PrecomputedSizes& s = tables_->sizes;
  const BrunetonRadii& b = tables_->radii;
  const double H = b.horizon_top_m();
  FrameTables& f = frame_;
  // Sky slice: the bilinear weights of (u_r, u_mu_s) on the 4D grid, once.
  int ir, is;
  float wr, ws;
  axis_cell(static_cast<float>(unit_from_radius(r_m_, b.ground_m, H)), s.r, ir, wr);
  axis_cell(static_cast<float>(unit_from_sun_cosine(mu_s_, s.min_sun_cosine)), s.mu_s, is, ws);
  f.sky_mu = s.mu, f.sky_phi = s.phi;
  f.sky.assign(9 * static_cast<std::size_t>(s.mu) * s.phi, 0.0f);
  for (int c = 0; c < 4; ++c) {
    const int dr = c >> 1, ds = c & 1;
    const float w = (dr ? wr : 1.0f - wr) * (ds ? ws : 1.0f - ws);
    const std::size_t base = (static_cast<std::size_t>(ir + dr) * s.mu_s + is + ds) * s.phi * s.mu;
    for (int iphi = 0; iphi < s.phi; ++iphi) {
      for (int imu = 0; imu < s.mu; ++imu) {
        const std::size_t node = base + static_cast<std::size_t>(iphi) * s.mu + imu;
        float* out = f.sky.data() + 9 * (static_cast<std::size_t>(imu) * s.phi + iphi);
        const float* a = tables_->air.data() + 6 * node;
        const float* g = tables_->ground.data() + 3 * node;
        for (int k = 0; k < 6; ++k) out[k] += w * a[k];
        for (int k = 0; k < 3; ++k) out[6 + k] += w * g[k];
      }
    }
  }
  // Transmittance table.
  f.sizes = settings_.frame;
  const int half = f.sizes.rows_per_half, rows = 2 * half, nd = f.sizes.distances;
  if (!(nd <= ViewBatch::kCapacity && nd >= 2 && half >= 2 && f.sizes.azimuths >= 2))
    throw std::invalid_argument("precomputed: frame table sizes out of range (distances 2-256, rows and azimuths >= 2)");
  f.row_length_m.assign(rows, 0.0);
  f.row_length_inv.assign(rows, 0.0);
  f.row_cosine.assign(rows, 0.0);
  f.depth.assign(3 * static_cast<std::size_t>(rows) * nd + 4, 0.0f);  // + padding (pixel_lanes.h)
  const double Rg = b.ground_m, q = Rg / r_m_, mu_h = -std::sqrt(std::max(0.0, 1.0 - q * q));
  f.horizon_cosine = mu_h;
  tbb::parallel_for(0, rows, [&](int row) {
    const bool ground = row < half;
    double mu = transmittance_row_cosine(static_cast<double>(ground ? row : row - half) / (half - 1), ground, mu_h);
    mu = std::clamp(ground ? std::min(mu, mu_h - 1e-7) : std::max(mu, mu_h + 1e-7), -1.0, 1.0);
    const double D = std::max(0.0, atm_.distance_to_boundary_m(r_m_, mu));
    f.row_length_m[row] = static_cast<float>(D);
    f.row_length_inv[row] = D > 0.0 ? static_cast<float>(1.0 / D) : 0.0f;
    f.row_cosine[row] = mu;
    for (int j = 1; j < nd; ++j) {
      const double x = static_cast<double>(j) / (nd - 1);
      float t[3];
      transmittance_of(mu, D * x * x, ground, t);
      float* out = f.depth.data() + 3 * (static_cast<std::size_t>(row) * nd + j);
      for (int k = 0; k < 3; ++k) out[k] = -std::log(std::max(t[k], 1e-30f));
    }
  });
  // In-scatter volume: its blocks are computed when first read (pixel_lanes.h).
  const int nphi = f.sizes.azimuths;
  const std::size_t blocks = static_cast<std::size_t>(rows) * nphi;
  f.inscatter.resize(8 * blocks * nd);
  for (OnceEach* flags : {&f.inscatter_ready, &f.inscatter_cells_ready}) {
    if (flags->size() == blocks) flags->reset(); else *flags = OnceEach(blocks);
  }
  build_pixel_frame();
}

void PrecomputedModel::fill_inscatter_volume() const {
  const int nphi = frame_.sizes.azimuths;
  tbb::parallel_for(0, static_cast<int>(inscatter_blocks()), [&](int b) {
    frame_.inscatter_ready.ensure(static_cast<std::size_t>(b), [&] { compute_inscatter_block(pixel_, b / nphi, b % nphi); });
  });
}

// The per-pixel path's constants (pixel_lanes.h), in double here and rounded once to float.
void PrecomputedModel::build_pixel_frame() {
  const BrunetonRadii& b = tables_->radii;
  const double r = r_m_, Rg = b.ground_m, Rt = b.top_m, H = b.horizon_top_m();
  const double rho2 = std::max(0.0, (r - Rg) * (r + Rg)), rho = std::sqrt(rho2);
  PixelFrame& p = pixel_;
  p.r_m = static_cast<float>(r);
  p.mu_s = static_cast<float>(mu_s_);
  p.sin_s = static_cast<float>(sin_s_);
  p.mu_h = static_cast<float>(frame_.horizon_cosine);
  p.rho2_m2 = static_cast<float>(rho2);
  p.top_minus_r2_m2 = static_cast<float>(std::max(0.0, (Rt - r) * (Rt + r)));
  p.altitude_m = static_cast<float>(r - Rg);
  p.to_top_m = static_cast<float>(Rt - r);
  p.ground_half_inv = rho - (r - Rg) > 0.0 ? static_cast<float>(1.0 / (rho - (r - Rg))) : 0.0f;
  p.sky_half_inv = static_cast<float>(1.0 / (rho + H - (Rt - r)));
  p.ground_m = static_cast<float>(Rg), p.top_m = static_cast<float>(Rt), p.horizon_top_m = static_cast<float>(H);
  p.theta_s_max_rad = static_cast<float>(std::acos(tables_->sizes.min_sun_cosine));
  const double g = tables_->aerosol_g;
  p.phase_g = static_cast<float>(g);
  p.phase_k = static_cast<float>(3.0 / (8.0 * kPi) * (1.0 - g * g) / (2.0 + g * g));
  p.sky = frame_.sky.data(), p.sky_mu = frame_.sky_mu, p.sky_phi = frame_.sky_phi;
  p.depth = frame_.depth.data(), p.row_length_m = frame_.row_length_m.data(), p.row_length_inv = frame_.row_length_inv.data();
  p.ground_rows_inv = static_cast<float>(1.0 / std::max(1e-12, 1.0 + frame_.horizon_cosine));
  p.sky_rows_inv = static_cast<float>(1.0 / std::max(1e-12, 1.0 - frame_.horizon_cosine));
  p.rows_per_half = frame_.sizes.rows_per_half, p.distances = frame_.sizes.distances;
  p.inscatter = frame_.inscatter.data(), p.inscatter_ready = &frame_.inscatter_ready, p.inscatter_cells_ready = &frame_.inscatter_cells_ready, p.row_cosine = frame_.row_cosine.data();
  p.inscatter_phi = frame_.sizes.azimuths;
  p.air = tables_->air.data();
  p.axes = main_axes(tables_->sizes);
  const std::size_t step_phi = 6 * static_cast<std::size_t>(p.axes.mu), step_s = step_phi * p.axes.phi, step_r = step_s * p.axes.mu_s;
  for (int c = 0; c < 8; ++c) p.air_corner[c] = ((c & 4) ? step_r : 0) + ((c & 2) ? step_s : 0) + ((c & 1) ? step_phi : 0);
}

static glm::dvec3 unit(const glm::dvec3& v) {
  const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return len > 0.0 ? v / len : glm::dvec3(0, 0, 1);
}

// The per-direction forms are a batch of one (pixel_lanes.h): a view's answer does not depend on
// the form that asked (the batch normalises the direction, in float).
static ViewBatch one_view(const glm::dvec3& v, double length_m) {
  ViewBatch b;
  b.push(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z), static_cast<float>(length_m));
  b.pad();
  return b;
}

Rgb PrecomputedModel::sky_radiance(const glm::dvec3& v) const {
  RgbBatch c;
  sky_radiance_batch(one_view(v, 0.0), c);
  return c.at(0);
}

SegmentLight PrecomputedModel::segment(const glm::dvec3& v, double length_m) const {
  RgbBatch t, s;
  segment_batch(one_view(v, length_m), t, s);
  return {t.at(0), s.at(0)};
}

Rgb PrecomputedModel::sky_radiance_direct(const glm::dvec3& v) const {
  const glm::dvec3 u = unit(v);
  float c[3];
  sky_of(u.z, u.x * sin_s_ + u.z * mu_s_, c);
  return {c[0], c[1], c[2]};
}

SegmentLight PrecomputedModel::segment_direct(const glm::dvec3& v, double length_m) const {
  const glm::dvec3 u = unit(v);
  float t[3], s[3];
  segment_of(u.z, u.x * sin_s_ + u.z * mu_s_, length_m, t, s);
  return {{t[0], t[1], t[2]}, {s[0], s[1], s[2]}};
}

void PrecomputedModel::sky_radiance_batch(const ViewBatch& views, RgbBatch& radiance) const {
  precomputed_sky_batch(pixel_, views, radiance);
}

void PrecomputedModel::segment_batch(const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) const {
  precomputed_segment_batch(pixel_, views, transmittance, inscatter);
}

std::unique_ptr<AtmosphereModel> make_precomputed_model(const AtmosphereParameters& parameters,
                                                        const PrecomputedModelSettings& settings) {
  return std::make_unique<PrecomputedModel>(parameters, settings);
}

}  // namespace skyrender
