#pragma once
// The precomputation of multiple scattering by successive orders (in the manner of Bruneton 2017,
// with the radiance gathered at table nodes by ray marching instead of read from a 4D table).
//
// Order n's radiance L_n at each node (r_i, mu_s_j) and each direction of a quadrature of the
// sphere is the ray integral of the order-n scattering density plus the ground's reflection of the
// order n-1 irradiance (order 1: single scattering and the ground lit by the sun). Its Rayleigh
// moments and aerosol convolution are order n+1's scattering density (scattering_tables.h), and
// its upward hemisphere integral E_n = integral L_n mu dw the sky irradiance of order n.
//
// The quadrature of the sphere splits at the geometric horizon mu_h(r) and at mu = 0 (Gauss-
// Legendre in mu on [-1, mu_h], [mu_h, 0], [0, 1], so the jump of L between sky and ground never
// lies inside a rule), times a periodic trapezoid in azimuth. The aerosol kernel's quadrature
// weights are normalised per outgoing direction so that no energy is lost to the forward peak.
//
// Orders: a fixed number (1 = single scattering), or 0 = converged: orders are added until the
// geometric-series estimate of the remaining ones, J_N q / (1 - q) with q = J_N / J_{N-1} per
// wavelength (summed over the tables), is below 1 % of the total, then that estimate is added.
#include "core/atmosphere/atmosphere.h"
#include "core/radiative/scattering_tables.h"

namespace skyrender {

// The step scale of the precomputation's own rays (RayIntegrator step_scale): intervals no taller
// than 0.5 (600 m + 0.3 z) and no longer than half a mean free path at the bluest wavelength. Why
// so fine: Simpson's rule overestimates an exponentially falling integrand (transmittance times
// the aerosol density, which falls by e every 1.2 km of height), by 0.5 % over an interval of 2
// e-foldings and 2 % over 3; the former 1.5 let upward rays in the haze span 2-3 e-foldings, and
// their radiance came out up to 2 % high in T = 10 haze (against a 0.05 step, same tables), an
// excess that every order fed into the next (most of the former +2 % of the sky radiance against
// the Monte Carlo). Measured at T = 10: 0.5 and 0.25 give the same sky radiance within 0.03 %.
inline constexpr double kInternalStepScale = 0.5;

struct ScatteringReport {
  int orders_computed = 0;
  double tail_fraction = 0.0;  // the largest (over wavelength) share of the added tail estimate
};

ScatteringTables precompute_scattering(const Atmosphere& atmosphere, const TableSizes& sizes, int orders,
                                       ScatteringReport* report = nullptr);

}  // namespace skyrender
