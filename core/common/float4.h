#pragma once
// Float4: four floats processed together, for the per-pixel loops of the models (a batch of view
// rays, atmosphere_model.h). SSE2 by hand where the target has it (every x86-64): GCC's
// auto-vectoriser gives up on these loops (branches, int <-> float bit tricks, sqrt with errno),
// and SSE's add/mul/div/sqrt round exactly like their scalar forms, so a lane's bits are those of
// the same float expression written for one value. A plain four-float fallback elsewhere.
// Its eight-lane AVX2 twin is Float8 (float8.h); which of the two a build's kernels use is FloatV
// (float_lanes.h). The texture gather of the thesis model works on Float4 at either width.
//
// Masks are Float4 too (all ones / all zeros per lane, from the comparisons); select(m, a, b) takes
// a where m is set, b elsewhere.
#include <bit>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#else
#include <cmath>
#include <utility>
#endif

namespace skyrender {

#if defined(__SSE2__)

struct Float4 {
  static constexpr int kLanes = 4;
  __m128 v;

  Float4() = default;
  explicit Float4(__m128 x) : v(x) {}
  explicit Float4(float s) : v(_mm_set1_ps(s)) {}

  static Float4 load(const float* p) { return Float4(_mm_loadu_ps(p)); }
  void store(float* p) const { _mm_storeu_ps(p, v); }
  float lane(int i) const {
    alignas(16) float a[4];
    _mm_store_ps(a, v);
    return a[i];
  }
};

inline Float4 operator+(Float4 a, Float4 b) { return Float4(_mm_add_ps(a.v, b.v)); }
inline Float4 operator-(Float4 a, Float4 b) { return Float4(_mm_sub_ps(a.v, b.v)); }
inline Float4 operator*(Float4 a, Float4 b) { return Float4(_mm_mul_ps(a.v, b.v)); }
inline Float4 operator/(Float4 a, Float4 b) { return Float4(_mm_div_ps(a.v, b.v)); }
inline Float4 operator-(Float4 a) { return Float4(_mm_xor_ps(a.v, _mm_set1_ps(-0.0f))); }
inline Float4 operator<(Float4 a, Float4 b) { return Float4(_mm_cmplt_ps(a.v, b.v)); }
inline Float4 operator<=(Float4 a, Float4 b) { return Float4(_mm_cmple_ps(a.v, b.v)); }
inline Float4 operator>(Float4 a, Float4 b) { return Float4(_mm_cmpgt_ps(a.v, b.v)); }
inline Float4 operator>=(Float4 a, Float4 b) { return Float4(_mm_cmpge_ps(a.v, b.v)); }
inline Float4 operator==(Float4 a, Float4 b) { return Float4(_mm_cmpeq_ps(a.v, b.v)); }
inline Float4 operator&(Float4 a, Float4 b) { return Float4(_mm_and_ps(a.v, b.v)); }
inline Float4 operator|(Float4 a, Float4 b) { return Float4(_mm_or_ps(a.v, b.v)); }
// The complement of a mask (!(a > b) is true where a <= b or either is NaN).
inline Float4 operator!(Float4 m) { return Float4(_mm_xor_ps(m.v, _mm_castsi128_ps(_mm_set1_epi32(-1)))); }
// min/max return b where a is NaN (SSE's rule): max(x, 0) maps a NaN x to 0.
inline Float4 min(Float4 a, Float4 b) { return Float4(_mm_min_ps(a.v, b.v)); }
inline Float4 max(Float4 a, Float4 b) { return Float4(_mm_max_ps(a.v, b.v)); }
inline Float4 sqrt(Float4 a) { return Float4(_mm_sqrt_ps(a.v)); }
inline Float4 abs(Float4 a) { return Float4(_mm_andnot_ps(_mm_set1_ps(-0.0f), a.v)); }
inline Float4 select(Float4 mask, Float4 a, Float4 b) {
  return Float4(_mm_or_ps(_mm_and_ps(mask.v, a.v), _mm_andnot_ps(mask.v, b.v)));
}
inline bool any(Float4 mask) { return _mm_movemask_ps(mask.v) != 0; }
inline bool all(Float4 mask) { return _mm_movemask_ps(mask.v) == 0xF; }
// Toward zero to an integer, for |a| < 2^31.
inline Float4 truncate(Float4 a) { return Float4(_mm_cvtepi32_ps(_mm_cvttps_epi32(a.v))); }
// Rows to columns: afterwards a holds the first lanes of the four inputs, b the second, ...
inline void transpose(Float4& a, Float4& b, Float4& c, Float4& d) { _MM_TRANSPOSE4_PS(a.v, b.v, c.v, d.v); }
// 2^n for integer-valued n in [-126, 127], by the exponent bits.
inline Float4 exp2_of_integer(Float4 n) {
  const __m128i e = _mm_slli_epi32(_mm_add_epi32(_mm_cvttps_epi32(n.v), _mm_set1_epi32(127)), 23);
  return Float4(_mm_castsi128_ps(e));
}

#else

struct Float4 {
  static constexpr int kLanes = 4;
  float v[4];

