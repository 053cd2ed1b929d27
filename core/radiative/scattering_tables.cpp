#include "core/radiative/scattering_tables.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>

#include "core/common/binary_file_reader.h"
#include "core/common/error.h"
#include "core/common/math_constants.h"

namespace skyrender {
namespace {

constexpr char kMagic[8] = {'S', 'R', 'S', 'C', 'A', 'T', '0', '1'};

double clamp_index(double u, int n) { return std::clamp(u, 0.0, static_cast<double>(n - 1)); }

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void put_vector(std::string& out, const std::vector<T>& v) {
  put(out, static_cast<std::uint64_t>(v.size()));
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

// A table whose element count n was read: the count the sizes give, then the values.
template <class T>
std::vector<T> get_table(BinaryFileReader& in, std::uint64_t n, std::size_t expected) {
  if (n != expected) throw InputError(in.origin() + ": scattering-table file has a table of unexpected size");
  return in.get_vector<T>(n);
}

}  // namespace

double aerosol_interpolation_shape(double g, double nu) {
  // 3/(8 pi) (1 - h^2)/(2 + h^2) (1 + nu^2) / (1 + h^2 - 2 h nu)^1.5 with h = g^2.
  const double h = g * g, h2 = h * h;
  return 3.0 / (8.0 * kPi) * (1.0 - h2) / (2.0 + h2) * (1.0 + nu * nu) / std::pow(1.0 + h2 - 2.0 * h * nu, 1.5);
}

TableSizes TableSizes::scaled(double s) {
  TableSizes n;
  auto sc = [s](int v, int min) { return std::max(min, static_cast<int>(std::lround(v * s))); };
  n.r = sc(n.r, 4);
  n.mu_s = sc(n.mu_s, 4);
  n.mu = sc(n.mu, 4);
  n.quad_up = sc(n.quad_up, 2);
  n.quad_limb = sc(n.quad_limb, 1);
  n.quad_down = sc(n.quad_down, 2);
  n.quad_phi = 2 * sc(n.quad_phi / 2, 2);  // even: the azimuths pair up as +phi, -phi
  n.phi = n.quad_phi / 2 + 1;              // the outgoing azimuths are the incoming ones in [0, pi]
  return n;
}

// Altitude of the radius nodes: z = h0 ((1 + Z / h0)^x - 1), x uniform in [0, 1], h0 = 100 m:
// equally spaced in log(1 + z / h0), i.e. 40 m apart at the ground, ~0.4 z higher up. Why so dense
// at the ground: the radiance of near-horizontal directions changes within metres of it (looking
// slightly down, the ground at z = 0, hazy air a few km long just above), and A_M of those
// directions is far from linear in r there. Measured at T = 10, sun 45 deg, view 80/90 deg from
// the ground: h0 = 500 m (143 m at the ground) gave 0.2-0.7 % less sky radiance than h0 = 20, 50
// or 100 m (which agree within 0.05 %), and the Monte Carlo sides with the latter.
constexpr double kRadiusWarp_m = 100.0;

TableGrid::TableGrid(const TableSizes& sizes, double ground_radius_m, double top_radius_m)
    : n_(sizes), Rg_(ground_radius_m), Rt_(top_radius_m), log_top_(std::log1p((Rt_ - Rg_) / kRadiusWarp_m)) {}

double TableGrid::r_at(int i) const {
  const double x = static_cast<double>(i) / (n_.r - 1);
  return Rg_ + kRadiusWarp_m * (std::pow(1.0 + (Rt_ - Rg_) / kRadiusWarp_m, x) - 1.0);
}
// Sun zenith nodes: uniform in a warped angle U(theta_s), piecewise linear and continuous, one unit
// per kSunWarp[i].degrees_per_unit on each band (sun_warp_units below); with the default 53
// nodes, 5 deg apart up to 80 deg, 1 deg to 88, 0.5 deg to 96, 1 deg to 104, 4 deg to 120. Why:
// near the terminator the radiance at a point falls by orders of magnitude within a few degrees
// of sun angle (the point's sun sets at 90-92.5 deg from 0-6 km, 97.8 deg at 60 km), and linear
// interpolation across it overestimated the order-2 density. Measured against the Monte Carlo,
// views through the Earth's shadow (observer 6 km, sun 90 deg, 180 deg from the sun, order 2):
// +49 % at 400 nm with 24 nodes uniform in angle (5.2 deg), +16 % with 48, +6 % with 96; 1 deg
// nodes over 80-104 deg gave +4 to +6 %, 0.5 deg +3 to +5 % (the Monte Carlo's own 2 %); from 1 km
// with the sun at 92 deg, 1 deg nodes still left +8 to +10 % at 700 nm toward the sun, 0.5 deg
// within 3 % (tests/radiative/earth_shadow_test.cpp).
namespace {
struct SunWarpBand {
  double end_deg, degrees_per_unit;
};
constexpr SunWarpBand kSunWarp[] = {{80.0, 5.0}, {88.0, 1.0}, {96.0, 0.5}, {104.0, 1.0}, {120.0, 4.0}};

// U(theta_s) and its inverse; U(120 deg) = kSunWarpUnits.
double sun_warp_units(double theta_deg) {
  double u = 0.0, start = 0.0;
  for (const SunWarpBand& b : kSunWarp) {
    if (theta_deg <= b.end_deg) return u + (theta_deg - start) / b.degrees_per_unit;
    u += (b.end_deg - start) / b.degrees_per_unit;
    start = b.end_deg;
  }
  return u;
}
double sun_warp_degrees(double units) {
  double u = 0.0, start = 0.0;
  for (const SunWarpBand& b : kSunWarp) {
    const double width = (b.end_deg - start) / b.degrees_per_unit;
    if (units <= u + width) return start + (units - u) * b.degrees_per_unit;
    u += width;
    start = b.end_deg;
  }
  return start;
}
const double kSunWarpUnits = sun_warp_units(kSunWarp[std::size(kSunWarp) - 1].end_deg);
}  // namespace

double TableGrid::mu_s_at(int j) const {
  return std::cos(sun_warp_degrees(kSunWarpUnits * j / (n_.mu_s - 1)) * kDegToRad);
}
// Outgoing view zenith nodes: the elevation e = (pi/2) sign(y) |y|^1.5, y uniform in [-1, 1], so the
// nodes are ~6 times denser at the horizon (where the aerosol convolution of the sky/ground jump
// varies fastest) than at the zenith and nadir.
double TableGrid::mu_at(int k) const {
  const double y = 1.0 - 2.0 * k / (n_.mu - 1);
  return std::sin(0.5 * kPi * std::copysign(std::pow(std::abs(y), 1.5), y));
}
double TableGrid::phi_at(int l) const { return kPi * l / (n_.phi - 1); }

double TableGrid::r_index(double r_m) const {
  const double z = std::clamp(r_m - Rg_, 0.0, Rt_ - Rg_);
  const double x = std::log1p(z / kRadiusWarp_m) / log_top_;
  return clamp_index(x * (n_.r - 1), n_.r);
}
double TableGrid::mu_s_index(double mu_s) const {
  const double theta_deg = std::acos(std::clamp(mu_s, -1.0, 1.0)) * kRadToDeg;
  return clamp_index(sun_warp_units(theta_deg) / kSunWarpUnits * (n_.mu_s - 1), n_.mu_s);
}
double TableGrid::mu_index(double mu) const {
  const double e = std::asin(std::clamp(mu, -1.0, 1.0)) / (0.5 * kPi);  // elevation / (pi/2)
  const double y = std::copysign(std::pow(std::abs(e), 1.0 / 1.5), e);
  return clamp_index((1.0 - y) * 0.5 * (n_.mu - 1), n_.mu);
}
double TableGrid::phi_index(double phi_rad) const { return clamp_index(phi_rad / kPi * (n_.phi - 1), n_.phi); }

std::string ScatteringTables::serialize() const {
  std::string out(kMagic, sizeof(kMagic));
  put(out, sizes);
  put(out, static_cast<std::int32_t>(orders));
  put_vector(out, moments);
  put_vector(out, aerosol);
  put_vector(out, sky_irradiance);
  put_vector(out, ground_sky_irradiance);
  return out;
}

ScatteringTables ScatteringTables::read(BinaryFileReader& in) {
  char magic[sizeof(kMagic)];
  in.take(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0)
    throw InputError(in.origin() + ": not a skyrender scattering-table file (bad magic)");
  ScatteringTables t;
  t.sizes = in.get<TableSizes>();
  t.orders = in.get<std::int32_t>();
  const TableSizes& n = t.sizes;
  if (n.r < 2 || n.mu_s < 2 || n.mu < 2 || n.phi < 2 || n.r > 4096 || n.mu_s > 4096 || n.mu > 4096 || n.phi > 4096)
    throw InputError(in.origin() + ": scattering-table file has implausible sizes");
  const std::size_t nodes = static_cast<std::size_t>(n.r) * n.mu_s;
  // Tables of single scattering alone have no moments and no A_M.
  const auto m = in.get<std::uint64_t>();
  t.moments = get_table<RadianceMoments>(in, m, m == 0 ? 0 : nodes);
  t.aerosol = get_table<FloatSpectrum>(in, in.get<std::uint64_t>(), m == 0 ? 0 : nodes * n.mu * n.phi);
  t.sky_irradiance = get_table<FloatSpectrum>(in, in.get<std::uint64_t>(), nodes);
  t.ground_sky_irradiance = get_table<FloatSpectrum>(in, in.get<std::uint64_t>(), n.mu_s);
  if (in.left() != 0) throw InputError(in.origin() + ": scattering-table file has trailing bytes");
  return t;
}

}  // namespace skyrender
