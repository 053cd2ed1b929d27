#include "monte_carlo.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <tbb/parallel_for.h>

#include "core/common/math_constants.h"
#include "core/spectral/spectral_data.h"

namespace skyrender::testing {
namespace {


// splitmix64: a small, well-mixed generator; one stream per path.
struct Rng {
  std::uint64_t s;
  double uniform() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;  // [0, 1)
  }
};

// A unit vector whose cosine with w is c, uniform in azimuth.
glm::dvec3 rotate_about(const glm::dvec3& w, double c, double phi) {
  const glm::dvec3 a = std::abs(w.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(w, a)), v = glm::cross(w, u);
  const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
  return glm::normalize(c * w + s * (std::cos(phi) * u + std::sin(phi) * v));
}

// Cornette-Shanks = Henyey-Greenstein * 3 (1 + c^2) / (2 (2 + g^2)): accept HG samples with
// probability (1 + c^2) / 2 (the ratio over its maximum, reached at c = +-1).
double sample_cornette_shanks_cos(double g, Rng& rng) {
  while (true) {
    const double k = (1.0 - g * g) / (1.0 - g + 2.0 * g * rng.uniform());
    const double c = std::clamp((1.0 + g * g - k * k) / (2.0 * g), -1.0, 1.0);
    if (2.0 * rng.uniform() < 1.0 + c * c) return c;
  }
}

class PathTracer {
 public:
  PathTracer(const Atmosphere& atm, std::size_t band, const glm::dvec3& sun)
      : atm_(atm),
        Rg_(atm.ground_radius_m()),
        Rt_(atm.top_radius_m()),
        br_(atm.rayleigh_scattering_ground()[band]),
        ba_(atm.aerosol_extinction_ground()[band]),
        bo_(atm.ozone_absorption_peak()[band]),
        ssa_(atm.aerosol_single_scattering_albedo()),
        albedo_(atm.parameters().ground_albedo),
        g_(atm.parameters().aerosol_g),
        esun_(solar_irradiance_W_m2_nm()[band]),
        sun_(sun) {
    // Every density profile is at most 1 (molecules and aerosols at the ground, ozone at its peak).
    majorant_ = br_ + ba_ + bo_;
  }

  double path(glm::dvec3 x, glm::dvec3 w, Rng& rng, int max_events) const {
    double beta = 1.0, sum = 0.0;
    for (int event = 0; event < max_events; ++event) {
      // Distance to where the ray leaves the atmosphere.
      const double r = glm::length(x), mu = glm::dot(x, w) / r;
      const bool ground = atm_.ray_hits_ground(r, mu);
      const double d = atm_.distance_to_boundary_m(r, mu);
      // Delta tracking.
      double t = 0.0;
      bool collided = false;
      double sr = 0.0, sa = 0.0, st = 0.0;
      while (true) {
        t -= std::log(1.0 - rng.uniform()) / majorant_;
        if (t >= d) break;
        const double z = glm::length(x + t * w) - Rg_;
        sr = br_ * atm_.molecular_density(z);
        const double ae = ba_ * atm_.aerosol_density(z);
        sa = ssa_ * ae;
        st = sr + ae + bo_ * atm_.ozone_density(z);
        if (rng.uniform() * majorant_ < st) {
          collided = true;
          break;
        }
      }
      if (collided) {
        x = x + t * w;
        beta *= (sr + sa) / st;  // survival: the single-scattering albedo of the mixture
        const double c_sun = glm::dot(sun_, w);
        const double phase = (sr * Atmosphere::rayleigh_phase(c_sun) + sa * atm_.aerosol_phase(c_sun)) / (sr + sa);
        sum += beta * phase * esun_ * sun_transmittance(x);
        if (event + 1 >= max_events) break;
        // New direction from the mixture.
        double c;
        if (rng.uniform() * (sr + sa) < sr) c = sample_rayleigh(rng);
        else c = sample_cornette_shanks(rng);
        w = rotate_about(w, c, 2.0 * kPi * rng.uniform());
      } else if (ground) {
        x = x + d * w;
        const glm::dvec3 n = glm::normalize(x);
        x = n * Rg_;  // exactly on the ground
        const double cs = glm::dot(n, sun_);
        if (cs > 0.0) sum += beta * albedo_ / kPi * esun_ * cs * sun_transmittance(x);
        if (event + 1 >= max_events) break;
        beta *= albedo_;
        // Cosine-weighted hemisphere about n: cos = sqrt(u).
        w = rotate_about(n, std::sqrt(rng.uniform()), 2.0 * kPi * rng.uniform());
      } else {
        break;  // left through the top
      }
      // Russian roulette below weight 0.05.
      if (beta < 0.05) {
        if (rng.uniform() * 0.05 >= beta) break;
        beta = 0.05;
      }
    }
    return sum;
  }

