// CIEDE2000 against the published test data of Sharma, Wu & Dalal (2005), Table 1 (34 pairs,
// differences rounded to 4 decimals), and the colour conversions it is fed with.
#include <gtest/gtest.h>

#include <cmath>

#include "core/compare/ciede2000.h"
#include "core/compare/cielab.h"
#include "core/compare/false_colour.h"

namespace skyrender {
namespace {

struct SharmaPair {
  Lab a, b;
  double de2000;
};

// Sharma, Wu, Dalal, Color Res. Appl. 30(1):21-30, 2005, Table 1.
const SharmaPair kSharma[] = {
    {{50.0000, 2.6772, -79.7751}, {50.0000, 0.0000, -82.7485}, 2.0425},
    {{50.0000, 3.1571, -77.2803}, {50.0000, 0.0000, -82.7485}, 2.8615},
    {{50.0000, 2.8361, -74.0200}, {50.0000, 0.0000, -82.7485}, 3.4412},
    {{50.0000, -1.3802, -84.2814}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -1.1848, -84.8006}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, -0.9009, -85.5211}, {50.0000, 0.0000, -82.7485}, 1.0000},
    {{50.0000, 0.0000, 0.0000}, {50.0000, -1.0000, 2.0000}, 2.3669},
    {{50.0000, -1.0000, 2.0000}, {50.0000, 0.0000, 0.0000}, 2.3669},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0009}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0010}, 7.1792},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0011}, 7.2195},
    {{50.0000, 2.4900, -0.0010}, {50.0000, -2.4900, 0.0012}, 7.2195},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0009, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0010, -2.4900}, 4.8045},
    {{50.0000, -0.0010, 2.4900}, {50.0000, 0.0011, -2.4900}, 4.7461},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 0.0000, -2.5000}, 4.3065},
    {{50.0000, 2.5000, 0.0000}, {73.0000, 25.0000, -18.0000}, 27.1492},
    {{50.0000, 2.5000, 0.0000}, {61.0000, -5.0000, 29.0000}, 22.8977},
    {{50.0000, 2.5000, 0.0000}, {56.0000, -27.0000, -3.0000}, 31.9030},
    {{50.0000, 2.5000, 0.0000}, {58.0000, 24.0000, 15.0000}, 19.4535},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.1736, 0.5854}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2972, 0.0000}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 1.8634, 0.5757}, 1.0000},
    {{50.0000, 2.5000, 0.0000}, {50.0000, 3.2592, 0.3350}, 1.0000},
    {{60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}, 1.2644},
    {{63.0109, -31.0961, -5.8663}, {62.8187, -29.7946, -4.0864}, 1.2630},
    {{61.2901, 3.7196, -5.3901}, {61.4292, 2.2480, -4.9620}, 1.8731},
    {{35.0831, -44.1164, 3.7933}, {35.0232, -40.0716, 1.5901}, 1.8645},
    {{22.7233, 20.0904, -46.6940}, {23.0331, 14.9730, -42.5619}, 2.0373},
    {{36.4612, 47.8580, 18.3852}, {36.2715, 50.5065, 21.2231}, 1.4146},
    {{90.8027, -2.0831, 1.4410}, {91.1528, -1.6435, 0.0447}, 1.4441},
    {{90.9257, -0.5406, -0.9208}, {88.6381, -0.8985, -0.7239}, 1.5381},
    {{6.7747, -0.2908, -2.4247}, {5.8714, -0.0985, -2.2286}, 0.6377},
    {{2.0776, 0.0795, -1.1350}, {0.9033, -0.0636, -0.5514}, 0.9082},
};

TEST(Ciede2000, MatchesSharmaWuDalalTestData) {
  int i = 1;
  for (const SharmaPair& p : kSharma) {
    // The table is rounded to 4 decimals: half a unit of the last digit.
    EXPECT_NEAR(ciede2000(p.a, p.b), p.de2000, 0.5e-4) << "pair " << i;
    EXPECT_NEAR(ciede2000(p.b, p.a), p.de2000, 0.5e-4) << "pair " << i << " swapped";
    ++i;
  }
}

TEST(Ciede2000, ZeroForIdenticalColours) {
  for (const SharmaPair& p : kSharma) EXPECT_EQ(ciede2000(p.a, p.a), 0.0);
}

