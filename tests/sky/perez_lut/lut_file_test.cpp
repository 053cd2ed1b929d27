// The LUT file round-trips bit-exactly and refuses truncated, corrupt and mismatched files with an
// InputError naming the file and the cause.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/sky/perez_lut/lut_file.h"
#include "core/sky/perez_lut/thesis_model.h"
#include "tests/sky/perez_lut/test_lut.h"

namespace skyrender {
namespace {

std::string refusal(std::string_view bytes) {
  try {
    parse_lut(bytes, "bad.lut");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LutFile, RoundTripsBitExactly) {
  const ThesisLut& lut = test::small_synthetic_lut();
  const std::string bytes = serialize_lut(lut);
  const ThesisLut back = parse_lut(bytes, "mem.lut");
  EXPECT_EQ(back, lut);  // every double compared with ==
  EXPECT_EQ(serialize_lut(back), bytes);

  const auto path = std::filesystem::temp_directory_path() / ("thesis_roundtrip_" + std::to_string(::getpid()) + ".lut");
  write_lut(path, lut);
  EXPECT_EQ(read_file(path), bytes);
  EXPECT_EQ(read_lut(path), lut);
  std::filesystem::remove(path);
}

TEST(LutFile, SizeIsWhatTheFormatSays) {
  const ThesisLut& lut = test::small_synthetic_lut();
  const std::size_t header = 8 + 4 * 7 + 8 * 2 + 4 + lut.solver_name.size() + 4 + lut.solver_version.size();
  const std::size_t axes = 8 * (5 + 4 + 5);
  EXPECT_EQ(serialize_lut(lut).size(), header + axes + lut.cells.size() * 192 + 8);
}

TEST(LutFile, RefusesEveryTruncation) {
  const std::string bytes = serialize_lut(test::small_synthetic_lut());
  for (std::size_t n : {std::size_t{0}, std::size_t{5}, std::size_t{8}, std::size_t{20}, std::size_t{60},
                        bytes.size() / 2, bytes.size() - 9, bytes.size() - 1}) {
    const std::string why = refusal(std::string_view(bytes).substr(0, n));
    EXPECT_NE(why.find("bad.lut"), std::string::npos) << n;
    EXPECT_TRUE(why.find("truncated") != std::string::npos || why.find("magic") != std::string::npos) << n << ": " << why;
  }
  EXPECT_NE(refusal(bytes + "x").find("unexpected bytes"), std::string::npos);
}

TEST(LutFile, RefusesCorruption) {
  const std::string bytes = serialize_lut(test::small_synthetic_lut());
  // A flipped bit anywhere after the header counts is caught by the checksum (or by a check of
  // the header it lands in).
  for (std::size_t at : {std::size_t{50}, bytes.size() / 3, bytes.size() / 2, bytes.size() - 20, bytes.size() - 3}) {
    std::string bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    const std::string why = refusal(bad);
    EXPECT_NE(why.find("bad.lut"), std::string::npos) << at;
    EXPECT_FALSE(why.empty()) << at;
  }
  std::string body = bytes;
  body[bytes.size() / 2] ^= 1;
  EXPECT_NE(refusal(body).find("checksum mismatch"), std::string::npos);
  std::string magic = bytes;
  magic[0] = 'X';
  EXPECT_NE(refusal(magic).find("wrong magic"), std::string::npos);
  std::string version = bytes;
  version[8] = 2;
  EXPECT_NE(refusal(version).find("format version 2"), std::string::npos);
}

TEST(LutFile, RefusesValuesOutsideTheFitBoundsEvenWithAValidChecksum) {
  ThesisLut lut = test::small_synthetic_lut();
  lut.cells[3].perez[0].B = 1.0;  // exp(B / cos theta) would diverge at the horizon
  EXPECT_NE(refusal(serialize_lut(lut)).find("outside the fit's bounds"), std::string::npos);
}

TEST(LutFile, MissingFileIsAnInputErrorNamingIt) {
  try {
    read_lut("/nonexistent/dir/x.lut");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.lut"), std::string::npos);
  }
}

TEST(LutFile, AMismatchedAtmosphereIsRefused) {
  AtmosphereParameters other;
  other.ground_albedo = 0.3;
  EXPECT_THROW(ThesisModel(test::small_synthetic_lut(), other, AltitudeInterpolation::kLogLuminance, "x.lut"), InputError);
  AtmosphereParameters other_turbidity;  // turbidity is an axis of the LUT, not part of its atmosphere
  other_turbidity.turbidity = 7.0;
  EXPECT_NO_THROW(
      ThesisModel(test::small_synthetic_lut(), other_turbidity, AltitudeInterpolation::kLogLuminance, "x.lut"));
}

}  // namespace
}  // namespace skyrender
