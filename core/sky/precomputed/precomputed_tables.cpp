#include "core/sky/precomputed/precomputed_tables.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <tbb/parallel_for.h>

#include "core/common/binary_file_reader.h"
#include "core/common/error.h"
#include "core/common/math_constants.h"
#include "core/radiative/reference_solver.h"
#include "core/sky/precomputed/table_lookup.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

// Table nodes sit this far (in mu) on their side of the geometric horizon, so that the horizon
// node of the sky half is a ray that misses the ground and that of the ground half one that meets it.
constexpr double kHorizonOffset = 1e-7;
constexpr char kMagic[8] = {'S', 'K', 'Y', 'P', 'R', 'E', '0', '2'};

// The state of the node (i_r, i_mu_s, i_phi, i_mu) of a grid: r, mu, mu_s and
// nu = mu mu_s + sqrt((1 - mu^2)(1 - mu_s^2)) cos phi, phi = pi i_phi / (n_phi - 1) the view's
// azimuth from the sun's. Why the azimuth, not Bruneton's nu: every (mu, mu_s, phi) is a ray,
// while a nu node outside what (mu, mu_s) allow must be clamped, so the corners of a cell near the
// zenith were rays at other angles from the sun (measured at 3 km, sun 60 deg: the sky 10 % low at
// 20 deg from the zenith opposite the sun with 16 nu nodes).
struct NodeRay {
  double r, mu, mu_s, nu;
  bool meets_ground;
};
NodeRay node_ray(const TableAxes& a, const BrunetonRadii& b, double min_sun_cosine, int ir, int is, int iphi, int imu) {
  NodeRay n;
  n.r = std::clamp(radius_from_unit(static_cast<double>(ir) / (a.r - 1), b), b.ground_m, b.top_m);
  const int half = a.mu / 2;
  n.meets_ground = imu < half;
  const double x = static_cast<double>(n.meets_ground ? imu : imu - half) / (half - 1);
  n.mu = view_cosine_from_unit(x, n.r, n.meets_ground, b);
  const double q = b.ground_m / n.r;
  const double mu_h = -std::sqrt(std::max(0.0, 1.0 - q * q));
  n.mu = n.meets_ground ? std::min(n.mu, mu_h - kHorizonOffset) : std::max(n.mu, mu_h + kHorizonOffset);
  n.mu = std::clamp(n.mu, -1.0, 1.0);
  n.mu_s = sun_cosine_from_unit(static_cast<double>(is) / (a.mu_s - 1), min_sun_cosine, b);
  const double s = std::sqrt(std::max(0.0, (1.0 - n.mu * n.mu) * (1.0 - n.mu_s * n.mu_s)));
  n.nu = std::clamp(n.mu * n.mu_s + s * std::cos(kPi * iphi / (a.phi - 1)), -1.0, 1.0);
  return n;
}

// The sun at the zenith (sun node 0: theta_s = 0, mu_s = cos 0 = 1 exactly) makes
// nu = mu whatever the azimuth, so the phi nodes of that sun are one and the same ray: it is traced
// at phi node 0 and its floats copied to the others (the same bits as tracing each; 1/mu_s of the
// rays, less one in phi, not traced). In [r][mu_s][phi][mu] order the node at phi 0 is iphi * mu
// entries before.
bool repeats_the_zenith_sun_ray(int is, int iphi) { return is == 0 && iphi > 0; }
void copy_the_zenith_sun_rays(const TableAxes& a, int floats_per_node, std::vector<float>& v) {
  for (int ir = 0; ir < a.r; ++ir)
    for (int iphi = 1; iphi < a.phi; ++iphi) {
      const std::size_t first = static_cast<std::size_t>(ir) * a.mu_s * a.phi * a.mu;  // is = 0, iphi = 0
      const std::size_t from = floats_per_node * first, to = floats_per_node * (first + static_cast<std::size_t>(iphi) * a.mu);
      std::copy_n(v.begin() + from, floats_per_node * a.mu, v.begin() + to);
    }
}

void put_rgb(std::vector<float>& v, std::size_t node, const Rgb& c) {
  v[3 * node] = c.r, v[3 * node + 1] = c.g, v[3 * node + 2] = c.b;
}

