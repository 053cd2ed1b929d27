#pragma once
// FrameTables: what prepare() derives from the precomputed tables for one observer radius and sun,
// so that a pixel reads 2D and 3D tables instead of 4D ones (precomputed_model.h):
//
//   * the sky slice: the 4D tables at the frame's (r, mu_s), on their own (mu, phi) nodes,
//     i.e. only the bilinear weights of r and mu_s applied once per frame; reading the slice
//     bilinearly in (u_mu, u_phi) gives what the 4D read gives, to float rounding;
//   * the transmittance table: T(x, y) over the view's mu and the distance d along it (it does
//     not depend on the azimuth), as optical depths -ln T per channel, from the optical columns
//     (precomputed_model.cpp, transmittance_of); rows in two halves (rays to the ground and to the
//     top), quadratic in mu away from the geometric horizon (transmittance_row_cosine), distances
//     d_j = D_row (j / (n - 1))^2 with D_row the row's distance to the ground or the top, denser
//     near the observer where terrain is;
//   * the in-scatter volume (Hillaire 2020's aerial-perspective volume, in sun-frame directions):
//     over the transmittance table's rows and distances and `azimuths` azimuths uniform in
//     [0, pi], the rest and single-Mie parts of the segment's in-scatter, P(x) - T(x, y) P(y),
//     each node from the slice, the transmittance table and the 4D table at y (pixel_lanes.h,
//     compute_inscatter_block). The Mie phase is applied per pixel, at its own nu.
//     Computed block by block when first read, not in prepare(): a frame pays for the directions
//     it looks in (about a fifth of the blocks for the benchmark flight's frames).
//
// Every node is independent of the others (parallel, the same bits whatever the thread count).
#include <vector>

#include "core/common/once_each.h"

namespace skyrender {

struct FrameTableSizes {
  int rows_per_half = 64, distances = 32;
  int azimuths = 16;  // of the in-scatter volume, uniform in [0, pi]
  bool operator==(const FrameTableSizes&) const = default;
};

struct FrameTables {
  // Sky slice: [mu node][phi node] of the 4D grid, 9 floats: rest Rgb, M Rgb, ground Rgb.
  int sky_mu = 0, sky_phi = 0;
  std::vector<float> sky;
  // Transmittance table: [row][distance], 3 floats: -ln T per channel, then 4 floats of padding
  // (the per-pixel path reads nodes four floats at a time); per row its length to the ground or
  // the top (m).
  FrameTableSizes sizes;
  std::vector<float> depth;
  std::vector<float> row_length_m;
  std::vector<float> row_length_inv;  // 1 / row_length_m, 0 for a row of length 0
  std::vector<double> row_cosine;  // mu of each row (both tables)
  // In-scatter volume: [row][azimuth][distance], the transmittance table's rows and distances,
  // 8 floats: the rest and M parts of S(x, y) (Rgb each), 2 of padding. A (row, azimuth) block of
  // distances is computed the first time a pixel reads it (inscatter_ready, one flag a block):
  // a frame pays for the directions it looks in.
  std::vector<float> inscatter;
  OnceEach inscatter_ready, inscatter_cells_ready;  // a flag a block; a flag a cell of 2 x 2 blocks
  double horizon_cosine = 0.0;  // mu_h of the frame's observer
};

}  // namespace skyrender
