#pragma once
// exp(x) for the per-pixel transmittance of three channels (the thesis and the analytic models):
// std::exp on floats costs ~5 ns a call, this ~1.5 ns. n = the integer nearest x log2(e); the
// remainder g = x - n ln 2 by Cody and Waite's two-part ln 2 (the high part has 12 trailing zero
// bits, so n ln2_hi is exact for |n| < 2^12 and g keeps every digit: without the split the float
// rounding of x log2(e) alone cost 1e-5 relative at |x| = 87); e^g by its Taylor series to degree
// 6 on |g| <= ln 2 / 2 (truncation (ln 2 / 2)^7 / 7! = 1.2e-7), 2^n by the exponent bits.
// Relative error <= 5e-7 for every |x| <= 87; 0 below -87 (exp < 1.6e-38), and x is clamped to 88
// above.
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/common/float_lanes.h"

namespace skyrender {

inline float fast_exp(float x) {
  if (!(x >= -87.0f)) return 0.0f;  // also NaN -> 0: a transmittance, never NaN
  if (x > 88.0f) x = 88.0f;
  const float t = x * 1.44269504f;
  // Round to nearest by the 1.5 * 2^23 trick (no SSE4.1 roundss in a portable build); |t| < 128.
  const float n = (t + 12582912.0f) - 12582912.0f;
  const float g = (x - n * 0.693145752f) - n * 1.42860682e-6f;  // ln 2 = 0.693145752 + 1.42860682e-6
  const float p =
      1.0f + g * (1.0f + g * (0.5f + g * (1.0f / 6.0f + g * (1.0f / 24.0f + g * (1.0f / 120.0f + g * (1.0f / 720.0f))))));
  const float scale = std::bit_cast<float>(static_cast<std::uint32_t>(static_cast<std::int32_t>(n) + 127) << 23);
  return p * scale;
}

// fast_exp on four or eight lanes: the same operations in the same order, so every lane's bits
// equal fast_exp's (tested); out-of-range lanes are computed on a clamped argument and then replaced.
template <FloatVector V>
inline V fast_exp(V x) {
  const V in_range = x >= V(-87.0f);  // false for NaN too -> 0
  const V xc = max(min(x, V(88.0f)), V(-87.0f));
  const V t = xc * V(1.44269504f);
  const V n = (t + V(12582912.0f)) - V(12582912.0f);
  const V g = (xc - n * V(0.693145752f)) - n * V(1.42860682e-6f);
  const V p =
      V(1.0f) +
      g * (V(1.0f) +
           g * (V(0.5f) +
                g * (V(1.0f / 6.0f) + g * (V(1.0f / 24.0f) + g * (V(1.0f / 120.0f) + g * V(1.0f / 720.0f))))));
  return select(in_range, p * exp2_of_integer(n), V(0.0f));
}

}  // namespace skyrender
