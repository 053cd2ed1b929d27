#include "core/output/half_conversion.h"

#include <OpenImageIO/half.h>

#include <algorithm>

#include "core/output/image_writers.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define SKYRENDER_HAVE_F16C_PATH 1
#endif

namespace skyrender {
namespace {

std::uint16_t one_to_half(float v) { return Imath::half(std::min(v / kExrUnit_cd_m2, kExrHalfMax)).bits(); }

#ifdef SKYRENDER_HAVE_F16C_PATH
__attribute__((target("avx,f16c"))) void to_half_f16c(const float* v, std::size_t n, std::uint16_t* out) {
  const __m256 unit = _mm256_set1_ps(kExrUnit_cd_m2), max = _mm256_set1_ps(kExrHalfMax);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    // MINPS(max, x) = max < x ? max : x, which is std::min(x, max) (a NaN x stays NaN).
    const __m256 x = _mm256_min_ps(max, _mm256_div_ps(_mm256_loadu_ps(v + i), unit));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), _mm256_cvtps_ph(x, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC));
  }
  for (; i < n; ++i) out[i] = one_to_half(v[i]);
}

bool cpu_has_f16c() {
  static const bool has = __builtin_cpu_supports("avx") && __builtin_cpu_supports("f16c");
  return has;
}
#endif

}  // namespace

void radiance_to_half(const float* radiance_cd_m2, std::size_t n, std::uint16_t* half_bits) {
#ifdef SKYRENDER_HAVE_F16C_PATH
  if (cpu_has_f16c()) {
    to_half_f16c(radiance_cd_m2, n, half_bits);
    return;
  }
#endif
  for (std::size_t i = 0; i < n; ++i) half_bits[i] = one_to_half(radiance_cd_m2[i]);
}

}  // namespace skyrender
