#include "core/atmosphere/atmosphere.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "core/atmosphere/aerosol_amount.h"
#include "core/common/earth.h"
#include "core/common/error.h"
#include "core/common/text.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

constexpr double kDobsonUnit_per_m2 = 2.687e20;  // molecules m^-2 in one Dobson unit

// Size of the table of columns to the top (Bruneton 2017's 256 x 64 doubled in mu: the error of
// transmittance_to_top() it gives is measured in tests/atmosphere/atmosphere_test.cpp).
constexpr int kColumnTableMu = 512, kColumnTableR = 128;

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 8> kGlX = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                        0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kGlW = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                        0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

void check(bool ok, const std::string& what) {
  if (!ok) throw InputError("atmosphere parameters: " + what);
}

}  // namespace

Atmosphere::Atmosphere(const AtmosphereParameters& parameters)
    : p_(parameters), molecular_(parameters.molecular_profile, parameters.rayleigh_scale_height_m) {
  check(p_.ground_radius_m > 0.0, "ground_radius_m must be > 0 (got " + format_number(p_.ground_radius_m) + ")");
  check(p_.top_radius_m > p_.ground_radius_m, "top_radius_m must exceed ground_radius_m (got " + format_number(p_.top_radius_m) + ")");
  check(p_.rayleigh_beta_1um_per_m >= 0.0, "rayleigh_beta_1um_per_m must be >= 0");
  check(p_.rayleigh_scale_height_m > 0.0, "rayleigh_scale_height_m must be > 0");
  check(p_.turbidity >= 1.0, "turbidity must be >= 1 (got " + format_number(p_.turbidity) + ")");
  check(p_.aerosol_scale_height_m > 0.0, "aerosol_scale_height_m must be > 0");
  check(p_.aerosol_single_scattering_albedo >= 0.0 && p_.aerosol_single_scattering_albedo <= 1.0,
        "aerosol_single_scattering_albedo must be in [0, 1]");
  check(p_.aerosol_g > -1.0 && p_.aerosol_g < 1.0, "aerosol_g must be in (-1, 1)");
  check(p_.ozone_column_du >= 0.0, "ozone_column_du must be >= 0");
  check(p_.ground_albedo >= 0.0 && p_.ground_albedo <= 1.0, "ground_albedo must be in [0, 1]");

  // beta_R(lambda, 0) = beta_1um * (lambda / 1 um)^-4.
  for (std::size_t i = 0; i < kSpectrumSamples; ++i)
    rayleigh_ground_[i] = p_.rayleigh_beta_1um_per_m * std::pow(wavelength_nm(i) / 1000.0, -4.0);
  // n_O3,peak = column * 2.687e20 / 15 km (the tent's area is 15 km times its peak).
  const double ozone_peak_per_m3 = p_.ozone_column_du * kDobsonUnit_per_m2 / (kOzoneTop_m - kOzonePeak_m);
  ozone_abs_peak_ = ozone_cross_section_m2() * ozone_peak_per_m3;

  const double Rg = p_.ground_radius_m, Rt = p_.top_radius_m;
  // The table computes its rows when first read, possibly after this Atmosphere is gone: the
  // function owns a copy of it, taken before the table exists (so no copy refers to itself).
  auto exact = [profile = *this, Rt](double r, double mu) {
    const double disc = std::max(0.0, r * r * (mu * mu - 1.0) + Rt * Rt);
    return profile.columns(r, mu, std::max(0.0, -r * mu + std::sqrt(disc)));
  };
  table_ = std::make_shared<const OpticalColumnTable>(Rg, Rt, kColumnTableMu, kColumnTableR, exact);
  set_aerosols();
}

void Atmosphere::set_aerosols() {
  // tau_a(550) = (T - 1) tau_R(550) (aerosol_amount.h).
  aerosol_tau_550_ = skyrender::aerosol_optical_depth_550(p_);
  // beta_a,ext(lambda, 0) = tau_a(550) (lambda / 550)^-alpha / H_a   (Angstrom law).
  for (std::size_t i = 0; i < kSpectrumSamples; ++i)
    aerosol_ext_ground_[i] = aerosol_tau_550_ * std::pow(wavelength_nm(i) / 550.0, -p_.angstrom_alpha) / p_.aerosol_scale_height_m;
}

Atmosphere Atmosphere::with_turbidity(double turbidity) const {
  check(turbidity >= 1.0, "turbidity must be >= 1 (got " + format_number(turbidity) + ")");
  Atmosphere a = *this;
  a.p_.turbidity = turbidity;
  a.set_aerosols();
  return a;
}

double Atmosphere::aerosol_density(double z_m) const { return std::exp(-std::max(z_m, 0.0) / p_.aerosol_scale_height_m); }

Spectrum Atmosphere::extinction(double z_m) const {
  return rayleigh_scattering(z_m) + aerosol_extinction(z_m) + ozone_absorption(z_m);
}

double Atmosphere::rayleigh_phase(double cos_theta) { return 3.0 / (16.0 * kPi) * (1.0 + cos_theta * cos_theta); }

