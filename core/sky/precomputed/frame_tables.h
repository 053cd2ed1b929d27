#pragma once
// FrameTables: what prepare() derives from the precomputed tables for one observer radius and sun,
// so that a pixel reads a 2D or 3D table instead of two 4D ones (precomputed_model.h):
//
//   * the sky slice: the 4D tables at the frame's (r, mu_s), on their own (mu, phi) nodes,
//     i.e. only the bilinear weights of r and mu_s applied once per frame; reading the slice
//     bilinearly in (u_mu, u_phi) gives what the 4D read gives, to float rounding;
//   * the segment table: over the view's (mu, phi) and the distance along it, the aerial
//     perspective S(x, y) = S(x) - T(x, y) S(y) (rest and single-Mie parts apart, so that the
//     pixel applies P_M at its own nu) and T(x, y), computed from the 4D tables (one read per node)
//     and the optical columns; rows are nodes of Bruneton's u_mu for the frame's r (two halves:
//     rays to the ground and to the top), distances d_j = D_row (j / (n - 1))^2 with D_row the
//     row's distance to the ground or the top, denser near the observer where terrain is.
//
// Every node is independent of the others (parallel, the same bits whatever the thread count).
#include <vector>

namespace skyrender {

struct FrameTableSizes {
  int rows_per_half = 32, columns = 16, distances = 32;
  bool operator==(const FrameTableSizes&) const = default;
};

struct FrameTables {
  // Sky slice: [mu node][phi node] of the 4D grid, 9 floats: rest Rgb, M Rgb, ground Rgb.
  int sky_mu = 0, sky_phi = 0;
  std::vector<float> sky;
  // Segment table: [row][column][distance], 9 floats: T Rgb, rest part Rgb, M part Rgb; per row its
  // length to the ground or the top (m).
  FrameTableSizes sizes;
  std::vector<float> segment;
  std::vector<double> row_length_m;
};

}  // namespace skyrender