  Float4() = default;
  explicit Float4(float s) : v{s, s, s, s} {}

  static Float4 load(const float* p) { Float4 r; for (int i = 0; i < 4; ++i) r.v[i] = p[i]; return r; }
  void store(float* p) const { for (int i = 0; i < 4; ++i) p[i] = v[i]; }
  float lane(int i) const { return v[i]; }
};

namespace float4_detail {
template <class F>
Float4 map(Float4 a, Float4 b, F f) { Float4 r; for (int i = 0; i < 4; ++i) r.v[i] = f(a.v[i], b.v[i]); return r; }
inline float mask(bool c) { return std::bit_cast<float>(c ? 0xFFFFFFFFu : 0u); }
inline std::uint32_t bits(float x) { return std::bit_cast<std::uint32_t>(x); }
}  // namespace float4_detail

inline Float4 operator+(Float4 a, Float4 b) { return float4_detail::map(a, b, [](float x, float y) { return x + y; }); }
inline Float4 operator-(Float4 a, Float4 b) { return float4_detail::map(a, b, [](float x, float y) { return x - y; }); }
inline Float4 operator*(Float4 a, Float4 b) { return float4_detail::map(a, b, [](float x, float y) { return x * y; }); }
inline Float4 operator/(Float4 a, Float4 b) { return float4_detail::map(a, b, [](float x, float y) { return x / y; }); }
inline Float4 operator-(Float4 a) { return Float4(0.0f) - a; }
inline Float4 operator<(Float4 a, Float4 b) { return float4_detail::map(a, b, [](float x, float y) { return float4_detail::mask(x < y); }); }
inline Float4 operator<=(Float4 a, Float4 b) { return float4_detail::map(a, b, [](float x, float y) { return float4_detail::mask(x <= y); }); }
inline Float4 operator>(Float4 a, Float4 b) { return float4_detail::map(a, b, [](float x, float y) { return float4_detail::mask(x > y); }); }
inline Float4 operator>=(Float4 a, Float4 b) { return float4_detail::map(a, b, [](float x, float y) { return float4_detail::mask(x >= y); }); }
inline Float4 operator==(Float4 a, Float4 b) { return float4_detail::map(a, b, [](float x, float y) { return float4_detail::mask(x == y); }); }
inline Float4 operator&(Float4 a, Float4 b) {
  return float4_detail::map(a, b, [](float x, float y) { return std::bit_cast<float>(float4_detail::bits(x) & float4_detail::bits(y)); });
}
inline Float4 operator|(Float4 a, Float4 b) {
  return float4_detail::map(a, b, [](float x, float y) { return std::bit_cast<float>(float4_detail::bits(x) | float4_detail::bits(y)); });
}
inline Float4 operator!(Float4 m) {
  Float4 r;
  for (int i = 0; i < 4; ++i) r.v[i] = std::bit_cast<float>(~float4_detail::bits(m.v[i]));
  return r;
}
inline Float4 min(Float4 a, Float4 b) { return float4_detail::map(a, b, [](float x, float y) { return x < y ? x : y; }); }
inline Float4 max(Float4 a, Float4 b) { return float4_detail::map(a, b, [](float x, float y) { return x > y ? x : y; }); }
inline Float4 sqrt(Float4 a) { Float4 r; for (int i = 0; i < 4; ++i) r.v[i] = std::sqrt(a.v[i]); return r; }
inline Float4 abs(Float4 a) { Float4 r; for (int i = 0; i < 4; ++i) r.v[i] = std::abs(a.v[i]); return r; }
inline Float4 select(Float4 m, Float4 a, Float4 b) {
  Float4 r;
  for (int i = 0; i < 4; ++i) r.v[i] = float4_detail::bits(m.v[i]) ? a.v[i] : b.v[i];
  return r;
}
inline bool any(Float4 m) { for (float x : m.v) if (float4_detail::bits(x)) return true; return false; }
inline bool all(Float4 m) { for (float x : m.v) if (!float4_detail::bits(x)) return false; return true; }
inline Float4 truncate(Float4 a) {
  Float4 r;
  for (int i = 0; i < 4; ++i) r.v[i] = static_cast<float>(static_cast<std::int32_t>(a.v[i]));
  return r;
}
inline void transpose(Float4& a, Float4& b, Float4& c, Float4& d) {
  Float4* m[4] = {&a, &b, &c, &d};
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) std::swap(m[i]->v[j], m[j]->v[i]);
}
inline Float4 exp2_of_integer(Float4 n) {
  Float4 r;
  for (int i = 0; i < 4; ++i) r.v[i] = std::bit_cast<float>(static_cast<std::uint32_t>(static_cast<std::int32_t>(n.v[i]) + 127) << 23);
  return r;
}

#endif

}  // namespace skyrender
