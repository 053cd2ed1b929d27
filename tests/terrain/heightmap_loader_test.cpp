// load_heightmap: files written by the test itself into a temporary folder.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include "core/common/error.h"
#include "core/terrain/heightfield.h"

namespace skyrender {
namespace {

namespace fs = std::filesystem;

class HeightmapLoader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("skyrender-heightmap-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  template <typename T>
  std::string write(const std::string& name, int w, int h, int channels, OIIO::TypeDesc type, const std::vector<T>& pixels) {
    const std::string path = (dir_ / name).string();
    auto out = OIIO::ImageOutput::create(path);
    EXPECT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(w, h, channels, type);
    EXPECT_TRUE(out->open(path, spec)) << out->geterror();
    EXPECT_TRUE(out->write_image(type, pixels.data())) << out->geterror();
    out->close();
    return path;
  }

  // Expects load_heightmap to throw InputError whose message names `named`.
  static void expect_input_error(const HeightmapSettings& s, const std::string& named) {
    try {
      load_heightmap(s);
      ADD_FAILURE() << "no InputError for " << named;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
    }
  }

  fs::path dir_;
};

TEST_F(HeightmapLoader, Reads16BitPngScaledAndOffsetNorthUp) {
  const int w = 5, h = 3;
  std::vector<std::uint16_t> texels(w * h);
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col) texels[row * w + col] = std::uint16_t(1000 * row + 10 * col + 7);
  HeightmapSettings s;
  s.file = write("dem.png", w, h, 1, OIIO::TypeDesc::UINT16, texels);
  s.metres_per_texel = 25.0;
  s.height_scale_m = 6553.5;  // 0..65535 -> 0..6553.5 m: a stored value v is v / 10 metres
  s.height_offset_m = -20.0;
  const Heightfield hf = load_heightmap(s);
  ASSERT_EQ(hf.width, w);
  ASSERT_EQ(hf.height, h);
  EXPECT_DOUBLE_EQ(hf.spacing_m, 25.0);
  EXPECT_TRUE(hf.albedo.empty());
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const int row = h - 1 - j;  // grid row 0 is the south edge: the image's bottom row
      const double expected = texels[row * w + i] / 10.0 - 20.0;
      EXPECT_NEAR(hf.height_m[j * w + i], expected, 1e-3) << i << "," << j;
    }
}

TEST_F(HeightmapLoader, ReadsFloatExrAsMetresTimesScale) {
  const int w = 4, h = 4;
  std::vector<float> texels(w * h);
  for (int k = 0; k < w * h; ++k) texels[k] = 100.0f + 3.25f * k;
  HeightmapSettings s;
  s.file = write("dem.exr", w, h, 1, OIIO::TypeDesc::FLOAT, texels);
  s.height_scale_m = 2.0;
  s.height_offset_m = 5.0;
  const Heightfield hf = load_heightmap(s);
  // The north-west texel (image row 0, column 0) is grid sample (0, h-1).
  EXPECT_FLOAT_EQ(hf.height_m[(h - 1) * w + 0], 2.0f * texels[0] + 5.0f);
  EXPECT_FLOAT_EQ(hf.height_m[0 * w + 3], 2.0f * texels[(h - 1) * w + 3] + 5.0f);
}

TEST_F(HeightmapLoader, ResamplesAnSrgbAlbedoToTheGrid) {
  std::vector<float> dem(9 * 9, 0.0f);
  HeightmapSettings s;
  s.file = write("dem.exr", 9, 9, 1, OIIO::TypeDesc::FLOAT, dem);
  // A 2x2 8-bit texture: north-west texel mid grey (sRGB 188 -> linear ~0.5), others black.
  std::vector<std::uint8_t> rgb(2 * 2 * 3, 0);
  rgb[0] = rgb[1] = rgb[2] = 188;
  s.albedo_file = write("albedo.png", 2, 2, 3, OIIO::TypeDesc::UINT8, rgb);
  const Heightfield hf = load_heightmap(s);
  ASSERT_EQ(hf.albedo.size(), dem.size());
  const float grey = float(std::pow((188.0 / 255.0 + 0.055) / 1.055, 2.4));
  EXPECT_NEAR(hf.albedo[8 * 9 + 0].g, grey, 1e-5f);  // north-west sample
  EXPECT_EQ(hf.albedo[0 * 9 + 8], Rgb(0.0f));        // south-east sample
  EXPECT_NEAR(hf.albedo[4 * 9 + 4].r, grey / 4, 1e-5f);  // centre: a quarter of each texel
}

TEST_F(HeightmapLoader, MissingFileIsAnInputErrorNamingIt) {
  HeightmapSettings s;
  s.file = (dir_ / "no-such-dem.png").string();
  expect_input_error(s, s.file);
}

TEST_F(HeightmapLoader, UnreadableFileIsAnInputErrorNamingIt) {
  HeightmapSettings s;
  s.file = (dir_ / "not-an-image.png").string();
  std::ofstream(s.file) << "this is not a PNG";
  expect_input_error(s, s.file);
}

TEST_F(HeightmapLoader, NanHeightIsAnInputErrorNamingTheFile) {
  std::vector<float> texels(4 * 4, 10.0f);
  texels[5] = std::nanf("");
  HeightmapSettings s;
  s.file = write("nan.exr", 4, 4, 1, OIIO::TypeDesc::FLOAT, texels);
  expect_input_error(s, s.file);
}

TEST_F(HeightmapLoader, WrongChannelCountIsAnInputError) {
  std::vector<float> texels(4 * 4 * 3, 1.0f);
  HeightmapSettings s;
  s.file = write("rgb.exr", 4, 4, 3, OIIO::TypeDesc::FLOAT, texels);
  expect_input_error(s, s.file);
}

TEST_F(HeightmapLoader, EightBitHeightmapIsAnInputError) {
  std::vector<std::uint8_t> texels(4 * 4, 100);
  HeightmapSettings s;
  s.file = write("dem8.png", 4, 4, 1, OIIO::TypeDesc::UINT8, texels);
  expect_input_error(s, s.file);
}

TEST_F(HeightmapLoader, TooSmallHeightmapIsAnInputError) {
  std::vector<float> texels(5, 1.0f);
  HeightmapSettings s;
  s.file = write("strip.exr", 5, 1, 1, OIIO::TypeDesc::FLOAT, texels);
  expect_input_error(s, s.file);
}

TEST_F(HeightmapLoader, BadSpacingIsAnInputErrorNamingTheFile) {
  std::vector<float> texels(4 * 4, 1.0f);
  HeightmapSettings s;
  s.file = write("dem.exr", 4, 4, 1, OIIO::TypeDesc::FLOAT, texels);
  s.metres_per_texel = 0.0;
  expect_input_error(s, s.file);
}

TEST_F(HeightmapLoader, BadAlbedoIsAnInputErrorNamingTheAlbedoFile) {
  std::vector<float> texels(4 * 4, 1.0f);
  HeightmapSettings s;
  s.file = write("dem.exr", 4, 4, 1, OIIO::TypeDesc::FLOAT, texels);
  s.albedo_file = (dir_ / "missing-albedo.png").string();
  expect_input_error(s, s.albedo_file);
  std::vector<float> two(4 * 4 * 2, 0.5f);
  s.albedo_file = write("la.exr", 4, 4, 2, OIIO::TypeDesc::FLOAT, two);
  expect_input_error(s, s.albedo_file);
}

}  // namespace
}  // namespace skyrender