// M of one node: the trapezoid rule over the ends of the solver's own intervals along the ray (its
// step rule: no taller than 600 m + 0.3 z, no longer than a blue mean free path), where the
// observer gives the columns from the start, so T(x, p) = exp(-tau(columns)) exactly;
// T_sun(p) from the column table, zero where the sun is below p's geometric horizon (the Earth's
// shadow). The integrand n_a(z_p) T(x, p) T_sun(p) times the constant beta_a,sca(0) E_sun.
FloatSpectrum single_mie_without_phase(const ReferenceSolver& solver, const NodeRay& n) {
  const Atmosphere& atm = solver.atmosphere();
  const FloatSpectrum bR(atm.rayleigh_scattering_ground()), bA(atm.aerosol_extinction_ground()), bO(atm.ozone_absorption_peak());
  auto depth = [&](const OpticalColumns& c) {
    return bR * static_cast<float>(c.molecular_m) + bA * static_cast<float>(c.aerosol_m) + bO * static_cast<float>(c.ozone_m);
  };
  auto integrand = [&](double t, const OpticalColumns& c) {
    const double rp = std::sqrt(std::max(atm.ground_radius_m() * atm.ground_radius_m(), t * t + 2.0 * n.r * n.mu * t + n.r * n.r));
    const double mu_sp = std::clamp((n.r * n.mu_s + t * n.nu) / rp, -1.0, 1.0);
    if (atm.ray_hits_ground(rp, mu_sp)) return FloatSpectrum(0.0f);
    const FloatSpectrum tau = depth(c) + depth(atm.column_table().to_top(rp, mu_sp));
    return exp_neg(tau) * static_cast<float>(atm.aerosol_density(rp - atm.ground_radius_m()));
  };
  FloatSpectrum sum(0.0f), previous = integrand(0.0, OpticalColumns{});
  double t_previous = 0.0;
  const RayStepObserver obs = [&](double t, const FloatSpectrum&, const OpticalColumns& c) {
    const FloatSpectrum f = integrand(t, c);
    sum.add_scaled(previous + f, static_cast<float>(0.5 * (t - t_previous)));
    previous = f;
    t_previous = t;
  };
  // The solver's steps and columns along the ray (its single-scattering march: no table reads).
  // Named, not discarded: GCC 12 gave the discarded 64-byte-aligned RayAnswer a 16-byte-aligned
  // slot, and the AVX2 clone's aligned stores into it faulted.
  const RayAnswer march = solver.integrate_single_scattering(n.r, n.mu, n.mu_s, n.nu, 1e30, &obs);
  (void)march;
  const FloatSpectrum k(atm.aerosol_extinction_ground() * atm.aerosol_single_scattering_albedo() * solar_irradiance_W_m2_nm());
  return sum * k;
}

}  // namespace

std::string PrecomputedSizes::describe() const {
  return "r" + std::to_string(r) + " mu" + std::to_string(mu) + " mu_s" + std::to_string(mu_s) + " phi" + std::to_string(phi) +
         " mie r" + std::to_string(mie_r) + " mu" + std::to_string(mie_mu) + " mu_s" + std::to_string(mie_mu_s) + " phi" +
         std::to_string(mie_phi);
}

