#include "core/shade/lighting.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include "core/common/earth.h"
#include "core/common/math_constants.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {
constexpr double kInvPi = 1.0 / kPi;

// The mu_s axis of the table (see the header): t = sign(mu) sqrt(|mu|), uniform in t.
double mu_to_t(double mu) { return mu >= 0.0 ? std::sqrt(mu) : -std::sqrt(-mu); }
double t_to_mu(double t) { return t >= 0.0 ? t * t : -t * t; }
}  // namespace

const double SunSkyTable::kMinT = mu_to_t(SunSkyTable::kMinMuS);

SunSkyTable::SunSkyTable(const RadialSunFunction& sun, const RadialSunFunction& sky, double max_altitude_m)
    : max_altitude_m_(max_altitude_m), values_(static_cast<std::size_t>(kAltitudes) * kMuS) {
  // Negative RGB of a saturated spectrum are clipped: irradiance is never negative.
  const auto positive = [](Rgb c) { return Rgb{std::max(0.0f, c.r), std::max(0.0f, c.g), std::max(0.0f, c.b)}; };
  // In parallel over the altitudes: each entry is its own function values, so the table is the
  // same whatever the thread count (sun and sky are read concurrently: they must be thread-safe).
  tbb::parallel_for(0, kAltitudes, [&](int i) {
    const double u = static_cast<double>(i) / (kAltitudes - 1);
    const double r_m = earth::kGroundRadius_m + max_altitude_m_ * u * u;
    for (int j = 0; j < kMuS; ++j) {
      const double mu_s = t_to_mu(kMinT + (1.0 - kMinT) * j / (kMuS - 1));
      values_[static_cast<std::size_t>(i) * kMuS + j] = {positive(spectrum_to_rgb(sun(r_m, mu_s))), positive(spectrum_to_rgb(sky(r_m, mu_s)))};
    }
  });
}

SunSkyTable::Entry SunSkyTable::lookup(double altitude_m, double mu_s) const {
  const double ua = std::sqrt(std::clamp(altitude_m / max_altitude_m_, 0.0, 1.0)) * (kAltitudes - 1);
  const double um = std::clamp((mu_to_t(mu_s) - kMinT) / (1.0 - kMinT), 0.0, 1.0) * (kMuS - 1);
  const int i = std::min(static_cast<int>(ua), kAltitudes - 2);
  const int j = std::min(static_cast<int>(um), kMuS - 2);
  const float fa = static_cast<float>(ua - i), fm = static_cast<float>(um - j);
  const Entry* e = &values_[static_cast<std::size_t>(i) * kMuS + j];
  const float w00 = (1 - fa) * (1 - fm), w01 = (1 - fa) * fm, w10 = fa * (1 - fm), w11 = fa * fm;
  const Entry &a = e[0], &b = e[1], &c = e[kMuS], &d = e[kMuS + 1];
  return {a.sun * w00 + b.sun * w01 + c.sun * w10 + d.sun * w11, a.sky * w00 + b.sky * w01 + c.sky * w10 + d.sky * w11};
}

Lighting::Lighting(const RadialSunFunction& sun_transmittance, const RadialSunFunction& sky_irradiance)
    : table_([&](double r, double mu_s) { return solar_irradiance_W_m2_nm() * sun_transmittance(r, mu_s); }, sky_irradiance, 60e3) {}

Rgb Lighting::radiance(const SurfacePoint& p, const glm::dvec3& sun_world) const {
  const glm::dvec3 from_centre = p.position_world - earth::centre();
  const double r_m = glm::length(from_centre);
  const glm::dvec3 up = from_centre / r_m;
  const double mu_s = glm::dot(up, sun_world);
  const double n_dot_s = glm::dot(p.normal_world, sun_world);
  const double sky_view = 0.5 * (1.0 + glm::dot(p.normal_world, up));
  const SunSkyTable::Entry irradiance = table_.lookup(r_m - earth::kGroundRadius_m, mu_s);
  Rgb e = irradiance.sky * static_cast<float>(sky_view);
  if (p.sun_visible && n_dot_s > 0.0) e += irradiance.sun * static_cast<float>(n_dot_s);
  return p.albedo * e * static_cast<float>(kInvPi);
}

}  // namespace skyrender