TEST(Cielab, WhiteBlackAndGreysAreNeutral) {
  const Lab white = srgb8_to_lab(255, 255, 255);
  EXPECT_NEAR(white.L, 100.0, 1e-9);
  EXPECT_NEAR(white.a, 0.0, 1e-9);
  EXPECT_NEAR(white.b, 0.0, 1e-9);
  const Lab black = srgb8_to_lab(0, 0, 0);
  EXPECT_NEAR(black.L, 0.0, 1e-9);
  for (int v = 1; v < 255; v += 17) {
    const Lab grey = srgb8_to_lab(v, v, v);
    EXPECT_NEAR(grey.a, 0.0, 1e-9) << v;
    EXPECT_NEAR(grey.b, 0.0, 1e-9) << v;
    EXPECT_LT(grey.L, srgb8_to_lab(v + 1, v + 1, v + 1).L);
  }
}

TEST(Cielab, SrgbPrimariesMatchPublishedLab) {
  // sRGB red, green, blue in CIELAB (D65), as tabulated e.g. by B. Lindbloom's calculator:
  // red (53.24, 80.09, 67.20), green (87.73, -86.18, 83.18), blue (32.30, 79.19, -107.86).
  const Lab r = srgb8_to_lab(255, 0, 0), g = srgb8_to_lab(0, 255, 0), b = srgb8_to_lab(0, 0, 255);
  EXPECT_NEAR(r.L, 53.24, 0.02);
  EXPECT_NEAR(r.a, 80.09, 0.05);
  EXPECT_NEAR(r.b, 67.20, 0.05);
  EXPECT_NEAR(g.L, 87.73, 0.02);
  EXPECT_NEAR(g.a, -86.18, 0.05);
  EXPECT_NEAR(g.b, 83.18, 0.05);
  EXPECT_NEAR(b.L, 32.30, 0.02);
  EXPECT_NEAR(b.a, 79.19, 0.05);
  EXPECT_NEAR(b.b, -107.86, 0.05);
}

TEST(Cielab, EightBitAndFloatPathsAgree) {
  for (int v = 0; v < 256; v += 5) {
    const Lab a = srgb8_to_lab(v, 255 - v, v / 2);
    const Lab b = srgb_to_lab(v / 255.0, (255 - v) / 255.0, (v / 2) / 255.0);
    EXPECT_NEAR(a.L, b.L, 1e-12);
    EXPECT_NEAR(a.a, b.a, 1e-12);
    EXPECT_NEAR(a.b, b.b, 1e-12);
  }
}

TEST(DeltaEStats, MeanPercentileAndMax) {
  std::vector<float> de(100);
  for (int i = 0; i < 100; ++i) de[i] = static_cast<float>((i * 37) % 100);  // a permutation of 0..99
  const DeltaEStats s = delta_e_stats(de);
  EXPECT_DOUBLE_EQ(s.mean, 49.5);
  EXPECT_DOUBLE_EQ(s.p95, 94.0);  // rank floor(0.95 * 99) = 94
  EXPECT_DOUBLE_EQ(s.max, 99.0);
  EXPECT_EQ(de[s.max_index], 99.0f);
}

TEST(Ciede2000Srgb8, PerPixelDifferences) {
  const std::vector<unsigned char> a = {255, 0, 0, 10, 10, 10};
  const std::vector<unsigned char> b = {255, 0, 0, 12, 10, 10};
  const std::vector<float> de = ciede2000_srgb8(a, b);
  ASSERT_EQ(de.size(), 2u);
  EXPECT_EQ(de[0], 0.0f);
  EXPECT_NEAR(de[1], ciede2000(srgb8_to_lab(10, 10, 10), srgb8_to_lab(12, 10, 10)), 1e-6);
  EXPECT_GT(de[1], 0.0f);
}

TEST(FalseColour, RampIsBlackAtZeroWhiteBeyondAndLightensOnItsLegs) {
  const SrgbColour zero = de2000_false_colour(0.0);
  EXPECT_EQ(zero.r + zero.g + zero.b, 0.0f);
  const SrgbColour nan = de2000_false_colour(std::nan(""));
  EXPECT_EQ(nan.r + nan.g + nan.b, 0.0f);
  const SrgbColour far = de2000_false_colour(1e6);
  EXPECT_EQ(far.r + far.g + far.b, 3.0f);
  // Lightness rises from black through blue, green to yellow, and from red to white (the step
  // yellow -> red is a change of hue that marks large differences).
  auto lightness = [](double de) {
    const SrgbColour c = de2000_false_colour(de);
    return srgb_to_lab(c.r, c.g, c.b).L;
  };
  for (double de = 0.25; de <= 5.0; de += 0.25) EXPECT_GT(lightness(de), lightness(de - 0.25)) << de;
  for (double de = 10.5; de <= 20.0; de += 0.5) EXPECT_GT(lightness(de), lightness(de - 0.5)) << de;
}

}  // namespace
}  // namespace skyrender
