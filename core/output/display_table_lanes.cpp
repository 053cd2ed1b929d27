#include "core/output/display_table_lanes.h"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace skyrender {

#if defined(__AVX2__)

bool display_table_lanes_available() { return true; }

std::uint32_t display_table_lookup8(const DisplayTableView& t, const Rgb* px, float scale, std::uint8_t* out) {
  static_assert(sizeof(Rgb) == 3 * sizeof(float), "Rgb is three packed floats");
  // Eight packed R, G, B triples to three vectors: R at floats 0, 3, ..., 21 lies in the first
  // vector's lanes 0, 3, 6, the second's 1, 4, 7 and the third's 2, 5 (G and B one and two on).
  const float* f = &px->r;
  const __m256 m0 = _mm256_loadu_ps(f), m1 = _mm256_loadu_ps(f + 8), m2 = _mm256_loadu_ps(f + 16);
  const auto channel = [&](__m256i i0, __m256i i1, __m256i i2, int from1, int from2) {
    return _mm256_blend_ps(_mm256_blend_ps(_mm256_permutevar8x32_ps(m0, i0), _mm256_permutevar8x32_ps(m1, i1), from1),
                           _mm256_permutevar8x32_ps(m2, i2), from2);
  };
  const __m256 s = _mm256_set1_ps(scale);
  const __m256 rgb[3] = {
      _mm256_mul_ps(channel(_mm256_setr_epi32(0, 3, 6, 0, 0, 0, 0, 0), _mm256_setr_epi32(0, 0, 0, 1, 4, 7, 0, 0),
                            _mm256_setr_epi32(0, 0, 0, 0, 0, 0, 2, 5), 0x38, 0xC0), s),
      _mm256_mul_ps(channel(_mm256_setr_epi32(1, 4, 7, 0, 0, 0, 0, 0), _mm256_setr_epi32(0, 0, 0, 2, 5, 0, 0, 0),
                            _mm256_setr_epi32(0, 0, 0, 0, 0, 0, 3, 6), 0x18, 0xE0), s),
      _mm256_mul_ps(channel(_mm256_setr_epi32(2, 5, 0, 0, 0, 0, 0, 0), _mm256_setr_epi32(0, 0, 0, 3, 6, 0, 0, 0),
                            _mm256_setr_epi32(0, 0, 0, 0, 0, 1, 4, 7), 0x1C, 0xE0), s)};
  // In the domain: ordered comparisons, so a NaN fails them.
  const __m256 zero = _mm256_setzero_ps(), top = _mm256_set1_ps(t.domain_max);
  __m256 inside = _mm256_castsi256_ps(_mm256_set1_epi32(-1));
  for (const __m256 c : rgb)
    inside = _mm256_and_ps(inside, _mm256_and_ps(_mm256_cmp_ps(c, zero, _CMP_GE_OQ), _mm256_cmp_ps(c, top, _CMP_LE_OQ)));
  std::uint32_t left = static_cast<std::uint32_t>(~_mm256_movemask_ps(inside)) & 0xFFu;
  if (left == 0xFFu) return left;

  // The shaper's coordinates (lanes outside the domain read the cell of 0, and are left).
  const int N = t.size;
  const __m256 offset = _mm256_set1_ps(t.shaper_offset), to_u = _mm256_set1_ps(t.shaper_to_u);
  const __m256i b0 = _mm256_set1_epi32(static_cast<int>(t.shaper_b0)), last_cell = _mm256_set1_epi32(N - 2);
  __m256 frac[3];
  __m256i index[3];
  for (int k = 0; k < 3; ++k) {
    const __m256 x = _mm256_and_ps(rgb[k], inside);
    const __m256 u = _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_sub_epi32(_mm256_castps_si256(_mm256_add_ps(x, offset)), b0)), to_u);
    index[k] = _mm256_min_epi32(_mm256_cvttps_epi32(u), last_cell);
    frac[k] = _mm256_sub_ps(u, _mm256_cvtepi32_ps(index[k]));
  }
  const __m256i cells_per_axis = _mm256_set1_epi32(N - 1);
  const __m256i cell = _mm256_add_epi32(
      _mm256_mullo_epi32(_mm256_add_epi32(_mm256_mullo_epi32(index[0], cells_per_axis), index[1]), cells_per_axis), index[2]);
  const __m256i byte = _mm256_set1_epi32(0xFF);
  const __m256i flag = _mm256_and_si256(_mm256_i32gather_epi32(reinterpret_cast<const int*>(t.exact_cell), cell, 1), byte);
  left |= static_cast<std::uint32_t>(_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpgt_epi32(flag, _mm256_setzero_si256()))));
  if (left == 0xFFu) return left;

  // The tetrahedron: the fractions sorted, a >= b >= c, with the per-pixel look-up's ties; its
  // two inner corners o1 (along a's axis) and o2 (a's and b's).
  const int sr = N * N * 4, sg = N * 4, sb = 4;
  const __m256 fr = frac[0], fg = frac[1], fb = frac[2];
  const __m256 rg = _mm256_cmp_ps(fr, fg, _CMP_GE_OQ), gb = _mm256_cmp_ps(fg, fb, _CMP_GE_OQ), rb = _mm256_cmp_ps(fr, fb, _CMP_GE_OQ);
  const __m256 bg = _mm256_cmp_ps(fb, fg, _CMP_GE_OQ), br = _mm256_cmp_ps(fb, fr, _CMP_GE_OQ);
  const auto sel = [](__m256 m, __m256 a, __m256 b) { return _mm256_blendv_ps(b, a, m); };
  const auto seli = [](__m256 m, int a, __m256i b) {
    return _mm256_castps_si256(_mm256_blendv_ps(_mm256_castsi256_ps(b), _mm256_castsi256_ps(_mm256_set1_epi32(a)), m));
  };
  const auto one_of = [](__m256 m, int a, int b) {
    return _mm256_castps_si256(_mm256_blendv_ps(_mm256_castsi256_ps(_mm256_set1_epi32(b)), _mm256_castsi256_ps(_mm256_set1_epi32(a)), m));
  };
  // r >= g: (r g b) where g >= b, (r b g) where r >= b, else (b r g).
  const __m256 a1 = sel(gb, fr, sel(rb, fr, fb)), b1 = sel(gb, fg, sel(rb, fb, fr)), c1 = sel(gb, fb, fg);
  const __m256i o1_1 = one_of(_mm256_or_ps(gb, rb), sr, sb), o2_1 = one_of(gb, sr + sg, sr + sb);
  // g > r: (b g r) where b >= g, (g b r) where b >= r, else (g r b).
  const __m256 a2 = sel(bg, fb, fg), b2 = sel(bg, fg, sel(br, fb, fr)), c2 = sel(bg, fr, sel(br, fr, fb));
  const __m256i o1_2 = one_of(bg, sb, sg), o2_2 = seli(bg, sg + sb, one_of(br, sg + sb, sr + sg));
  const __m256 a = sel(rg, a1, a2), b = sel(rg, b1, b2), c = sel(rg, c1, c2);
  const __m256i o1 = _mm256_castps_si256(sel(rg, _mm256_castsi256_ps(o1_1), _mm256_castsi256_ps(o1_2)));
  const __m256i o2 = _mm256_castps_si256(sel(rg, _mm256_castsi256_ps(o2_1), _mm256_castsi256_ps(o2_2)));
  const __m256 w0 = _mm256_sub_ps(_mm256_set1_ps(1.0f), a), w1 = _mm256_sub_ps(a, b), w2 = _mm256_sub_ps(b, c), w3 = c;

  const __m256i base = _mm256_add_epi32(_mm256_add_epi32(_mm256_mullo_epi32(index[0], _mm256_set1_epi32(sr)),
                                                         _mm256_mullo_epi32(index[1], _mm256_set1_epi32(sg))),
                                        _mm256_mullo_epi32(index[2], _mm256_set1_epi32(sb)));
  alignas(32) std::int32_t at[3][8];
  alignas(32) float w[4][8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(at[0]), base);
  _mm256_store_si256(reinterpret_cast<__m256i*>(at[1]), _mm256_add_epi32(base, o1));
  _mm256_store_si256(reinterpret_cast<__m256i*>(at[2]), _mm256_add_epi32(base, o2));
  _mm256_store_ps(w[0], w0), _mm256_store_ps(w[1], w1), _mm256_store_ps(w[2], w2), _mm256_store_ps(w[3], w3);
  // Each pixel: its four corners (R, G, B, 0) blended on one 4-float vector,
  // w0 c000 + w1 c1 + w2 c2 + w3 c111 left to right (no fused multiply-add: the per-pixel
  // order), then the code: the shaped value clamped to [0, 1], 65535 steps, rounded, through the
  // code table.
  const __m128 zero4 = _mm_setzero_ps(), one4 = _mm_set1_ps(1.0f), steps4 = _mm_set1_ps(65535.0f), half4 = _mm_set1_ps(0.5f);
  for (int i = 0; i < 8; ++i) {
    if (left >> i & 1u) continue;
    const float* c000 = t.table + at[0][i];
    __m128 v = _mm_mul_ps(_mm_set1_ps(w[0][i]), _mm_load_ps(c000));
    v = _mm_add_ps(v, _mm_mul_ps(_mm_set1_ps(w[1][i]), _mm_load_ps(t.table + at[1][i])));
    v = _mm_add_ps(v, _mm_mul_ps(_mm_set1_ps(w[2][i]), _mm_load_ps(t.table + at[2][i])));
    v = _mm_add_ps(v, _mm_mul_ps(_mm_set1_ps(w[3][i]), _mm_load_ps(c000 + sr + sg + sb)));
    const __m128i step = _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(_mm_min_ps(_mm_max_ps(v, zero4), one4), steps4), half4));
    out[3 * i + 0] = t.codes[_mm_cvtsi128_si32(step)];
    out[3 * i + 1] = t.codes[_mm_extract_epi32(step, 1)];
    out[3 * i + 2] = t.codes[_mm_extract_epi32(step, 2)];
  }
  return left;
}

#else

bool display_table_lanes_available() { return false; }

std::uint32_t display_table_lookup8(const DisplayTableView&, const Rgb*, float, std::uint8_t*) { return 0xFFu; }

#endif

}  // namespace skyrender