 private:
  const Atmosphere& atm_;
  double Rg_, Rt_, br_, ba_, bo_, ssa_, albedo_, g_, esun_;
  glm::dvec3 sun_;
  double majorant_;

  double sun_transmittance(const glm::dvec3& x) const {
    const double r = glm::length(x), mu_s = glm::dot(x, sun_) / r;
    if (atm_.ray_hits_ground(r, mu_s)) return 0.0;
    // The Atmosphere's table of columns (its error, < 0.1 % of the optical depth below 12 km, is
    // tested in atmosphere_test against the exact quadrature): 50x faster than integrating.
    const OpticalColumns c = atm_.column_table().to_top(r, mu_s);
    return std::exp(-(br_ * c.molecular_m + ba_ * c.aerosol_m + bo_ * c.ozone_m));
  }
  // Inverse CDF of 3/8 (1 + c^2): the real root of c^3 + 3c + (4 - 8u) = 0 (Cardano).
  static double sample_rayleigh(Rng& rng) {
    const double q = 4.0 - 8.0 * rng.uniform();
    const double s = std::sqrt(q * q / 4.0 + 1.0);
    return std::clamp(std::cbrt(-q / 2.0 + s) + std::cbrt(-q / 2.0 - s), -1.0, 1.0);
  }
  double sample_cornette_shanks(Rng& rng) const { return sample_cornette_shanks_cos(g_, rng); }
};

}  // namespace

std::vector<double> cornette_shanks_cosines(double g, std::size_t count, std::uint64_t seed) {
  Rng rng{seed * 0x9E3779B97F4A7C15ull};
  std::vector<double> c(count);
  for (double& v : c) v = sample_cornette_shanks_cos(g, rng);
  return c;
}

MonteCarloEstimate monte_carlo_radiance(const Atmosphere& atm, double r_m, double mu, double mu_s, double nu,
                                        std::size_t band, std::uint64_t paths, std::uint64_t seed, int max_events) {
  // Frame: observer at (0, 0, r), view in the x-z plane, the sun at cosine nu with the view.
  const double sv = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  const glm::dvec3 view(sv, 0.0, mu);
  const double sx = sv > 1e-9 ? std::clamp((nu - mu * mu_s) / sv, -1.0, 1.0) : std::sqrt(std::max(0.0, 1.0 - mu_s * mu_s));
  const glm::dvec3 sun(sx, std::sqrt(std::max(0.0, 1.0 - mu_s * mu_s - sx * sx)), mu_s);
  const PathTracer tracer(atm, band, glm::normalize(sun));
  const glm::dvec3 x0(0.0, 0.0, std::max(r_m, atm.ground_radius_m()));

  constexpr std::uint64_t kChunk = 1024;
  const std::size_t chunks = static_cast<std::size_t>((paths + kChunk - 1) / kChunk);
  std::vector<double> s1(chunks, 0.0), s2(chunks, 0.0);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    for (std::uint64_t i = c * kChunk; i < std::min<std::uint64_t>(paths, (c + 1) * kChunk); ++i) {
      Rng rng{seed * 0x9E3779B97F4A7C15ull + i * 0xD1B54A32D192ED03ull};
      const double v = tracer.path(x0, view, rng, max_events);
      s1[c] += v;
      s2[c] += v * v;
    }
  });
  double a = 0.0, b = 0.0;
  for (std::size_t c = 0; c < chunks; ++c) {  // fixed order: deterministic
    a += s1[c];
    b += s2[c];
  }
  const double n = static_cast<double>(paths);
  MonteCarloEstimate e;
  e.mean = a / n;
  e.standard_error = std::sqrt(std::max(0.0, b / n - e.mean * e.mean) / (n - 1.0));
  return e;
}

}  // namespace skyrender::testing
