#pragma once
// ScatteringTables: what the multiple-scattering precomputation leaves for the per-view answers,
// tabulated over the state of a scattering point, its radius r and sun cosine mu_s (the
// atmosphere is spherically symmetric, so nothing else about the point matters):
//
//   * the Rayleigh moments of the incoming radiance of orders >= 1 (m0 = integral of L, and the
//     second moments M = integral of w w^T L, in the point's sun frame), from which the Rayleigh
//     part of the scattering density of orders >= 2 follows exactly for any direction w_o:
//        integral P_R(w_o . w) L(w) dw = 3 / (16 pi) (m0 + w_o^T M w_o);
//   * the aerosol (Cornette-Shanks) convolution of the same radiance, A_M(r, mu_s, mu, phi) =
//     integral P_M(w_o . w) L(w) dw, over outgoing directions (mu, azimuth phi from the sun's),
//     stored divided by its shape around the sun S(nu) (aerosol_interpolation_shape below), so that
//     what is interpolated is smooth;
//   * the diffuse sky irradiance on a horizontal surface E_sky(r, mu_s) (all orders), whose
//     r = R_g row is also the ground's irradiance from the sky.
//
// The scattering density of orders >= 2 at altitude z is then
//   J_ms = beta_R(z) 3/(16 pi) (m0 + w^T M w) + beta_a,sca(z) A_M
// with the exact density profiles, so the tables only hold smooth functions of r.
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/math_constants.h"
#include "core/radiative/float_spectrum.h"

namespace skyrender {

class BinaryFileReader;

// Sizes of the tables and of the direction quadrature (multiplied by the resolution scale).
struct TableSizes {
  int r = 20;          // radius nodes, equally spaced in log(1 + z / 100 m)
  int mu_s = 53;       // sun zenith nodes over [0, kMaxSunZenith], 0.5 deg apart at 88-96 deg (TableGrid)
  int mu = 32;         // outgoing view zenith nodes of A_M, denser towards the horizon
  int phi = 13;        // outgoing azimuth nodes of A_M, uniform over [0, pi]; must be quad_phi / 2 + 1
  int quad_up = 10;    // Gauss-Legendre nodes of the incoming quadrature in mu over [0, 1]
  int quad_limb = 4;   //   ... over [mu_horizon(r), 0] (the limb seen from above the ground)
  int quad_down = 6;   //   ... over [-1, mu_horizon(r)] (the ground)
  int quad_phi = 24;   // incoming azimuths, uniform over [0, 2 pi) (periodic trapezoid)
  static TableSizes scaled(double scale);
  bool operator==(const TableSizes&) const = default;
};

inline constexpr double kMaxSunZenith_rad = 120.0 * kPi / 180.0;

// The shape that A_M inherits from the forward peak, as a function of nu = cos(angle to the sun):
//   S(nu) = Cornette-Shanks(nu) with asymmetry g^2 (sr^-1, > 0 everywhere),
// the phase function of two successive scatterings (exactly so for Henyey-Greenstein), i.e. how
// the sharpest part of A_M, the second order's convolution of the single-scattering aureole, falls
// off with the angle to the sun. Why: A_M falls off steeply and convexly away from the sun (like
// P_M's theta^-3 tail), so interpolating A_M itself linearly on the 5-15 deg outgoing grid
// overestimated it (measured at T = 10, order 2, ground, sun 45 deg, 550 nm, against a 240 x 360
// direction quadrature of the same order-1 radiance: +2.0 % on average over the upper hemisphere,
// +2.4 % at 74 deg from the sun, 8.8 % at worst); A_M / S is nearly flat there: +0.5 % on average,
// +0.01 % at 74 deg, 2.4 % at worst (near the sun).
double aerosol_interpolation_shape(double g, double nu);

// Moments of the incoming radiance at one (r, mu_s) node; the sun frame's y-symmetry makes the
// xy and yz moments vanish.
struct RadianceMoments {
  FloatSpectrum m0, xx, yy, zz, xz;
};

class TableGrid {
 public:
  TableGrid(const TableSizes& sizes, double ground_radius_m, double top_radius_m);
  const TableSizes& sizes() const { return n_; }

  // Node values.
  double r_at(int i) const;
  double mu_s_at(int j) const;
  double mu_at(int k) const;
  double phi_at(int l) const;
  // Continuous indices (clamped to the table) for interpolation.
  double r_index(double r_m) const;
  double mu_s_index(double mu_s) const;
  double mu_index(double mu) const;
  double phi_index(double phi_rad) const;

 private:
  TableSizes n_;
  double Rg_, Rt_;
  double log_top_;  // log(1 + (R_t - R_g) / h0), the radius warp's top (r_index runs once per density lookup)
};

struct ScatteringTables {
  TableSizes sizes;
  int orders = 0;  // scattering orders included (the tail estimate counts as "converged")
  std::vector<RadianceMoments> moments;  // [r][mu_s]
  std::vector<FloatSpectrum> aerosol;    // A_M [r][mu_s][mu][phi]
  std::vector<FloatSpectrum> sky_irradiance;          // E_sky [r][mu_s], orders 1..orders
  std::vector<FloatSpectrum> ground_sky_irradiance;   // E_sky at the ground [mu_s], orders 1..orders-1
                                                      // (what the ground reflects into order <= orders)
  bool has_multiple_scattering() const { return !moments.empty(); }

  std::string serialize() const;
  // The tables serialize() wrote, read from `in`'s position to the end of its file, straight into
  // the vectors. Throws InputError (naming the file) when those bytes are not tables of the sizes
  // they state, are truncated or are followed by more.
  static ScatteringTables read(BinaryFileReader& in);
};

}  // namespace skyrender
