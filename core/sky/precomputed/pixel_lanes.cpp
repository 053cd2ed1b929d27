#include "core/sky/precomputed/pixel_lanes.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "core/common/fast_angles.h"
#include "core/common/fast_exp.h"
#include "core/common/math_constants.h"

namespace skyrender {
namespace {

// axis_cell (table_lookup.h) on lanes: the node below u on an axis of n nodes and the weight of
// the one above. max before min: a NaN u gives node 0 (SSE's max returns its second operand).
template <FloatVector V>
void axis_cell_lanes(V u, int n, V& i0, V& w) {
  const V x = min(max(u, V(0.0f)), V(1.0f)) * V(static_cast<float>(n - 1));
  i0 = min(truncate(x), V(static_cast<float>(n - 2)));
  w = x - i0;
}

// cos phi = (nu - mu mu_s) / sqrt((1 - mu^2)(1 - mu_s^2)), the view's azimuth from the sun's, and
// u_phi = phi / pi (bruneton_mapping.h); 0 where the azimuth is undefined (the zenith, the nadir).
template <FloatVector V>
V azimuth_unit(V mu, V nu, V mu_s, V sin_s) {
  const V sines = sqrt(max(V(0.0f), V(1.0f) - mu * mu)) * sin_s;
  const V defined = sines > V(1e-12f);
  const V cos_phi = max(min((nu - mu * mu_s) / select(defined, sines, V(1.0f)), V(1.0f)), V(-1.0f));
  return fast_acos(select(defined, cos_phi, V(1.0f))) * V(static_cast<float>(1.0 / kPi));
}

// P_M(nu), Cornette-Shanks.
template <FloatVector V>
V mie_phase(const PixelFrame& f, V nu) {
  const V g(f.phase_g);
  const V x = V(1.0f) + g * g - V(2.0f) * g * nu;
  return V(f.phase_k) * (V(1.0f) + nu * nu) / (x * sqrt(x));
}

// One group of views: unit direction, its cosines and the distance to its ray's end.
template <FloatVector V>
struct ViewRay {
  V mu, nu;
  V meets;  // mask: the ray meets the ground
  V d_end;  // m, to the ground or to the top (file comment of pixel_lanes.h)
  V u_mu;   // the sky slice's view coordinate in the ray's half, [0, 1]
  V u_phi;
};

template <FloatVector V>
[[gnu::always_inline]] inline ViewRay<V> view_ray(const PixelFrame& f, const ViewBatch& views, int i) {
  const V x = V::load(views.x + i), y = V::load(views.y + i), z = V::load(views.z + i);
  const V len = sqrt(x * x + y * y + z * z);
  const V some = len > V(0.0f);
  const V inv = V(1.0f) / select(some, len, V(1.0f));
  ViewRay<V> v;
  v.mu = select(some, max(min(z * inv, V(1.0f)), V(-1.0f)), V(1.0f));
  v.nu = select(some, max(min((x * V(f.sin_s) + z * V(f.mu_s)) * inv, V(1.0f)), V(-1.0f)), V(f.mu_s));
  const V r(f.r_m), mu_h(f.mu_h), zero(0.0f), tiny(1e-30f);
  v.meets = (v.mu < zero) & (v.mu <= mu_h);
  // d_ground = rho^2 / (sqrt(disc_ground) - r mu); d_top = c / (r mu + sqrt(r^2 mu^2 + c)) for
  // mu >= 0, sqrt(r^2 mu^2 + c) - r mu below (pixel_lanes.h): each lane's own operands selected
  // first, so that a group of views takes one square root and one division, not two of each.
  const V r_mu = r * v.mu, c(f.top_minus_r2_m2);
  const V root = sqrt(select(v.meets, max(zero, (r * r) * ((v.mu - mu_h) * (v.mu + mu_h))), r_mu * r_mu + c));
  const V quotient = select(v.meets, V(f.rho2_m2), c) / max(select(v.meets, root - r_mu, r_mu + root), tiny);
  v.d_end = select(v.meets | (v.mu >= zero), quotient, root - r_mu);
  const V u_ground = (v.d_end - V(f.altitude_m)) * V(f.ground_half_inv);
  const V u_sky = (v.d_end - V(f.to_top_m)) * V(f.sky_half_inv);
  v.u_mu = max(min(select(v.meets, u_ground, u_sky), V(1.0f)), zero);
  v.u_phi = azimuth_unit(v.mu, v.nu, V(f.mu_s), V(f.sin_s));
  return v;
}

// The sky slice's cell of a group of views, per lane: node indices and weights.
template <FloatVector V>
struct SliceCells {
  alignas(32) float mu_node[V::kLanes], phi_node[V::kLanes];
  alignas(32) float w[4][V::kLanes];  // corner (mu, phi) = 00, 01, 10, 11: bilinear_weights
};

// The four corner weights of a bilinear cell on lanes, corner (a, b) = 00, 01, 10, 11:
// ((a ? wa : 1 - wa) (b ? wb : 1 - wb)), the product the scalar form takes.
template <FloatVector V>
void bilinear_weights(V wa, V wb, float out[4][V::kLanes]) {
  const V one(1.0f);
  ((one - wa) * (one - wb)).store(out[0]);
  ((one - wa) * wb).store(out[1]);
  (wa * (one - wb)).store(out[2]);
  (wa * wb).store(out[3]);
}

template <FloatVector V>
void slice_cells(const PixelFrame& f, const ViewRay<V>& v, SliceCells<V>& c) {
  const int half = f.sky_mu / 2;
  V im, wm, ip, wp;
  axis_cell_lanes(v.u_mu, half, im, wm);
  im = im + select(v.meets, V(0.0f), V(static_cast<float>(half)));
  axis_cell_lanes(v.u_phi, f.sky_phi, ip, wp);
  im.store(c.mu_node), ip.store(c.phi_node);
  bilinear_weights(wm, wp, c.w);
}

// Bilinear read of the slice's nodes at lane `l`: the rest and M parts (6 floats) and, for the
// sky, the ground part (3 more). Per node the floats are read four at a time, in overlapping
// groups of four (0-3 and 2-5; 5-8), so that nothing past a node is read; each float gets the
// operations of the scalar sum out[k] += w v[k], corner (mu, phi) = 00, 01, 10, 11, in that order.
template <FloatVector V>
void read_slice(const PixelFrame& f, const SliceCells<V>& c, int l, bool ground, float out[9]) {
  const int im = static_cast<int>(c.mu_node[l]), ip = static_cast<int>(c.phi_node[l]);
  Float4 a(0.0f), b(0.0f), g(0.0f);
  for (int corner = 0; corner < 4; ++corner) {
    const int dm = corner >> 1, dp = corner & 1;
    const Float4 w(c.w[corner][l]);
    const float* v = f.sky + 9 * (static_cast<std::size_t>(im + dm) * f.sky_phi + ip + dp);
    a = a + w * Float4::load(v);
    b = b + w * Float4::load(v + 2);
    if (ground) g = g + w * Float4::load(v + 5);
  }
  alignas(16) float lo[4], hi[4], gr[4];
  a.store(lo), b.store(hi), g.store(gr);
  out[0] = lo[0], out[1] = lo[1], out[2] = hi[0], out[3] = hi[1], out[4] = hi[2], out[5] = hi[3];
  out[6] = gr[1], out[7] = gr[2], out[8] = gr[3];
}

// The weights of the 8 corners of a cell of (r, mu_s, phi), r slowest, on lanes:
// w_c = ((r or 1 - r) (s or 1 - s)) (phi or 1 - phi) (TableReader::read's products, in its order).
template <FloatVector V>
void corner_weights(V w_r, V w_s, V w_phi, float out[8][V::kLanes]) {
  const V one(1.0f);
  const V rs[4] = {(one - w_r) * (one - w_s), (one - w_r) * w_s, w_r * (one - w_s), w_r * w_s};
  for (int c = 0; c < 8; ++c) (rs[c >> 1] * ((c & 1) ? w_phi : one - w_phi)).store(out[c]);
}

// Quadrilinear read of the 4D table of rest and M at lane `l`: the two mu nodes of the cell summed
// over the 8 corners of (r, mu_s, phi) first, then blended,
//   out[k] = (sum_c w_c q_c[k]) (1 - w_mu) + (sum_c w_c q_c[k + 6]) w_mu,
// the corners in order from a sum of 0; `node` is the first float of the cell's lowest corner,
// f.air_corner the other corners' offsets. With AVX2 a corner is two eight-float loads, q[0-7] and
// q[4-11] (its upper node in lanes 2-7, moved down once at the end); without, four four-float loads
// q[0-3], q[2-5], q[6-9], q[8-11]. Each float gets the same operations either way, so the bits do
// not depend on the build.
template <FloatVector V>
void read_air(const PixelFrame& f, std::size_t node, const float (&w)[8][V::kLanes], int l, float w_mu, float out[6]) {
  const float* base = f.air + node;
#if defined(__AVX2__)
  Float8 lower(0.0f), upper(0.0f);
#pragma GCC unroll 8
  for (int c = 0; c < 8; ++c) {
    const float* q = base + f.air_corner[c];
    const Float8 wc(w[c][l]);
    lower = lower + wc * Float8::load(q);
    upper = upper + wc * Float8::load(q + 4);
  }
  const Float8 upper_down(_mm256_permutevar8x32_ps(upper.v, _mm256_setr_epi32(2, 3, 4, 5, 6, 7, 7, 7)));
  alignas(32) float a8[8];
  (lower * Float8(1.0f - w_mu) + upper_down * Float8(w_mu)).store(a8);
  for (int k = 0; k < 6; ++k) out[k] = a8[k];
#else
  Float4 lo0(0.0f), lo2(0.0f), hi0(0.0f), hi2(0.0f);
  for (int c = 0; c < 8; ++c) {
    const float* q = base + f.air_corner[c];
    const Float4 wc(w[c][l]);
    lo0 = lo0 + wc * Float4::load(q);
    lo2 = lo2 + wc * Float4::load(q + 2);
    hi0 = hi0 + wc * Float4::load(q + 6);
    hi2 = hi2 + wc * Float4::load(q + 8);
  }
  const Float4 below(1.0f - w_mu), above(w_mu);
  alignas(16) float a4[4], b4[4];
  (lo0 * below + hi0 * above).store(a4);
  (lo2 * below + hi2 * above).store(b4);
  out[0] = a4[0], out[1] = a4[1], out[2] = b4[0], out[3] = b4[1], out[4] = b4[2], out[5] = b4[3];
#endif
}

// A group of segments' length d = min(length, d_end) (clipped at the ground or the top) and the
// lanes with a segment at all (length > 0 and d > 0; d = 0 elsewhere).
template <FloatVector V>
[[gnu::always_inline]] inline void segment_length(const ViewBatch& views, const ViewRay<V>& v, int i, V& valid, V& d) {
  const V zero(0.0f), length = V::load(views.length_m + i);
  const V d_clip = min(v.d_end, length);  // min(a, b) returns b where a is NaN: the length
  valid = (length > zero) & (d_clip > zero);
  d = select(valid, d_clip, zero);
}

// The cells of a group of segments in the frame's (row, distance) tables, the transmittance
// table's and the in-scatter volume's (frame_tables.h), per lane: the row of the ray's half
// (quadratic in mu away from the horizon) and its weight, and in each of the two rows the distance
// node below d and its weight, linear in d between the nodes d_j = D (j / (n - 1))^2 (the optical
// depth is nearly linear in d there; linear in x = sqrt(d / D) it was 2.2 times too large at
// d = d_1 / 5). In units of the node index, q = (n - 1)^2 min(d / D, 1): the node j below
// sqrt(q), and the weight (q - j^2) / ((j + 1)^2 - j^2) = (q - j^2) / (2 j + 1). Per row the
// table holds 1 / D (0 where D = 0: every node at d = 0), so a row costs one division.
template <FloatVector V>
struct SegmentCells {
  alignas(32) float row[V::kLanes], row_w[V::kLanes], j[2][V::kLanes], wj[2][V::kLanes];
};

template <FloatVector V>
[[gnu::always_inline]] inline void segment_cells(const PixelFrame& f, const ViewRay<V>& v, V d, SegmentCells<V>& c) {
  const V zero(0.0f), one(1.0f);
  const int rows_half = f.rows_per_half, nd = f.distances;
  const V mu_h(f.mu_h);
  const V row_y = select(v.meets, (mu_h - v.mu) * V(f.ground_rows_inv), (v.mu - mu_h) * V(f.sky_rows_inv));
  V row, row_w;
  axis_cell_lanes(sqrt(max(min(row_y, one), zero)), rows_half, row, row_w);
  row = row + select(v.meets, zero, V(static_cast<float>(rows_half)));
  row.store(c.row), row_w.store(c.row_w);
  const V n1(static_cast<float>(nd - 1));
  for (int dm = 0; dm < 2; ++dm) {
    alignas(32) float inv_lengths[V::kLanes];
    for (int l = 0; l < V::kLanes; ++l) inv_lengths[l] = f.row_length_inv[static_cast<int>(c.row[l]) + dm];
    const V x2 = min(d * V::load(inv_lengths), one);
    V j, w_sqrt;
    axis_cell_lanes(sqrt(x2), nd, j, w_sqrt);
    const V wj = max(min((x2 * n1 * n1 - j * j) / (j + j + one), one), zero);
    j.store(c.j[dm]), wj.store(c.wj[dm]);
  }
}

// Optical depth at lane `l`: the two rows' nodes, four floats at a time (the fourth, the next
// node's, is not used; the table has padding after its last node).
template <FloatVector V>
[[gnu::always_inline]] inline void read_depth(const PixelFrame& f, const SegmentCells<V>& c, int l, float tau[3]) {
  Float4 acc(0.0f);
  const int row0 = static_cast<int>(c.row[l]);
  for (int dm = 0; dm < 2; ++dm) {
    const float w = dm ? c.row_w[l] : 1.0f - c.row_w[l];
    const float* t = f.depth + 3 * (static_cast<std::size_t>(row0 + dm) * f.distances + static_cast<int>(c.j[dm][l]));
    acc = acc + Float4(w) * (Float4::load(t) * Float4(1.0f - c.wj[dm][l]) + Float4::load(t + 3) * Float4(c.wj[dm][l]));
  }
  alignas(16) float a4[4];
  acc.store(a4);
  for (int k = 0; k < 3; ++k) tau[k] = a4[k];
}

// The in-scatter volume's nodes (frame_tables.h): the two parts of the segment x -> y = x + d v,
// d = min(length, d_end), from the 4D table,
//   P(x, y) = P(x) - T(x, y) P(y)   for P = rest and P = M (Bruneton's difference, part by part),
// T = exp(-tau), tau from the transmittance table, bilinear in (row of the ray's half, distance);
// P(x) from the sky slice (no ground), P(y) from the 4D table at y, read in x's half. 0 where
// d <= 0. Eight floats a view in `parts`: rest Rgb, M Rgb, two of padding (0).
template <FloatVector V>
void segment_parts_lanes(const PixelFrame& f, const ViewBatch& views, float* parts) {
  constexpr int L = V::kLanes;
  const V zero(0.0f), one(1.0f);
  const TableAxes& a = f.axes;
  for (int i = 0; i < views.padded_count(); i += L) {
    const ViewRay<V> v = view_ray<V>(f, views, i);
    V valid, d;
    segment_length(views, v, i, valid, d);
    SliceCells<V> cells;
    slice_cells(f, v, cells);
    SegmentCells<V> seg;
    segment_cells(f, v, d, seg);

    // y: its radius, sun cosine, azimuth and view coordinate in x's half (pixel_lanes.h).
    const V r(f.r_m), Rg(f.ground_m), Rt(f.top_m), H(f.horizon_top_m);
    const V rho2_y = max(zero, min(d * (d + V(2.0f) * r * v.mu) + V(f.rho2_m2), H * H));
    const V rho_y = sqrt(rho2_y);
    const V r_y = sqrt(rho2_y + Rg * Rg);
    const V mu_y = max(min((r * v.mu + d) / r_y, one), V(-1.0f));
    const V mu_s_y = max(min((r * V(f.mu_s) + d * v.nu) / r_y, one), V(-1.0f));
    const V sin_s_y = sqrt(max(zero, one - mu_s_y * mu_s_y));
    const V d_end_y = max(zero, v.d_end - d);
    const V alt_y = rho2_y / (r_y + Rg), to_top_y = (H * H - rho2_y) / (Rt + r_y);
    const V span_ground = rho_y - alt_y, span_sky = rho_y + H - to_top_y;
    const V u_ground = select(span_ground > zero, (d_end_y - alt_y) / select(span_ground > zero, span_ground, one), zero);
    const V u_sky = select(span_sky > zero, (d_end_y - to_top_y) / select(span_sky > zero, span_sky, one), zero);
    const V u_mu_y = max(min(select(v.meets, u_ground, u_sky), one), zero);
    // u_mu_s: piecewise linear in the sun's zenith angle (bruneton_mapping.h, unit_from_sun_angle).
    const V theta_y = fast_acos(mu_s_y), knee(static_cast<float>(kSunKnee_rad));
    const V u_s = select(theta_y < knee, V(static_cast<float>(kSunKneeUnit / kSunKnee_rad)) * theta_y,
                         V(static_cast<float>(kSunKneeUnit)) +
                             V(static_cast<float>(1.0 - kSunKneeUnit)) * (theta_y - knee) / V(f.theta_s_max_rad - static_cast<float>(kSunKnee_rad)));
    V ir, wr, is, ws, iphi, wphi, imu, wmu;
    axis_cell_lanes(rho_y / H, a.r, ir, wr);
    axis_cell_lanes(u_s, a.mu_s, is, ws);
    axis_cell_lanes(azimuth_unit(mu_y, v.nu, mu_s_y, sin_s_y), a.phi, iphi, wphi);
    axis_cell_lanes(u_mu_y, a.mu / 2, imu, wmu);
    imu = imu + select(v.meets, zero, V(static_cast<float>(a.mu / 2)));
    alignas(32) float c_ir[L], c_is[L], c_iphi[L], c_imu[L], c_wmu[L], c_w[8][L];
    ir.store(c_ir), is.store(c_is), iphi.store(c_iphi), imu.store(c_imu), wmu.store(c_wmu);
    corner_weights(wr, ws, wphi, c_w);

    alignas(32) float depth[3][L], sx[6][L], sy[6][L];
    for (int l = 0; l < L; ++l) {
      float tau[3];
      read_depth(f, seg, l, tau);
      for (int k = 0; k < 3; ++k) depth[k][l] = tau[k];
      // S(x): rest and M of the slice.
      float p[9];
      read_slice(f, cells, l, false, p);
      for (int k = 0; k < 6; ++k) sx[k][l] = p[k];
      // S(y): the 4D table, quadrilinear (TableReader::read's order).
      // (int first: a float -> size_t conversion is a branch on the sign bit.)
      const std::size_t node = 6 * ((((static_cast<std::size_t>(static_cast<int>(c_ir[l])) * a.mu_s + static_cast<int>(c_is[l])) * a.phi +
                                     static_cast<int>(c_iphi[l])) * a.mu) + static_cast<int>(c_imu[l]));
      float acc[6];
      read_air<V>(f, node, c_w, l, c_wmu[l], acc);
      for (int k = 0; k < 6; ++k) sy[k][l] = acc[k];
    }

    alignas(32) float p[6][L];
    for (int k = 0; k < 6; ++k) {
      const V t = min(fast_exp(-V::load(depth[k % 3])), one);
      select(valid, V::load(sx[k]) - t * V::load(sy[k]), zero).store(p[k]);
    }
    for (int l = 0; l < L && i + l < views.padded_count(); ++l) {
      float* out = parts + 8 * static_cast<std::size_t>(i + l);
      for (int k = 0; k < 6; ++k) out[k] = p[k][l];
      out[6] = out[7] = 0.0f;
    }
  }
}

}  // namespace

// L = max(rest + P_M(nu) M + [ground below the horizon], 0), bilinear in the slice's (u_mu, u_phi).
template <FloatVector V>
void precomputed_sky_lanes(const PixelFrame& f, const ViewBatch& views, RgbBatch& radiance) {
  constexpr int L = V::kLanes;
  for (int i = 0; i < views.padded_count(); i += L) {
    const ViewRay<V> v = view_ray<V>(f, views, i);
    SliceCells<V> cells;
    slice_cells(f, v, cells);
    alignas(32) float parts[9][L];
    for (int l = 0; l < L; ++l) {
      float p[9];
      read_slice(f, cells, l, true, p);
      for (int k = 0; k < 9; ++k) parts[k][l] = p[k];
    }
    const V phase = mie_phase(f, v.nu);
    float* out[3] = {radiance.r + i, radiance.g + i, radiance.b + i};
    for (int k = 0; k < 3; ++k) {
      const V ground = select(v.meets, V::load(parts[k + 6]), V(0.0f));
      max(V(0.0f), V::load(parts[k]) + phase * V::load(parts[k + 3]) + ground).store(out[k]);
    }
  }
}

// The segment x -> y = x + d v, d = min(length, d_end), per pixel from the frame tables:
//   T = exp(-tau), tau bilinear in (row of the ray's half, distance) of the transmittance table;
//   the parts P(x, y) = P(x) - T P(y) trilinear in (row, azimuth, distance) of the in-scatter
//   volume, the same cells in (row, distance);
//   S(x, y) = max(P_rest + P_M(nu) P_M, 0), the Mie phase at the pixel's own nu.
// T = 1, S = 0 where d <= 0.
template <FloatVector V>
void precomputed_segment_lanes(const PixelFrame& f, const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) {
  constexpr int L = V::kLanes;
  const V zero(0.0f), one(1.0f);
  const int nd = f.distances, nphi = f.inscatter_phi;
  for (int i = 0; i < views.padded_count(); i += L) {
    const ViewRay<V> v = view_ray<V>(f, views, i);
    V valid, d;
    segment_length(views, v, i, valid, d);
    SegmentCells<V> seg;
    segment_cells(f, v, d, seg);
    V iphi, wphi;
    axis_cell_lanes(v.u_phi, nphi, iphi, wphi);
    alignas(32) float c_iphi[L], c_w[4][L], c_wj_below[2][L];
    iphi.store(c_iphi);
    bilinear_weights(V::load(seg.row_w), wphi, c_w);
    for (int dm = 0; dm < 2; ++dm) (one - V::load(seg.wj[dm])).store(c_wj_below[dm]);

    alignas(32) float depth[3][L], parts[6][L];
    for (int l = 0; l < L; ++l) {
      float tau[3];
      read_depth(f, seg, l, tau);
      for (int k = 0; k < 3; ++k) depth[k][l] = tau[k];
      // The volume's 8 corners, (row, phi) = 00, 01, 10, 11, each the blend of its distance nodes
      // j and j + 1 (adjacent: j is the fastest index), from a sum of 0 in that order.
      const int row0 = static_cast<int>(seg.row[l]), phi0 = static_cast<int>(c_iphi[l]);
      f.inscatter_cells_ready->ensure(static_cast<std::size_t>(row0) * nphi + phi0, [&] { ensure_inscatter_cell(f, row0, phi0); });
#if defined(__AVX2__)
      Float8 acc(0.0f);
#else
      Float4 acc_lo(0.0f), acc_hi(0.0f);
#endif
      for (int corner = 0; corner < 4; ++corner) {
        const int dm = corner >> 1, dp = corner & 1;
        const float w = c_w[corner][l], wj = seg.wj[dm][l], wj_below = c_wj_below[dm][l];
        const float* q = f.inscatter + 8 * ((static_cast<std::size_t>(row0 + dm) * nphi + phi0 + dp) * nd + static_cast<int>(seg.j[dm][l]));
#if defined(__AVX2__)
        acc = acc + Float8(w) * (Float8::load(q) * Float8(wj_below) + Float8::load(q + 8) * Float8(wj));
#else
        acc_lo = acc_lo + Float4(w) * (Float4::load(q) * Float4(wj_below) + Float4::load(q + 8) * Float4(wj));
        acc_hi = acc_hi + Float4(w) * (Float4::load(q + 4) * Float4(wj_below) + Float4::load(q + 12) * Float4(wj));
#endif
      }
      alignas(32) float a8[8];
#if defined(__AVX2__)
      acc.store(a8);
#else
      acc_lo.store(a8), acc_hi.store(a8 + 4);
#endif
      for (int k = 0; k < 6; ++k) parts[k][l] = a8[k];
    }

    const V phase = mie_phase(f, v.nu);
    float* t_out[3] = {transmittance.r + i, transmittance.g + i, transmittance.b + i};
    float* s_out[3] = {inscatter.r + i, inscatter.g + i, inscatter.b + i};
    for (int k = 0; k < 3; ++k) {
      const V t = min(fast_exp(-V::load(depth[k])), one);
      const V s = max(zero, V::load(parts[k]) + phase * V::load(parts[k + 3]));
      select(valid, t, one).store(t_out[k]);
      select(valid, s, zero).store(s_out[k]);
    }
  }
}

void precomputed_sky_batch(const PixelFrame& f, const ViewBatch& views, RgbBatch& radiance) {
  precomputed_sky_lanes<FloatV>(f, views, radiance);
}
void precomputed_segment_batch(const PixelFrame& f, const ViewBatch& views, RgbBatch& transmittance, RgbBatch& inscatter) {
  precomputed_segment_lanes<FloatV>(f, views, transmittance, inscatter);
}

// The block's nodes: views at the row's cosine and the azimuth phi_k = pi k / (n - 1), lengths
// D_row (j / (n - 1))^2 (the transmittance table's distances).
void compute_inscatter_block(const PixelFrame& f, int row, int phi) {
  const int nd = f.distances;
  const double mu = f.row_cosine[row], sin_v = std::sqrt(std::max(0.0, 1.0 - mu * mu));
  const double phi_rad = kPi * phi / (f.inscatter_phi - 1);
  const double D = f.row_length_m[row];
  ViewBatch views;
  for (int j = 0; j < nd; ++j) {
    const double x = static_cast<double>(j) / (nd - 1);
    views.push(static_cast<float>(sin_v * std::cos(phi_rad)), static_cast<float>(sin_v * std::sin(phi_rad)), static_cast<float>(mu),
               static_cast<float>(D * x * x));
  }
  views.pad();
  alignas(32) float parts[8 * ViewBatch::kCapacity];
  segment_parts_lanes<FloatV>(f, views, parts);
  std::copy(parts, parts + 8 * nd, f.inscatter + 8 * (static_cast<std::size_t>(row) * f.inscatter_phi + phi) * nd);
}

// A cell's four blocks: (row, phi), (row, phi + 1), (row + 1, phi), (row + 1, phi + 1). Why a
// flag a cell as well as a block: a pixel then checks one flag instead of four.
void ensure_inscatter_cell(const PixelFrame& f, int row, int phi) {
  for (int corner = 0; corner < 4; ++corner) {
    const int r = row + (corner >> 1), p = phi + (corner & 1);
    f.inscatter_ready->ensure(static_cast<std::size_t>(r) * f.inscatter_phi + p, [&] { compute_inscatter_block(f, r, p); });
  }
}

template void precomputed_sky_lanes<Float4>(const PixelFrame&, const ViewBatch&, RgbBatch&);
template void precomputed_segment_lanes<Float4>(const PixelFrame&, const ViewBatch&, RgbBatch&, RgbBatch&);
#if defined(__AVX2__)
template void precomputed_sky_lanes<Float8>(const PixelFrame&, const ViewBatch&, RgbBatch&);
template void precomputed_segment_lanes<Float8>(const PixelFrame&, const ViewBatch&, RgbBatch&, RgbBatch&);
#endif

}  // namespace skyrender
