#pragma once
// The per-pixel path of `precomputed` on FloatV lanes (float_lanes.h): what a sky pixel or a
// terrain pixel reads from the frame tables (frame_tables.h) and the 4D table of rest and single
// Mie scattering (precomputed_tables.h), four or eight views at a time (precomputed_model.h gives
// the equations). The per-direction forms of the model are a batch of one, so that a pixel's value
// does not depend on which form asked for it.
//
// The table coordinates in float. A view's coordinates are derived from its distance to the end of
// its ray (the ground or the top), in forms without cancellation, so that float keeps them:
//   disc_ground = r^2 mu^2 - rho^2 = r^2 (mu - mu_h)(mu + mu_h)     (mu_h^2 = rho^2 / r^2)
//   d_ground = rho^2 / (-r mu + sqrt(disc_ground))                    (not -r mu - sqrt: 6.36e6 - 6.36e6)
//   d_top = c / (r mu + sqrt(r^2 mu^2 + c)) for mu >= 0, -r mu + sqrt(r^2 mu^2 + c) below, c = R_t^2 - r^2
// and the far end y = x + d v of a segment on the same ray:
//   rho_y^2 = r_y^2 - R_g^2 = d (d + 2 r mu) + rho^2,   r_y = sqrt(rho_y^2 + R_g^2)
//   d_end(y) = d_end(x) - d                                   (y's ray is the rest of x's)
//   r_y - R_g = rho_y^2 / (r_y + R_g),   R_t - r_y = (H^2 - rho_y^2) / (R_t + r_y)
// (r^2 - R_g^2 straight in float loses 2.4e6 m^2 at the ground, kilometres of horizon distance.)
// The table reads themselves are scalar per lane (a gather of 6-9 floats per node), in a fixed
// order, so that a lane's bits do not depend on the lane width (tested: Float4 against Float8).
#include <cstddef>

#include "core/common/float_lanes.h"
#include "core/common/once_each.h"
#include "core/sky/atmosphere_model.h"
#include "core/sky/precomputed/table_lookup.h"

namespace skyrender {

// What the per-pixel path reads for one frame: the observer and sun as floats, derived constants
// in the forms above, and the tables (owned by PrecomputedModel).
struct PixelFrame {
  // Observer and sun.
  float r_m, mu_s, sin_s;
  float mu_h;               // cosine of the geometric horizon, -rho / r
  float rho2_m2;            // rho^2 = r^2 - R_g^2
  float top_minus_r2_m2;    // R_t^2 - r^2
  float altitude_m;         // r - R_g
  float to_top_m;           // R_t - r
  float ground_half_inv;    // 1 / (rho - (r - R_g)), 0 when rho = r - R_g (at the ground)
  float sky_half_inv;       // 1 / (rho + H - (R_t - r))
  float ground_m, top_m, horizon_top_m;  // R_g, R_t, H
  float theta_s_max_rad;    // the 4D table's last sun
  // Cornette-Shanks P_M(nu) = k (1 + nu^2) / (1 + g^2 - 2 g nu)^1.5.
  float phase_k, phase_g;
  // The sky slice: [mu node][phi node], 9 floats (rest Rgb, M Rgb, ground Rgb).
  const float* sky;
  int sky_mu, sky_phi;
  // The transmittance table: [row][distance], 3 optical depths, and at least one float of padding
  // after the last node; per row its length (m) and 1 / length (0 for a row of length 0).
  const float* depth;
  const float* row_length_m;
  const float* row_length_inv;
  float ground_rows_inv, sky_rows_inv;  // 1 / (1 + mu_h), 1 / (1 - mu_h): the rows' axis in each half
  int rows_per_half, distances;
  // The in-scatter volume: [row][phi node][distance], 8 floats (rest Rgb, M Rgb, 2 of padding),
  // the rows and distances of the transmittance table's, inscatter_phi azimuths uniform in [0, pi];
  // a (row, phi) block computed on first read (inscatter_ready), from the rows' cosines.
  float* inscatter;
  const OnceEach* inscatter_ready;        // a flag a block, [row][phi]
  const OnceEach* inscatter_cells_ready;  // a flag a cell of four blocks, [row][phi] of its first
  const double* row_cosine;
  int inscatter_phi;
  // The 4D table of rest and M (6 floats a node).
  const float* air;
  TableAxes axes;
  std::size_t air_corner[8];  // offsets (floats) of a cell's 8 corners (r, mu_s, phi; r slowest)
};

// Sky radiance of views [0, padded_count) (atmosphere_model.h: sky_radiance).
template <FloatVector V>
void precomputed_sky_lanes(const PixelFrame& f, const ViewBatch& views, RgbBatch& radiance);
// Aerial perspective of the views' segments (atmosphere_model.h: segment).
template <FloatVector V>
void precomputed_segment_lanes(const PixelFrame& f, const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter);
// Computes the in-scatter volume's (row, phi) block of distances, each node the rest and M parts
// of its segment from the 4D table (pixel_lanes.cpp, segment_parts_lanes); the per-pixel path
// calls it through inscatter_ready for the blocks it reads, prepare() never.
void compute_inscatter_block(const PixelFrame& f, int row, int phi);
// Computes (through inscatter_ready) the blocks of the cell (row, row + 1) x (phi, phi + 1).
void ensure_inscatter_cell(const PixelFrame& f, int row, int phi);
// The two on the build's widest lanes (FloatV of pixel_lanes.cpp, compiled with the kernels' options).
void precomputed_sky_batch(const PixelFrame& f, const ViewBatch& views, RgbBatch& radiance);
void precomputed_segment_batch(const PixelFrame& f, const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter);

}  // namespace skyrender
