// Float4 (core/common/float4.h) and the four-lane forms of fast_exp and fast_beer_lambert: every
// lane's bits equal the scalar function's, over the whole float range that matters (and NaN, the
// infinities and the range ends), so a model's batch path gives the pixel the scalar path gives.
// Where the build has AVX2, Float8 (float8.h) likewise, and every function written for both lane
// widths gives an eight-lane vector the bits of its two four-lane halves: the lane width of the
// build (FloatV) changes the speed, not the image.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/common/fast_angles.h"
#include "core/common/fast_exp.h"
#include "core/common/float4.h"
#include "core/common/float_lanes.h"
#include "core/sky/analytic/beer_lambert.h"
#include "core/sky/analytic/exponential_optical_depth.h"
#include "core/sky/analytic/phase_functions.h"
#include "core/sky/perez_lut/musgrave_transparency.h"

namespace skyrender {
namespace {

std::vector<float> arguments() {
  std::vector<float> x = {0.0f, -0.0f, 1e-30f, -1e-30f, 1e-8f, -1e-8f, 1e-2f, -1e-2f, 0.00999999f, 87.0f, -87.0f, -87.0001f,
                          88.0f, 88.5f, 100.0f, -100.0f, 1e30f, -1e30f,
                          std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                          std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::denorm_min()};
  // Every 997th float bit pattern between -120 and 120 (about 2.2 million values).
  for (std::uint32_t bits = 0; bits < 0x42F00000u; bits += 997) {
    const float f = std::bit_cast<float>(bits);
    x.push_back(f), x.push_back(-f);
  }
  while (x.size() % 8) x.push_back(1.0f);
  return x;
}

bool same_bits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b) || (std::isnan(a) && std::isnan(b)); }

TEST(Float4, FastExpLanesEqualTheScalarFastExpBitForBit) {
  const std::vector<float> x = arguments();
  for (std::size_t i = 0; i < x.size(); i += 4) {
    float out[4];
    fast_exp(Float4::load(&x[i])).store(out);
    for (int k = 0; k < 4; ++k) ASSERT_TRUE(same_bits(out[k], fast_exp(x[i + k]))) << "x = " << x[i + k] << ": " << out[k] << " vs " << fast_exp(x[i + k]);
  }
}

TEST(Float4, FastBeerLambertLanesEqualTheScalarFormBitForBit) {
  const std::vector<float> x = arguments();
  for (std::size_t i = 0; i < x.size(); i += 4) {
    const ExtinctionF4 e = fast_beer_lambert(Float4::load(&x[i]));
    float t[4], s[4];
    e.transmittance.store(t), e.scattered.store(s);
    for (int k = 0; k < 4; ++k) {
      const ExtinctionF want = fast_beer_lambert(x[i + k]);
      ASSERT_TRUE(same_bits(t[k], want.transmittance) && same_bits(s[k], want.scattered))
          << "tau = " << x[i + k] << ": (" << t[k] << ", " << s[k] << ") vs (" << want.transmittance << ", " << want.scattered << ")";
    }
  }
}

TEST(Float4, SelectMinMaxAndComparisonsPerLane) {
  const float a_[4] = {1.0f, -2.0f, std::numeric_limits<float>::quiet_NaN(), 4.0f};
  const float b_[4] = {0.5f, 3.0f, 0.0f, 4.0f};
  const Float4 a = Float4::load(a_), b = Float4::load(b_);
  float lt[4], mx[4], sel[4];
  select(a < b, Float4(1.0f), Float4(0.0f)).store(lt);
  max(a, b).store(mx);
  select(a >= b, a, b).store(sel);
  EXPECT_EQ(lt[0], 0.0f); EXPECT_EQ(lt[1], 1.0f); EXPECT_EQ(lt[2], 0.0f); EXPECT_EQ(lt[3], 0.0f);
  EXPECT_EQ(mx[0], 1.0f); EXPECT_EQ(mx[1], 3.0f); EXPECT_EQ(mx[2], 0.0f) << "max(NaN, 0) is 0"; EXPECT_EQ(mx[3], 4.0f);
  EXPECT_EQ(sel[0], 1.0f); EXPECT_EQ(sel[1], 3.0f); EXPECT_EQ(sel[2], 0.0f); EXPECT_EQ(sel[3], 4.0f);
  EXPECT_TRUE(any(a < b));
  EXPECT_FALSE(all(a < b));
  EXPECT_FALSE(any(a > Float4(100.0f)));
}

