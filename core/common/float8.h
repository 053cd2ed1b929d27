#pragma once
// Float8: eight floats processed together, the AVX2 twin of Float4 (float4.h), with the same
// operations under the same names, so that the models' batch loops are written once over FloatV
// (float_lanes.h) and run on eight lanes where the build targets AVX2. AVX's add/mul/div/sqrt
// round exactly like SSE's and the scalar forms, so a lane's bits do not depend on the width
// (tested: tests/common/float4_test.cpp). Only defined where the target has AVX2 (the integer
// shift of exp2_of_integer needs it).
#if defined(__AVX2__)
#include <immintrin.h>

#include "core/common/float4.h"

namespace skyrender {

struct Float8 {
  static constexpr int kLanes = 8;
  __m256 v;

  Float8() = default;
  explicit Float8(__m256 x) : v(x) {}
  explicit Float8(float s) : v(_mm256_set1_ps(s)) {}

  static Float8 load(const float* p) { return Float8(_mm256_loadu_ps(p)); }
  void store(float* p) const { _mm256_storeu_ps(p, v); }
  float lane(int i) const {
    alignas(32) float a[8];
    _mm256_store_ps(a, v);
    return a[i];
  }
  // Lanes 0-3 and 4-7 as Float4 (for the texture gather, which works four lanes at a time).
  Float4 low() const { return Float4(_mm256_castps256_ps128(v)); }
  Float4 high() const { return Float4(_mm256_extractf128_ps(v, 1)); }
};

// The ordered, quiet predicates: false where either operand is NaN, as SSE's cmplt/cmple/...
inline Float8 operator+(Float8 a, Float8 b) { return Float8(_mm256_add_ps(a.v, b.v)); }
inline Float8 operator-(Float8 a, Float8 b) { return Float8(_mm256_sub_ps(a.v, b.v)); }
inline Float8 operator*(Float8 a, Float8 b) { return Float8(_mm256_mul_ps(a.v, b.v)); }
inline Float8 operator/(Float8 a, Float8 b) { return Float8(_mm256_div_ps(a.v, b.v)); }
inline Float8 operator-(Float8 a) { return Float8(_mm256_xor_ps(a.v, _mm256_set1_ps(-0.0f))); }
inline Float8 operator<(Float8 a, Float8 b) { return Float8(_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ)); }
inline Float8 operator<=(Float8 a, Float8 b) { return Float8(_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ)); }
inline Float8 operator>(Float8 a, Float8 b) { return Float8(_mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ)); }
inline Float8 operator>=(Float8 a, Float8 b) { return Float8(_mm256_cmp_ps(a.v, b.v, _CMP_GE_OQ)); }
inline Float8 operator==(Float8 a, Float8 b) { return Float8(_mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ)); }
inline Float8 operator&(Float8 a, Float8 b) { return Float8(_mm256_and_ps(a.v, b.v)); }
inline Float8 operator|(Float8 a, Float8 b) { return Float8(_mm256_or_ps(a.v, b.v)); }
inline Float8 operator!(Float8 m) { return Float8(_mm256_xor_ps(m.v, _mm256_castsi256_ps(_mm256_set1_epi32(-1)))); }
// min/max return b where a is NaN, as SSE's.
inline Float8 min(Float8 a, Float8 b) { return Float8(_mm256_min_ps(a.v, b.v)); }
inline Float8 max(Float8 a, Float8 b) { return Float8(_mm256_max_ps(a.v, b.v)); }
inline Float8 sqrt(Float8 a) { return Float8(_mm256_sqrt_ps(a.v)); }
inline Float8 abs(Float8 a) { return Float8(_mm256_andnot_ps(_mm256_set1_ps(-0.0f), a.v)); }
inline Float8 select(Float8 mask, Float8 a, Float8 b) { return Float8(_mm256_blendv_ps(b.v, a.v, mask.v)); }
inline bool any(Float8 mask) { return _mm256_movemask_ps(mask.v) != 0; }
inline bool all(Float8 mask) { return _mm256_movemask_ps(mask.v) == 0xFF; }
inline Float8 truncate(Float8 a) { return Float8(_mm256_cvtepi32_ps(_mm256_cvttps_epi32(a.v))); }
inline Float8 exp2_of_integer(Float8 n) {
  const __m256i e = _mm256_slli_epi32(_mm256_add_epi32(_mm256_cvttps_epi32(n.v), _mm256_set1_epi32(127)), 23);
  return Float8(_mm256_castsi256_ps(e));
}

}  // namespace skyrender
#endif
