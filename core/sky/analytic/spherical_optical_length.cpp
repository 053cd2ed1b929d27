#include "core/sky/analytic/spherical_optical_length.h"

#include <algorithm>
#include <cmath>

#include "core/common/earth.h"
#include "core/common/fast_exp.h"

namespace skyrender {
namespace {

// integral of exp(-z/H) over a piece of length L with end densities e_a, e_b (altitude linear).
inline double piece_integral(double L, double e_a, double e_b, double a) {
  if (std::abs(a) < 1e-4) return L * e_a * (1.0 - 0.5 * a + a * a / 6.0);
  return L * (e_a - e_b) / a;
}

}  // namespace

OpticalLengths spherical_optical_lengths(const SphericalRay& ray, double length_m, double H_R_m, double H_M_m,
                                         double max_piece_m, int max_pieces) {
  const double z0 = std::max(0.0, ray.r0_m - ray.ground_radius_m);
  return spherical_optical_lengths(ray, length_m, H_R_m, H_M_m, max_piece_m, max_pieces, std::exp(-z0 / H_R_m),
                                   std::exp(-z0 / H_M_m));
}

OpticalLengths spherical_optical_lengths(const SphericalRay& ray, double length_m, double H_R_m, double H_M_m,
                                         double max_piece_m, int max_pieces, double origin_density_R,
                                         double origin_density_M) {
  OpticalLengths out;
  if (!(length_m > 0.0)) return out;
  // ceil(length / max_piece) pieces, computed in double so that an infinite length cannot overflow
  // the int conversion.
  const double wanted = std::ceil(std::min(length_m / max_piece_m, 1e6));
  const int n = std::clamp(static_cast<int>(wanted), 1, std::max(1, max_pieces));
  const double L = length_m / n;
  // Altitudes are clamped at >= 0: a ray never goes below the ground on valid input, and rounding
  // at the ground must not raise the density above its sea-level value.
  double z_a = std::max(0.0, ray.r0_m - ray.ground_radius_m);
  double eR_a = origin_density_R, eM_a = origin_density_M;
  for (int i = 1; i <= n; ++i) {
    const double x = L * i;
    const double z_b = std::max(0.0, earth::radius_along_ray_m(ray.r0_m, ray.mu, x) - ray.ground_radius_m);
    const double eR_b = std::exp(-z_b / H_R_m), eM_b = std::exp(-z_b / H_M_m);
    out.rayleigh_m += piece_integral(L, eR_a, eR_b, (z_b - z_a) / H_R_m);
    out.mie_m += piece_integral(L, eM_a, eM_b, (z_b - z_a) / H_M_m);
    z_a = z_b;
    eR_a = eR_b;
    eM_a = eM_b;
  }
  return out;
}

namespace {

// (1 - e^-a) / a and e^-a on the lanes: the series 1 - a/2 + a^2/6 - a^3/24 + a^4/120 - a^5/720
// for |a| < 0.1 (truncation < a^6/5040 = 2e-10), else the quotient (cancellation < 1e-6 relative).
inline FloatV mean_of_exp(FloatV a, FloatV exp_minus_a) {
  const FloatV small = abs(a) < FloatV(0.1f);
  const FloatV series =
      FloatV(1.0f) +
      a * (FloatV(-0.5f) + a * (FloatV(1.0f / 6.0f) + a * (FloatV(-1.0f / 24.0f) + a * (FloatV(1.0f / 120.0f) + a * FloatV(-1.0f / 720.0f)))));
  if (all(small)) return series;
  return select(small, series, (FloatV(1.0f) - exp_minus_a) / select(small, FloatV(1.0f), a));
}

// ceil(x) for 0 <= x < 2^31 (SSE2 has no rounding instruction).
inline FloatV ceil_non_negative(FloatV x) {
  const FloatV t = truncate(x);
  return t + select(t < x, FloatV(1.0f), FloatV(0.0f));
}

}  // namespace

OpticalLengthsV spherical_optical_lengths(float ground_radius_m, float r0_m, FloatV mu, FloatV length_m, float H_R_m, float H_M_m,
                                          float max_piece_m, int max_pieces, float origin_density_R, float origin_density_M) {
  const FloatV zero(0.0f);
  const FloatV d = max(length_m, zero);
  const FloatV n = min(max(ceil_non_negative(min(d / FloatV(max_piece_m), FloatV(1e6f))), FloatV(1.0f)),
                       FloatV(static_cast<float>(std::max(1, max_pieces))));
  const FloatV L = d / n;
  const FloatV r0(r0_m), r0_sq(r0_m * r0_m), two_r0_mu = FloatV(2.0f * r0_m) * mu;
  const FloatV inv_H_R(1.0f / H_R_m), inv_H_M(1.0f / H_M_m);
  const float z0 = std::max(0.0f, r0_m - ground_radius_m);
  FloatV z_a(z0), eR_a(origin_density_R), eM_a(origin_density_M);
  OpticalLengthsV out{zero, zero};
  float most_pieces = 1.0f;
  for (int k = 0; k < FloatV::kLanes; ++k) most_pieces = std::max(most_pieces, n.lane(k));
  const int pieces = static_cast<int>(most_pieces);
  for (int i = 1; i <= pieces; ++i) {
    const FloatV active = FloatV(static_cast<float>(i)) <= n;
    const FloatV x = L * FloatV(static_cast<float>(i));
    const FloatV q = x * (x + two_r0_mu);
    const FloatV z_b = max(zero, FloatV(z0) + q / (sqrt(max(zero, q + r0_sq)) + r0));
    const FloatV aR = (z_b - z_a) * inv_H_R, aM = (z_b - z_a) * inv_H_M;
    // e^-a serves the next piece's start density and the quotient form of mean_of_exp. On the last
    // piece there is no next piece, and where every lane takes the series (a short near-level
    // piece: most terrain pixels) nothing reads it: no exp then (the answer's bits are the same).
    const bool last = i == pieces;
    const FloatV xR = last && all(abs(aR) < FloatV(0.1f)) ? zero : fast_exp(-aR);
    const FloatV xM = last && all(abs(aM) < FloatV(0.1f)) ? zero : fast_exp(-aM);
    out.rayleigh_m = out.rayleigh_m + select(active, L * eR_a * mean_of_exp(aR, xR), zero);
    out.mie_m = out.mie_m + select(active, L * eM_a * mean_of_exp(aM, xM), zero);
    z_a = z_b;
    eR_a = eR_a * xR;
    eM_a = eM_a * xM;
  }
  return out;
}

}  // namespace skyrender
