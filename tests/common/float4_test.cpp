// Float4 (core/common/float4.h) and the four-lane forms of fast_exp and fast_beer_lambert: every
// lane's bits equal the scalar function's, over the whole float range that matters (and NaN, the
// infinities and the range ends), so a model's batch path gives the pixel the scalar path gives.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/common/fast_exp.h"
#include "core/common/float4.h"
#include "core/models/beer_lambert.h"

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
  while (x.size() % 4) x.push_back(1.0f);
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

}  // namespace
}  // namespace skyrender
