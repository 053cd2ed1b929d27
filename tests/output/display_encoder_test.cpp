// core/output/display_encoder: the table path against every pixel through OCIO (the exact path),
// on a frame that spans the display range (dark valley to sun-lit sky, saturated colours), with
// pixels outside the table's domain (negative, huge, NaN) that must take the exact path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/output/display_encoder.h"

namespace skyrender {
namespace {

FrameImage wide_range_frame() {
  FrameImage image(640, 360);
  std::uint64_t state = 12345;
  const auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<float>(state >> 40) / 16777216.0f;
  };
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      // Luminance from 1e-3 to 1e6 cd m^-2 along x (log), colour random: the demo's exposure maps
      // 4915 cd m^-2 to display-linear 1.
      const float l = std::pow(10.0f, -3.0f + 9.0f * x / (image.width - 1));
      image.at(x, y) = Rgb(l * next(), l * next(), l * next());
    }
  image.at(0, 0) = Rgb(-5.0f, 10.0f, 10.0f);
  image.at(1, 0) = Rgb(std::numeric_limits<float>::quiet_NaN(), 1.0f, 1.0f);
  image.at(2, 0) = Rgb(1e30f, 1e3f, 1.0f);
  image.at(3, 0) = Rgb(std::numeric_limits<float>::infinity(), 0.0f, 0.0f);
  return image;
}

class DisplayTable : public testing::TestWithParam<std::string> {};

TEST_P(DisplayTable, IsUsedAndWithinItsCheckedErrorOfOcio) {
  const DisplayEncoder encoder("", "sRGB", GetParam());
  EXPECT_TRUE(encoder.uses_table()) << "check error " << encoder.table_check_max_code_error();
  EXPECT_LE(encoder.table_check_max_code_error(), DisplayEncoder::kMaxTableCodeError);
  const FrameImage image = wide_range_frame();
  const double scale = DisplayEncoder::exposure_scale_for_ev100(12.0);
  std::vector<std::uint8_t> table, exact;
  encoder.encode(image, scale, table);
  encoder.encode_exact(image, scale, exact);
  ASSERT_EQ(table.size(), exact.size());
  int worst = 0;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const int d = std::abs(int(table[i]) - int(exact[i]));
    worst = std::max(worst, d);
    differ += d != 0;
  }
  std::printf("%s: exact cells %.4f, table check %.0f, worst %d, %zu of %zu codes differ\n", GetParam().c_str(), encoder.table_exact_cell_fraction(), encoder.table_check_max_code_error(), worst, differ, table.size());
  EXPECT_LE(worst, DisplayEncoder::kMaxTableCodeError);
  EXPECT_LT(static_cast<double>(differ) / table.size(), 0.05) << differ << " of " << table.size() << " codes differ";
  // Outside the table's domain: the exact answer, bit for bit.
  for (int i = 0; i < 12; ++i) EXPECT_EQ(table[i], exact[i]) << "code " << i;
}

INSTANTIATE_TEST_SUITE_P(EmbeddedViews, DisplayTable, testing::Values("Tone-mapped", "Standard", "Raw"));

TEST(DisplayTable, BytesDoNotDependOnTheRowSplit) {
  // Rows are encoded independently: a frame and its lower half give the same rows.
  const DisplayEncoder encoder("", "sRGB", "Tone-mapped");
  const FrameImage image = wide_range_frame();
  FrameImage half(image.width, image.height / 2);
  for (int y = 0; y < half.height; ++y)
    for (int x = 0; x < half.width; ++x) half.at(x, y) = image.at(x, y + image.height / 2);
  std::vector<std::uint8_t> a, b;
  encoder.encode(image, 0.001, a);
  encoder.encode(half, 0.001, b);
  ASSERT_EQ(b.size() * 2, a.size());
  EXPECT_TRUE(std::equal(b.begin(), b.end(), a.begin() + static_cast<std::ptrdiff_t>(b.size())));
}

// The eight-lane look-up (AVX2 builds) against the same table read one pixel at a time: the same
// bytes, on the wide-range frame (pixels outside the domain and in exact cells among the lanes),
// plus rows of grey and of two equal channels (the tetrahedron's ties) and a width that leaves a
// tail of fewer than eight pixels.
TEST(DisplayTable, EightLanesGiveTheBytesOfOnePixelAtATime) {
  for (const char* view : {"Tone-mapped", "Standard"}) {
    SCOPED_TRACE(view);
    const DisplayEncoder encoder("", "sRGB", view);
    ASSERT_TRUE(encoder.uses_table());
    const FrameImage wide = wide_range_frame();
    FrameImage image(wide.width - 3, wide.height + 2);
    for (int y = 0; y < wide.height; ++y)
      for (int x = 0; x < image.width; ++x) image.at(x, y) = wide.at(x, y);
    for (int x = 0; x < image.width; ++x) {
      const float l = std::pow(10.0f, -3.0f + 9.0f * x / (image.width - 1));
      image.at(x, wide.height) = Rgb(l, l, l);
      image.at(x, wide.height + 1) = Rgb(l, 0.5f * l, l);
    }
    std::vector<std::uint8_t> lanes, one;
    encoder.encode(image, 0.001, lanes);
    encoder.encode_one_at_a_time(image, 0.001, one);
    ASSERT_EQ(lanes.size(), one.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < lanes.size(); ++i) differ += lanes[i] != one[i];
    EXPECT_EQ(differ, 0u) << "of " << lanes.size() << " codes";
  }
}

}  // namespace
}  // namespace skyrender
