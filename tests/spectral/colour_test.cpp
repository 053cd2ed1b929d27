// core/spectral against published colorimetry: the CIE 1931 2-degree observer's ybar integral and
// peak, the D65 white point of Rec.709 / sRGB, the Yxy round trip, and the 683 lm/W photometric
// scale of spectrum_to_xyz.
#include <gtest/gtest.h>

#include <cmath>

#include "core/spectral/color.h"
#include "core/spectral/gamut.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

// The integral of ybar over 360-830 nm is 106.857 nm (CIE 015:2018, 1 nm table); the project's
// 48 point samples at 10 nm give it to within the rule's error, well under 0.5 %.
TEST(CieObserver, YbarIntegralAndPeakArePublished) {
  double sum_nm = 0.0;
  for (std::size_t i = 0; i < kSpectrumSamples; ++i) sum_nm += cie_ybar()[i] * 10.0;
  EXPECT_NEAR(sum_nm / 106.857, 1.0, 0.005) << sum_nm;
  EXPECT_NEAR(cie_cmf_at(555.0).Y, 1.0, 0.003);  // ybar(555) = 1.0000 (CIE 1931)
  EXPECT_LT(cie_cmf_at(400.0).Y, 0.001);
  EXPECT_LT(cie_cmf_at(700.0).Y, 0.005);
}

// A flat spectral radiance of 1 W m^-2 sr^-1 nm^-1 has luminance 683 lm/W times the ybar integral.
TEST(SpectrumToXyz, FlatSpectrumHasThePhotometricLuminance) {
  double sum_nm = 0.0;
  for (std::size_t i = 0; i < kSpectrumSamples; ++i) sum_nm += cie_ybar()[i] * 10.0;
  const Xyz xyz = spectrum_to_xyz(Spectrum(1.0));
  EXPECT_NEAR(xyz.Y, 683.0 * sum_nm, 1e-9 * xyz.Y);
  // The equal-energy white is at x = y = 1/3 (the CMFs have equal integrals, to the 10 nm rule).
  const Yxy e = to_Yxy(xyz);
  EXPECT_NEAR(e.x, 1.0 / 3.0, 0.003);
  EXPECT_NEAR(e.y, 1.0 / 3.0, 0.003);
}

// Rec.709 / sRGB: D65 (x 0.3127, y 0.3290) is R = G = B = Y; the primaries' chromaticities.
TEST(LinearSrgb, D65IsWhiteAndThePrimariesAreRec709s) {
  const Rgb white = to_linear_srgb(to_xyz(Yxy{1.0, 0.3127, 0.3290}));
  EXPECT_NEAR(white.r, 1.0f, 2e-3f);
  EXPECT_NEAR(white.g, 1.0f, 2e-3f);
  EXPECT_NEAR(white.b, 1.0f, 2e-3f);
  const Yxy red = to_Yxy(to_xyz(Rgb{1.0f, 0.0f, 0.0f}));
  EXPECT_NEAR(red.x, 0.64, 1e-3);
  EXPECT_NEAR(red.y, 0.33, 1e-3);
  const Yxy green = to_Yxy(to_xyz(Rgb{0.0f, 1.0f, 0.0f}));
  EXPECT_NEAR(green.x, 0.30, 1e-3);
  EXPECT_NEAR(green.y, 0.60, 1e-3);
  const Yxy blue = to_Yxy(to_xyz(Rgb{0.0f, 0.0f, 1.0f}));
  EXPECT_NEAR(blue.x, 0.15, 1e-3);
  EXPECT_NEAR(blue.y, 0.06, 1e-3);
  // The luminance row: Y of R, G, B = 0.2126, 0.7152, 0.0722.
  EXPECT_NEAR(red.Y, 0.2126, 1e-3);
  EXPECT_NEAR(green.Y, 0.7152, 1e-3);
  EXPECT_NEAR(blue.Y, 0.0722, 1e-3);
}

TEST(Yxy, RoundTripsThroughXyz) {
  for (const Xyz c : {Xyz{0.2, 0.3, 0.4}, Xyz{950.0, 1000.0, 1089.0}, Xyz{1e-6, 2e-6, 5e-7}}) {
    const Xyz back = to_xyz(to_Yxy(c));
    EXPECT_NEAR(back.X, c.X, 1e-12 * (1.0 + c.X));
    EXPECT_NEAR(back.Y, c.Y, 1e-12 * (1.0 + c.Y));
    EXPECT_NEAR(back.Z, c.Z, 1e-12 * (1.0 + c.Z));
  }
}

// Out-of-gamut colours are desaturated toward grey at their own luminance (gamut.h).
TEST(Gamut, AnInGamutColourIsUntouchedAndAnOutOfGamutOneKeepsItsLuminance) {
  const Rgb inside{0.2f, 0.5f, 0.9f};
  EXPECT_EQ(desaturate_into_gamut(inside), inside);
  const Rgb outside{-0.3f, 0.8f, 1.2f};
  const Rgb fixed = desaturate_into_gamut(outside);
  EXPECT_GE(fixed.r, 0.0f);
  EXPECT_NEAR(fixed.r, 0.0f, 1e-6f);  // the least channel lands on the gamut boundary
  EXPECT_NEAR(luminance(fixed), luminance(outside), 1e-6f);
}

}  // namespace
}  // namespace skyrender