#if defined(__AVX2__)
TEST(Float8, FastExpAndBeerLambertLanesEqualTheScalarFormsBitForBit) {
  const std::vector<float> x = arguments();
  for (std::size_t i = 0; i < x.size(); i += 8) {
    float e[8], t[8], s[8];
    fast_exp(Float8::load(&x[i])).store(e);
    const ExtinctionLanes<Float8> b = fast_beer_lambert(Float8::load(&x[i]));
    b.transmittance.store(t), b.scattered.store(s);
    for (int k = 0; k < 8; ++k) {
      ASSERT_TRUE(same_bits(e[k], fast_exp(x[i + k]))) << "x = " << x[i + k];
      const ExtinctionF want = fast_beer_lambert(x[i + k]);
      ASSERT_TRUE(same_bits(t[k], want.transmittance) && same_bits(s[k], want.scattered)) << "tau = " << x[i + k];
    }
  }
}

// f on eight lanes against f on each four-lane half, over arguments in [lo, hi] (and the NaN,
// infinity and range-end cases of arguments() that fall there or not: every value is tried).
template <class F8, class F4>
void expect_halves(const char* what, F8 f8, F4 f4, float scale) {
  std::vector<float> x = arguments();
  for (float& v : x) v *= scale;
  for (std::size_t i = 0; i < x.size(); i += 8) {
    float wide[8], narrow[8];
    f8(Float8::load(&x[i])).store(wide);
    f4(Float4::load(&x[i])).store(narrow);
    f4(Float4::load(&x[i + 4])).store(narrow + 4);
    for (int k = 0; k < 8; ++k) ASSERT_TRUE(same_bits(wide[k], narrow[k])) << what << "(" << x[i + k] << "): " << wide[k] << " vs " << narrow[k];
  }
}

TEST(Float8, EveryLaneFunctionGivesTheBitsOfItsFourLaneForm) {
  // acos and the phase functions take cosines: the arguments scaled into about [-1.2, 1.2].
  expect_halves("fast_acos", [](Float8 v) { return fast_acos(v); }, [](Float4 v) { return fast_acos(v); }, 0.01f);
  expect_halves("fast_abs_atan2", [](Float8 v) { return fast_abs_atan2(v, Float8(0.3f) - v); },
                [](Float4 v) { return fast_abs_atan2(v, Float4(0.3f) - v); }, 1.0f);
  expect_halves("mean_of_exp_over_f", [](Float8 v) { return mean_of_exp_over_f(v); }, [](Float4 v) { return mean_of_exp_over_f(v); }, 1.0f);
  expect_halves("exponential_path_factor", [](Float8 v) { return exponential_path_factor(v); },
                [](Float4 v) { return exponential_path_factor(v); }, 1.0f);
  expect_halves("henyey_greenstein", [](Float8 v) { return henyey_greenstein_phase_per_sr(v, 0.76f); },
                [](Float4 v) { return henyey_greenstein_phase_per_sr(v, 0.76f); }, 0.01f);
  expect_halves("rayleigh_phase", [](Float8 v) { return rayleigh_phase_per_sr(v); }, [](Float4 v) { return rayleigh_phase_per_sr(v); }, 0.01f);
  expect_halves("sqrt / truncate / select", [](Float8 v) { return select(v > Float8(2.0f), sqrt(v), truncate(v) / Float8(3.0f)); },
                [](Float4 v) { return select(v > Float4(2.0f), sqrt(v), truncate(v) / Float4(3.0f)); }, 0.1f);
}

TEST(Float8, SelectMinMaxAndComparisonsPerLane) {
  const float a_[8] = {1.0f, -2.0f, std::numeric_limits<float>::quiet_NaN(), 4.0f, 5.0f, -6.0f, 7.0f, 8.0f};
  const float b_[8] = {0.5f, 3.0f, 0.0f, 4.0f, 6.0f, -7.0f, 7.5f, 8.0f};
  const Float8 a = Float8::load(a_), b = Float8::load(b_);
  float lt[8], mx[8];
  select(a < b, Float8(1.0f), Float8(0.0f)).store(lt);
  max(a, b).store(mx);
  const float want_lt[8] = {0, 1, 0, 0, 1, 0, 1, 0}, want_mx[8] = {1, 3, 0, 4, 6, -6, 7.5f, 8};
  for (int k = 0; k < 8; ++k) EXPECT_EQ(lt[k], want_lt[k]) << k;
  for (int k = 0; k < 8; ++k) EXPECT_EQ(mx[k], want_mx[k]) << k << " (max(NaN, 0) is 0)";
  EXPECT_TRUE(any(a < b));
  EXPECT_FALSE(all(a < b));
  EXPECT_FALSE(all(a > Float8(-100.0f))) << "the NaN lane compares false";
  EXPECT_TRUE(all((a > Float8(-100.0f)) | (b > Float8(-100.0f))));
  EXPECT_EQ(a.high().lane(0), 5.0f);
  EXPECT_EQ(a.low().lane(3), 4.0f);
}
#endif

#if defined(SKYRENDER_KERNELS_AVX2)
// The build said the kernels are AVX2 (CMake SKYRENDER_AVX2): this file was compiled as they are.
static_assert(FloatV::kLanes == 8, "SKYRENDER_AVX2 is on but the kernels' lane type is not Float8");
#endif

}  // namespace
}  // namespace skyrender
