// The error metrics on synthetic images: zero for identical frames, a known luminance change, the
// sky/terrain split, percentiles, false colour. (CIEDE2000 itself is core/compare's, tested against
// Sharma, Wu & Dalal's pairs in tests/pipeline.)
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/bench_suite/error_metrics.h"
#include "core/compare/false_colour.h"
#include "core/compare/ciede2000.h"

namespace skyrender {
namespace {

TEST(ErrorMetrics, RelativeLuminanceError) {
  EXPECT_NEAR(relative_luminance_error(Rgb(1.1f), Rgb(1.0f)), 0.1, 1e-6);
  EXPECT_NEAR(relative_luminance_error(Rgb(0.0f), Rgb(250.0f)), 1.0, 1e-12);  // a black sky
  EXPECT_TRUE(std::isnan(relative_luminance_error(Rgb(1.0f), Rgb(0.0f))));
  EXPECT_TRUE(std::isnan(relative_luminance_error(Rgb(NAN), Rgb(1.0f))));
}

TEST(ErrorMetrics, PercentilesAreNearestRank) {
  std::vector<double> v(100);
  std::iota(v.begin(), v.end(), 1.0);  // 1 .. 100
  EXPECT_EQ(percentile_nearest_rank(v, 50.0), 50.0);
  EXPECT_EQ(percentile_nearest_rank(v, 95.0), 95.0);
  std::vector<double> three = {3.0, NAN, 1.0, 2.0};
  EXPECT_EQ(percentile_nearest_rank(three, 50.0), 2.0);
  std::vector<double> none;
  EXPECT_TRUE(std::isnan(percentile_nearest_rank(none, 50.0)));
}

struct Synthetic {
  FrameImage truth{8, 4}, test{8, 4};
  std::vector<std::uint8_t> truth8, test8;
  std::vector<HitKind> kinds;
  Synthetic() : truth8(8 * 4 * 3, 100), test8(8 * 4 * 3, 100), kinds(8 * 4, HitKind::kSky) {
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 8; ++x) truth.at(x, y) = Rgb(100.0f + 10.0f * x, 200.0f, 50.0f + y);
    test = truth;
    // Bottom half: objects (terrain and the ground sphere).
    for (int i = 16; i < 32; ++i) kinds[i] = i % 2 ? HitKind::kTerrain : HitKind::kGround;
  }
};

TEST(ErrorMetrics, IdenticalFramesHaveZeroError) {
  Synthetic s;
  const FrameErrors e = compare_frames(s.test, s.test8, s.truth, s.truth8, s.kinds);
  for (const ErrorStats* st : {&e.all, &e.sky, &e.terrain}) {
    EXPECT_EQ(st->lum_rel_err_median, 0.0);
    EXPECT_EQ(st->lum_rel_err_p95, 0.0);
    EXPECT_EQ(st->de2000_mean, 0.0);
    EXPECT_EQ(st->de2000_p95, 0.0);
  }
  EXPECT_EQ(e.all.pixels, 32u);
  EXPECT_EQ(e.sky.pixels, 16u);
  EXPECT_EQ(e.terrain.pixels, 16u);
}

TEST(ErrorMetrics, KnownLuminanceChangeGivesItsRelativeError) {
  Synthetic s;
  for (Rgb& c : s.test.pixels) c *= 1.25f;  // +25 % luminance everywhere
  const FrameErrors e = compare_frames(s.test, s.test8, s.truth, s.truth8, s.kinds);
  EXPECT_NEAR(e.all.lum_rel_err_median, 0.25, 1e-6);
  EXPECT_NEAR(e.all.lum_rel_err_p95, 0.25, 1e-6);
  EXPECT_EQ(e.all.de2000_mean, 0.0);  // same display bytes: no colour difference
}

TEST(ErrorMetrics, SkyAndTerrainMasksSplitTheErrors) {
  Synthetic s;
  // Terrain pixels 50 % too dark and a different display colour; the sky exact.
  for (int i = 16; i < 32; ++i) {
    s.test.pixels[i] *= 0.5f;
    s.test8[3 * i] = 160;
  }
  const FrameErrors e = compare_frames(s.test, s.test8, s.truth, s.truth8, s.kinds);
  EXPECT_EQ(e.sky.lum_rel_err_p95, 0.0);
  EXPECT_EQ(e.sky.de2000_mean, 0.0);
  EXPECT_NEAR(e.terrain.lum_rel_err_median, 0.5, 1e-6);
  const double de = ciede2000(srgb8_to_lab(100, 100, 100), srgb8_to_lab(160, 100, 100));
  EXPECT_GT(de, 1.0);
  EXPECT_NEAR(e.terrain.de2000_mean, de, 1e-4);
  EXPECT_NEAR(e.all.de2000_mean, de / 2.0, 1e-4);  // half of the pixels
  EXPECT_NEAR(e.all.lum_rel_err_p95, 0.5, 1e-6);
  EXPECT_EQ(e.all.lum_rel_err_median, 0.0);  // nearest rank: the 16th of 32 sorted values is a sky 0
  EXPECT_EQ(e.lum_rel_err[3], 0.0f);
  EXPECT_NEAR(e.lum_rel_err[20], 0.5f, 1e-6f);
}

TEST(ErrorMetrics, SizeMismatchIsRejected) {
  Synthetic s;
  std::vector<HitKind> short_kinds(10, HitKind::kSky);
  EXPECT_THROW(compare_frames(s.test, s.test8, s.truth, s.truth8, short_kinds), std::invalid_argument);
}

TEST(FalseColour, ScaleEndsNaNAndOrder) {
  const std::vector<std::uint8_t> c = false_colour({0.0f, 1e-3f, 1.0f, 10.0f, NAN, 1e9f}, {1e-3, 10.0, true});
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(c[0 + k], c[3 + k]);   // at and below lo: the start of the map
    EXPECT_EQ(c[9 + k], c[15 + k]);  // at and above hi: the end
    EXPECT_EQ(c[12 + k], 128);       // NaN: grey
  }
  EXPECT_NE(c[0] + 256 * c[1] + 65536 * c[2], c[9] + 256 * c[10] + 65536 * c[11]);
  // Turbo: dark at the start, red at the end.
  EXPECT_LT(c[0] + c[1] + c[2], 120);
  EXPECT_GT(c[9], 3 * c[11]);
  // 1.0 is 3/4 of the log scale 1e-3 .. 10: orange-red, red above green above blue.
  EXPECT_GT(c[6], c[8]);
}

}  // namespace
}  // namespace skyrender
