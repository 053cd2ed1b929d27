#include "core/radiative/view_table.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "core/common/math_constants.h"
#include "core/radiative/spectral_clones.h"
#include "core/spectral/gamut.h"

namespace skyrender {
namespace {

constexpr double kHorizonOffset = 1e-7;  // nodes at the horizon sit this far (in mu) on their side

// Position in [0, 1] of a block's nodes: x + 0.6 x (1 - x) in reverse, i.e. a spacing 4 times finer
// at the horizon (x = 1) than at the block's far end (x = 0).
double warp(double x) { return x + 0.6 * x * (1.0 - x); }
double unwarp(double y) {
  // Solve 0.6 x^2 - 1.6 x + y = 0 for x in [0, 1].
  return (1.6 - std::sqrt(std::max(0.0, 2.56 - 2.4 * y))) / 1.2;
}

}  // namespace

double ViewTable::zenith_of_row(int row) const {
  if (row < n_.sky_zenith) return theta_h_ * warp(static_cast<double>(row) / (n_.sky_zenith - 1));
  const double x = static_cast<double>(row - n_.sky_zenith) / (n_.ground_zenith - 1);
  return kPi - (kPi - theta_h_) * warp(1.0 - x);
}

ViewTable::ViewTable(const ReferenceSolver& solver, double altitude_m, double sun_zenith_rad, const ViewTableSizes& sizes)
    : solver_(solver),
      n_(sizes),
      rayleigh_(solver.atmosphere().rayleigh_scattering_ground()),
      aerosol_extinction_(solver.atmosphere().aerosol_extinction_ground()),
      ozone_(solver.atmosphere().ozone_absorption_peak()) {
  const std::size_t nodes = static_cast<std::size_t>(n_.sky_zenith + n_.ground_zenith) * n_.azimuth;
  radiance_ready_ = OnceEach(nodes);
  distances_ready_ = OnceEach(nodes);
  nodes_.resize(nodes);
  inscatter_.resize(nodes * n_.distances);
  depth_.resize(nodes * n_.distances);
  move_observer(altitude_m, sun_zenith_rad);
}

void ViewTable::move_observer(double altitude_m, double sun_zenith_rad) {
  const Atmosphere& atm = solver_.atmosphere();
  r_m_ = std::clamp(atm.ground_radius_m() + altitude_m, atm.ground_radius_m(), atm.top_radius_m());
  mu_s_ = std::cos(sun_zenith_rad);
  sin_s_ = std::sqrt(std::max(0.0, 1.0 - mu_s_ * mu_s_));
  const double q = atm.ground_radius_m() / r_m_;
  mu_h_ = -std::sqrt(std::max(0.0, 1.0 - q * q));
  theta_h_ = std::acos(mu_h_);
  radiance_ready_.reset();
  distances_ready_.reset();
}

void ViewTable::fill() const {
  tbb::parallel_for(std::size_t{0}, nodes_.size(), [&](std::size_t idx) {
    radiance_ready_.ensure(idx, [&] { compute_radiance(idx); });
    distances_ready_.ensure(idx, [&] { compute_distances(idx); });
  });
}

std::size_t ViewTable::with_radiance(int row, int col) const {
  const std::size_t idx = static_cast<std::size_t>(row) * n_.azimuth + col;
  radiance_ready_.ensure(idx, [&] { compute_radiance(idx); });
  return idx;
}

std::size_t ViewTable::with_distances(int row, int col) const {
  const std::size_t idx = static_cast<std::size_t>(row) * n_.azimuth + col;
  distances_ready_.ensure(idx, [&] { compute_distances(idx); });
  return idx;
}

void ViewTable::node_direction(std::size_t idx, double& mu, double& nu) const {
  const int row = static_cast<int>(idx / n_.azimuth), col = static_cast<int>(idx % n_.azimuth);
  mu = std::cos(zenith_of_row(row));
  if (row == n_.sky_zenith - 1) mu = mu_h_ + kHorizonOffset;
  if (row == n_.sky_zenith) mu = mu_h_ - kHorizonOffset;
  mu = std::clamp(mu, -1.0, 1.0);
  const double phi = kPi * col / (n_.azimuth - 1);
  nu = mu * mu_s_ + std::sqrt(std::max(0.0, 1.0 - mu * mu)) * sin_s_ * std::cos(phi);
}

SKYRENDER_SPECTRAL_CLONES
void ViewTable::store(std::size_t idx, int di, const FloatSpectrum& inscatter, const OpticalColumns& c) const {
  const float m = static_cast<float>(c.molecular_m), a = static_cast<float>(c.aerosol_m), o = static_cast<float>(c.ozone_m);
  FloatSpectrum transmittance;
  for (std::size_t i = 0; i < kSpectrumSamples; ++i)
    transmittance.v[i] = exp_neg(rayleigh_.v[i] * m + aerosol_extinction_.v[i] * a + ozone_.v[i] * o);
  const Rgb t = rgb_transmittance_f(transmittance);
  const std::size_t k = idx * n_.distances + di;
  // Twilight spectra can lie outside the Rec.709 triangle (deep red toward the set sun: a
  // negative blue); desaturated into it at constant luminance (core/spectral/gamut.h), as the thesis sky is.
  inscatter_[k] = desaturate_into_gamut(rgb_radiance_f(inscatter));
  depth_[k] = {-std::log(std::max(t.r, 1e-30f)), -std::log(std::max(t.g, 1e-30f)), -std::log(std::max(t.b, 1e-30f))};
}

void ViewTable::compute_radiance(std::size_t idx) const {
  double mu, nu;
  node_direction(idx, mu, nu);
  // The whole ray with the ground: the solver's sky radiance there (sky_spectrum's march).
  const RayAnswer full = solver_.integrate(r_m_, mu, mu_s_, nu, 1e30, true);
  // Twilight spectra can lie outside the Rec.709 triangle (deep red toward the set sun: a
  // negative blue); desaturated into it at constant luminance (core/spectral/gamut.h), as the thesis sky is.
  nodes_[idx].radiance = desaturate_into_gamut(rgb_radiance_f(full.inscatter));
}

void ViewTable::compute_distances(std::size_t idx) const {
  const Atmosphere& atm = solver_.atmosphere();
  double mu, nu;
  node_direction(idx, mu, nu);
  const double D = atm.distance_to_boundary_m(r_m_, mu);
  // The march's intervals end at the table's distances (they are break points of the march), so
  // the observer sees every distance node exactly. A node between two interval ends would be
  // linear between them (their spacing follows the integrand).
  std::vector<double> stops(n_.distances);
  for (int di = 0; di < n_.distances; ++di) stops[di] = D * std::pow(static_cast<double>(di) / (n_.distances - 1), 2);
  store(idx, 0, FloatSpectrum(0.0f), OpticalColumns{});
  int next = 1;
  double t_prev = 0.0;
  FloatSpectrum s_prev(0.0f);
  OpticalColumns c_prev;
  const RayStepObserver obs = [&](double t, const FloatSpectrum& s, const OpticalColumns& c) {
    for (; next < n_.distances && stops[next] <= t; ++next) {
      const double f = std::clamp((stops[next] - t_prev) / std::max(t - t_prev, 1e-9), 0.0, 1.0);
      FloatSpectrum si = s_prev * static_cast<float>(1.0 - f);
      si.add_scaled(s, static_cast<float>(f));
      store(idx, next, si, (1.0 - f) * c_prev + f * c);
    }
    t_prev = t, s_prev = s, c_prev = c;
  };
  // Named, not discarded: GCC 12 misaligned a discarded RayAnswer (64-byte aligned) temporary.
  const RayAnswer along = solver_.integrate(r_m_, mu, mu_s_, nu, D, false, &obs, &stops);
  (void)along;
  nodes_[idx].length_m = static_cast<float>(D);
  // Distances the march did not reach: it stopped where the ray became opaque (the in-scatter is
  // complete; the depth is the exact one, opaque beyond), or the last one by rounding.
  for (; next < n_.distances; ++next)
    store(idx, next, s_prev, stops[next] > t_prev ? atm.columns(r_m_, mu, stops[next]) : c_prev);
}

void ViewTable::locate(const glm::dvec3& view, int& row0, float& frow, int& col0, float& fcol) const {
  const double len = std::sqrt(view.x * view.x + view.y * view.y + view.z * view.z);
  const double mu = len > 0.0 ? std::clamp(view.z / len, -1.0, 1.0) : 1.0;
  const double theta = std::acos(mu);
  double row;
  if (mu >= mu_h_) {
    row = unwarp(std::clamp(theta / theta_h_, 0.0, 1.0)) * (n_.sky_zenith - 1);
    row0 = std::min(static_cast<int>(row), n_.sky_zenith - 2);
  } else {
    const double y = std::clamp((kPi - theta) / (kPi - theta_h_), 0.0, 1.0);
    row = n_.sky_zenith + (1.0 - unwarp(y)) * (n_.ground_zenith - 1);
    row0 = std::clamp(static_cast<int>(row), n_.sky_zenith, n_.sky_zenith + n_.ground_zenith - 2);
  }
  frow = static_cast<float>(std::clamp(row - row0, 0.0, 1.0));
  const double phi = std::atan2(std::abs(view.y), view.x);  // [0, pi]
  const double col = phi / kPi * (n_.azimuth - 1);
  col0 = std::min(static_cast<int>(col), n_.azimuth - 2);
  fcol = static_cast<float>(std::clamp(col - col0, 0.0, 1.0));
}

Rgb ViewTable::sky_radiance(const glm::dvec3& view) const {
  int r0, c0;
  float fr, fc;
  locate(view, r0, fr, c0, fc);
  auto at = [&](int r, int c) { return nodes_[with_radiance(r, c)].radiance; };
  return (at(r0, c0) * (1 - fc) + at(r0, c0 + 1) * fc) * (1 - fr) + (at(r0 + 1, c0) * (1 - fc) + at(r0 + 1, c0 + 1) * fc) * fr;
}

SegmentLight ViewTable::segment(const glm::dvec3& view, double length_m) const {
  int r0, c0;
  float fr, fc;
  locate(view, r0, fr, c0, fc);
  Rgb in(0.0f), depth(0.0f);
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      const float w = (a ? fr : 1 - fr) * (b ? fc : 1 - fc);
      if (w == 0.0f) continue;
      const std::size_t idx = with_distances(r0 + a, c0 + b);
      const double D = nodes_[idx].length_m;
      const double x = D > 0.0 ? std::sqrt(std::clamp(length_m / D, 0.0, 1.0)) * (n_.distances - 1) : 0.0;
      const int k = std::min(static_cast<int>(x), n_.distances - 2);
      // Linear in distance between the two nodes (the in-scatter grows about linearly in d there).
      const double xk = static_cast<double>(k) / (n_.distances - 1), xk1 = static_cast<double>(k + 1) / (n_.distances - 1);
      const double dk = D * xk * xk, dk1 = D * xk1 * xk1;
      const float f = static_cast<float>(std::clamp((std::min(length_m, D) - dk) / std::max(dk1 - dk, 1e-9), 0.0, 1.0));
      const std::size_t o = idx * n_.distances + k;
      in += (inscatter_[o] * (1 - f) + inscatter_[o + 1] * f) * w;
      depth += (depth_[o] * (1 - f) + depth_[o + 1] * f) * w;
    }
  }
  SegmentLight s;
  s.inscatter = in;
  s.transmittance = {std::exp(-depth.r), std::exp(-depth.g), std::exp(-depth.b)};
  return s;
}

}  // namespace skyrender
