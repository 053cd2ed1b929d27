#include "core/radiative/view_table.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "core/common/math_constants.h"
#include "core/spectral/gamut.h"
#include "core/spectral/spectral_data.h"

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

const Rgb& sun_rgb() {
  static const Rgb c = spectrum_to_rgb(solar_irradiance_W_m2_nm());
  return c;
}

}  // namespace

Rgb rgb_transmittance(const Spectrum& transmittance) {
  const Rgb c = spectrum_to_rgb(transmittance * solar_irradiance_W_m2_nm());
  const Rgb& w = sun_rgb();
  return {std::clamp(c.r / w.r, 0.0f, 1.0f), std::clamp(c.g / w.g, 0.0f, 1.0f), std::clamp(c.b / w.b, 0.0f, 1.0f)};
}

double ViewTable::zenith_of_row(int row) const {
  if (row < n_.sky_zenith) return theta_h_ * warp(static_cast<double>(row) / (n_.sky_zenith - 1));
  const double x = static_cast<double>(row - n_.sky_zenith) / (n_.ground_zenith - 1);
  return kPi - (kPi - theta_h_) * warp(1.0 - x);
}

ViewTable::ViewTable(const ReferenceSolver& solver, double altitude_m, double sun_zenith_rad, const ViewTableSizes& sizes)
    : n_(sizes) {
  const Atmosphere& atm = solver.atmosphere();
  r_m_ = std::clamp(atm.ground_radius_m() + altitude_m, atm.ground_radius_m(), atm.top_radius_m());
  mu_s_ = std::cos(sun_zenith_rad);
  const double q = atm.ground_radius_m() / r_m_;
  mu_h_ = -std::sqrt(std::max(0.0, 1.0 - q * q));
  theta_h_ = std::acos(mu_h_);
  const int rows = n_.sky_zenith + n_.ground_zenith;
  nodes_.resize(static_cast<std::size_t>(rows) * n_.azimuth);
  inscatter_.resize(nodes_.size() * n_.distances);
  depth_.resize(nodes_.size() * n_.distances);
  const double ss = std::sqrt(std::max(0.0, 1.0 - mu_s_ * mu_s_));

  // Every node independent: deterministic under any scheduling.
  tbb::parallel_for(std::size_t{0}, nodes_.size(), [&](std::size_t idx) {
    const int row = static_cast<int>(idx / n_.azimuth), col = static_cast<int>(idx % n_.azimuth);
    double mu = std::cos(zenith_of_row(row));
    if (row == n_.sky_zenith - 1) mu = mu_h_ + kHorizonOffset;
    if (row == n_.sky_zenith) mu = mu_h_ - kHorizonOffset;
    mu = std::clamp(mu, -1.0, 1.0);
    const double phi = kPi * col / (n_.azimuth - 1);
    const double nu = mu * mu_s_ + std::sqrt(std::max(0.0, 1.0 - mu * mu)) * ss * std::cos(phi);
    const double D = solver.atmosphere().distance_to_boundary_m(r_m_, mu);

    // Record the cumulative in-scatter and columns at the ray's intervals, then resample.
    std::vector<double> ts = {0.0};
    std::vector<FloatSpectrum> ss_in = {FloatSpectrum(0.0f)};
    std::vector<OpticalColumns> cols = {OpticalColumns{}};
    const RayStepObserver obs = [&](double t, const FloatSpectrum& s, const OpticalColumns& c) {
      ts.push_back(t);
      ss_in.push_back(s);
      cols.push_back(c);
    };
    // The segment (no ground) and the full sky radiance (with the ground) share the march, whose
    // intervals end at the table's distances (so these are exact, not interpolated).
    std::vector<double> stops(n_.distances);
    for (int di = 0; di < n_.distances; ++di) stops[di] = D * std::pow(static_cast<double>(di) / (n_.distances - 1), 2);
    const RayAnswer full = solver.integrate(r_m_, mu, mu_s_, nu, 1e30, true, &obs, &stops);
    // Twilight spectra can lie outside the Rec.709 triangle (deep red toward the set sun: a
    // negative blue); desaturated into it at constant luminance (core/spectral/gamut.h), as the thesis sky is.
    nodes_[idx].radiance = desaturate_into_gamut(spectrum_to_rgb(full.inscatter.to_spectrum()));
    nodes_[idx].length_m = static_cast<float>(D);
    std::size_t k = 0;
    for (int di = 0; di < n_.distances; ++di) {
      const double d = stops[di];
      while (k + 2 < ts.size() && ts[k + 1] < d) ++k;
      Spectrum s, tau;
      if (ts.size() < 2 || d >= ts.back()) {
        s = ss_in.back().to_spectrum();
        tau = atm.optical_depth(cols.back());
        if (d > ts.back()) tau = atm.optical_depth(r_m_, mu, d);  // the march stopped: opaque beyond
      } else {
        // Linear between the recorded interval ends (their spacing follows the integrand).
        const double f = (d - ts[k]) / std::max(ts[k + 1] - ts[k], 1e-9);
        s = ss_in[k].to_spectrum() * (1.0 - f) + ss_in[k + 1].to_spectrum() * f;
        tau = atm.optical_depth(cols[k]) * (1.0 - f) + atm.optical_depth(cols[k + 1]) * f;
      }
      const Rgb t = rgb_transmittance(exp(tau * -1.0));
      const std::size_t o = idx * n_.distances + di;
      inscatter_[o] = desaturate_into_gamut(spectrum_to_rgb(s));
      depth_[o] = {-std::log(std::max(t.r, 1e-30f)), -std::log(std::max(t.g, 1e-30f)), -std::log(std::max(t.b, 1e-30f))};
    }
  });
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
  auto at = [&](int r, int c) { return nodes_[static_cast<std::size_t>(r) * n_.azimuth + c].radiance; };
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
      const std::size_t idx = static_cast<std::size_t>(r0 + a) * n_.azimuth + c0 + b;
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