double Atmosphere::aerosol_phase(double cos_theta) const {
  const double g = p_.aerosol_g, g2 = g * g;
  const double k = 3.0 / (8.0 * kPi) * (1.0 - g2) / (2.0 + g2);
  return k * (1.0 + cos_theta * cos_theta) / std::pow(1.0 + g2 - 2.0 * g * cos_theta, 1.5);
}

bool Atmosphere::ray_hits_ground(double r_m, double mu) const {
  const double Rg = p_.ground_radius_m;
  return mu < 0.0 && r_m * r_m * (mu * mu - 1.0) + Rg * Rg >= 0.0;
}

double Atmosphere::distance_to_ground_m(double r_m, double mu) const {
  if (!ray_hits_ground(r_m, mu)) return -1.0;
  const double Rg = p_.ground_radius_m;
  const double disc = std::max(0.0, r_m * r_m * (mu * mu - 1.0) + Rg * Rg);
  return std::max(0.0, -r_m * mu - std::sqrt(disc));
}

double Atmosphere::distance_to_top_m(double r_m, double mu) const {
  const double Rt = p_.top_radius_m;
  const double disc = std::max(0.0, r_m * r_m * (mu * mu - 1.0) + Rt * Rt);
  return std::max(0.0, -r_m * mu + std::sqrt(disc));
}

double Atmosphere::distance_to_boundary_m(double r_m, double mu) const {
  return ray_hits_ground(r_m, mu) ? distance_to_ground_m(r_m, mu) : distance_to_top_m(r_m, mu);
}

OpticalColumns Atmosphere::columns(double r_m, double mu, double d_m) const {
  OpticalColumns sum;
  if (!(d_m > 0.0)) return sum;
  const double Rg = p_.ground_radius_m;
  mu = std::clamp(mu, -1.0, 1.0);
  // Along the ray: r(t)^2 = (t - t_p)^2 + p^2, t_p = -r mu the perigee, p the impact parameter.
  const double t_p = -r_m * mu;
  const double p2 = r_m * r_m * (1.0 - mu * mu);

  // Break points: the ends, the perigee, and every crossing of a kink altitude. Between two
  // consecutive ones the altitude is monotonic and every density smooth.
  std::vector<double> breaks = {0.0, d_m};
  if (t_p > 0.0 && t_p < d_m) breaks.push_back(t_p);
  auto add_altitude = [&](double z) {
    const double rb = Rg + z, disc = rb * rb - p2;
    if (disc < 0.0) return;
    for (double t : {t_p - std::sqrt(disc), t_p + std::sqrt(disc)})
      if (t > 0.0 && t < d_m) breaks.push_back(t);
  };
  for (double z : {kOzoneBottom_m, kOzonePeak_m, kOzoneTop_m}) add_altitude(z);
  for (double z : molecular_.kinks_m()) add_altitude(z);
  std::sort(breaks.begin(), breaks.end());

  auto radius_at = [&](double t) { return std::sqrt(std::max(0.0, (t - t_p) * (t - t_p) + p2)); };
  auto integrate = [&](double a, double b) {
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (std::size_t k = 0; k < kGlX.size(); ++k) {
      const double z = radius_at(mid + half * kGlX[k]) - Rg;
      const double w = half * kGlW[k];
      sum.molecular_m += w * molecular_(z);
      sum.aerosol_m += w * aerosol_density(z);
      sum.ozone_m += w * ozone_tent(z);
    }
  };
  // Sub-intervals no taller than twice the smallest scale height: 8-point Gauss-Legendre on
  // exp(-z/H) over Delta z = 2 H errs by ~1e-17 relative.
  const double dz_max = 2.0 * std::min(p_.rayleigh_scale_height_m, p_.aerosol_scale_height_m);
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double a = breaks[k], b = breaks[k + 1];
    if (b <= a) continue;
    const double ra = radius_at(a), rb = radius_at(b);
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(rb - ra) / dz_max)));
    const double side = 0.5 * (a + b) >= t_p ? 1.0 : -1.0;  // ascending after the perigee
    double prev = a;
    for (int i = 1; i <= n; ++i) {
      double next = b;
      if (i < n) {
        const double rk = ra + (rb - ra) * i / n;
        next = std::clamp(t_p + side * std::sqrt(std::max(0.0, rk * rk - p2)), prev, b);
      }
      integrate(prev, next);
      prev = next;
    }
  }
  return sum;
}

Spectrum Atmosphere::optical_depth(const OpticalColumns& c) const {
  return rayleigh_ground_ * c.molecular_m + aerosol_ext_ground_ * c.aerosol_m + ozone_abs_peak_ * c.ozone_m;
}

Spectrum Atmosphere::transmittance_to_top(double r_m, double mu) const {
  if (ray_hits_ground(r_m, mu)) return Spectrum(0.0);
  return exp(optical_depth(table_->to_top(r_m, mu)) * -1.0);
}

}  // namespace skyrender
