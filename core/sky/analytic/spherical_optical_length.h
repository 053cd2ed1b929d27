#pragma once
// Optical length (m of sea-level-equivalent path) of a straight ray over the spherical Earth through
// a constituent of density exp(-z / H):
//   s_eq = integral_0^d exp(-z(x) / H) dx,   z(x) = sqrt(x^2 + 2 r0 mu x + r0^2) - R   (law of cosines).
// The ray is cut into pieces no longer than max_piece_m (at most max_pieces pieces); over each piece
// the altitude is taken linear between its exact end altitudes, for which the integral is exact:
//   piece = L (e_a - e_b) / a,  e = exp(-z / H),  a = (z_b - z_a) / H,
// and L e_a (1 - a/2 + a^2/6) for |a| < 1e-4 (the horizontal limit L e_a, without 0/0). The error is
// the curvature of the ray within a piece: its sagitta L^2 / (8 R), 8 m for a 20 km piece.
// Two constituents (molecules, aerosols) share the same geometry, so both are computed together.
#include "core/common/float_lanes.h"

namespace skyrender {

struct OpticalLengths {
  double rayleigh_m = 0.0;  // s_R
  double mie_m = 0.0;       // s_M
};

struct SphericalRay {
  double ground_radius_m;
  double r0_m;  // radius of the ray's origin
  double mu;    // cosine of its zenith angle there
};

OpticalLengths spherical_optical_lengths(const SphericalRay& ray, double length_m, double H_R_m, double H_M_m,
                                         double max_piece_m, int max_pieces);

// The same, given the densities exp(-z0 / H_R), exp(-z0 / H_M) at the ray's origin (a model whose
// rays all start at the observer computes them once per frame: two exp's less per call).
OpticalLengths spherical_optical_lengths(const SphericalRay& ray, double length_m, double H_R_m, double H_M_m,
                                         double max_piece_m, int max_pieces, double origin_density_R,
                                         double origin_density_M);

// The same on FloatV::kLanes rays (four or eight) from one origin (radius r0_m, densities at the origin given), in float, for
// a model's batch path: lane k has cosine mu[k] and length length_m[k] (>= 0) and its own number of
// pieces. Two differences from the double form, both to keep float's digits: the altitude change
// along the ray is formed without the cancellation of two radii, dz = x (x + 2 r0 mu) / (r(x) + r0),
// and each piece is L e_a (1 - e^-a) / a, its end density e_b = e_a e^-a (one exp per piece and
// constituent, not two), with the series of (1 - e^-a) / a for |a| < 0.1.
struct OpticalLengthsV {
  FloatV rayleigh_m;
  FloatV mie_m;
};
OpticalLengthsV spherical_optical_lengths(float ground_radius_m, float r0_m, FloatV mu, FloatV length_m, float H_R_m, float H_M_m,
                                          float max_piece_m, int max_pieces, float origin_density_R, float origin_density_M);

}  // namespace skyrender