PrecomputedTables build_precomputed_tables(const ReferenceSolver& solver, const PrecomputedSizes& sizes) {
  const Atmosphere& atm = solver.atmosphere();
  if (sizes.r < 2 || sizes.mu < 4 || sizes.mu % 2 || sizes.mu_s < 2 || sizes.phi < 2 || sizes.mie_r < 2 || sizes.mie_mu < 4 ||
      sizes.mie_mu % 2 || sizes.mie_mu_s < 2 || sizes.mie_phi < 2 )
    throw InputError("precomputed: table sizes must have >= 2 nodes per axis and an even number of view nodes (>= 4)");
  PrecomputedTables t;
  t.sizes = sizes;
  t.radii = {atm.ground_radius_m(), atm.top_radius_m()};
  t.aerosol_g = atm.parameters().aerosol_g;
  const TableAxes main_axes{sizes.r, sizes.mu_s, sizes.phi, sizes.mu};
  const TableAxes mie_axes{sizes.mie_r, sizes.mie_mu_s, sizes.mie_phi, sizes.mie_mu};

  // M first (rest subtracts it).
  std::vector<float> mie(3 * mie_axes.count(), 0.0f);
  tbb::parallel_for(std::size_t{0}, mie_axes.count(), [&](std::size_t idx) {
    int ir, is, inu, imu;
    mie_axes.split(idx, ir, is, inu, imu);
    if (repeats_the_zenith_sun_ray(is, inu)) return;
    const NodeRay n = node_ray(mie_axes, t.radii, sizes.min_sun_cosine, ir, is, inu, imu);
    put_rgb(mie, idx, spectrum_to_rgb(single_mie_without_phase(solver, n).to_spectrum()));
  });
  copy_the_zenith_sun_rays(mie_axes, 3, mie);

  // rest and ground: one solver ray per node, with the ground; the observer's last cumulative
  // in-scatter is the ray's without the ground.
  t.air.assign(6 * main_axes.count(), 0.0f);
  t.ground.assign(3 * main_axes.count(), 0.0f);
  const TableReader<3> mie_reader(mie, mie_axes, t.radii, sizes.min_sun_cosine);
  tbb::parallel_for(std::size_t{0}, main_axes.count(), [&](std::size_t idx) {
    int ir, is, inu, imu;
    main_axes.split(idx, ir, is, inu, imu);
    if (repeats_the_zenith_sun_ray(is, inu)) return;
    const NodeRay n = node_ray(main_axes, t.radii, sizes.min_sun_cosine, ir, is, inu, imu);
    FloatSpectrum air(0.0f);
    const RayStepObserver obs = [&](double, const FloatSpectrum& s, const OpticalColumns&) { air = s; };
    const RayAnswer full = solver.integrate(n.r, n.mu, n.mu_s, n.nu, 1e30, true, &obs);
    const Rgb air_rgb = spectrum_to_rgb(air.to_spectrum());
    const Rgb ground_rgb = full.ends_on_ground ? spectrum_to_rgb(full.inscatter.to_spectrum()) - air_rgb : Rgb(0.0f);
    float m[3];
    mie_reader.read(n.r, n.mu, n.mu_s, n.nu, n.meets_ground, m);
    const float p = static_cast<float>(atm.aerosol_phase(n.nu));
    float* a = t.air.data() + 6 * idx;
    a[0] = air_rgb.r - p * m[0], a[1] = air_rgb.g - p * m[1], a[2] = air_rgb.b - p * m[2];
    a[3] = m[0], a[4] = m[1], a[5] = m[2];
    put_rgb(t.ground, idx, {std::max(0.0f, ground_rgb.r), std::max(0.0f, ground_rgb.g), std::max(0.0f, ground_rgb.b)});
  });
  copy_the_zenith_sun_rays(main_axes, 6, t.air);
  copy_the_zenith_sun_rays(main_axes, 3, t.ground);
  return t;
}

namespace {
void append(std::string& s, const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); }
void append_floats(std::string& s, const std::vector<float>& v) {
  const std::uint64_t n = v.size();
  append(s, &n, sizeof n);
  append(s, v.data(), v.size() * sizeof(float));
}
}  // namespace

std::string PrecomputedTables::serialize(const std::string& key) const {
  std::string s;
  append(s, kMagic, sizeof kMagic);
  const std::uint64_t key_size = key.size();
  append(s, &key_size, sizeof key_size);
  s += key;
  for (const std::vector<float>* v : {&air, &ground}) append_floats(s, *v);
  return s;
}

PrecomputedTables PrecomputedTables::read(const std::filesystem::path& file, const std::string& key) {
  BinaryFileReader in(file, "precomputed tables");
  char magic[8];
  in.take(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof magic) != 0) throw InputError(in.origin() + ": not precomputed tables");
  const auto key_size = in.get<std::uint64_t>();
  if (key_size != key.size()) throw InputError(in.origin() + ": precomputed tables of other inputs");
  std::string stored(key_size, '\0');
  in.take(stored.data(), key_size);
  if (stored != key) throw InputError(in.origin() + ": precomputed tables of other inputs");
  PrecomputedTables t;
  for (std::vector<float>* v : {&t.air, &t.ground}) *v = in.get_vector<float>(in.get<std::uint64_t>());
  if (in.left() != 0) throw InputError(in.origin() + ": trailing bytes after the precomputed tables");
  return t;
}

}  // namespace skyrender
