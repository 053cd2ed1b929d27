// The measured-sky reader (core/measured/measured_sky.h): the project's four real scans
// (data/measured-sky/) read with their counts, flags, luminance, chromaticity and geometry checked
// against the files' own columns, and every malformed file refused with its one-line message.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/common/error.h"
#include "core/measured/measured_sky.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

const std::string kDataDir = std::string(SKYRENDER_SOURCE_DIR) + "/data/measured-sky/";

struct Scan {
  std::string name;
  double sun_zenith_deg;            // the header comment's value
  std::size_t within_10_deg_of_sun;  // samples (unflagged) whose sun_distance_deg column is < 10
};
const Scan kScans[] = {
    {"kider_2013-05-27_0930.csv", 48.9379, 1},
    {"kider_2013-05-27_1030.csv", 38.2352, 2},
    {"kider_2013-05-27_1145.csv", 26.6542, 1},
    {"kider_2013-05-27_1245.csv", 21.3844, 2},
};
void PrintTo(const Scan& s, std::ostream* os) { *os << s.name; }

// The file's rows by line number, as name -> text, read independently of the reader (plain
// comma splitting of the non-comment lines; the first is the header).
std::map<int, std::map<std::string, std::string>> rows_by_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::map<int, std::map<std::string, std::string>> rows;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    if (line.back() == ',') fields.push_back("");
    if (header.empty()) {
      header = fields;
      continue;
    }
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) rows[n][header[i]] = fields[i];
  }
  return rows;
}

class RealScan : public testing::TestWithParam<Scan> {};

TEST_P(RealScan, ReadsEightyOneDirectionsWithSampleZeroFlagged) {
  const Scan& scan = GetParam();
  const MeasuredSky sky = read_measured_sky(kDataDir + scan.name);
  EXPECT_EQ(sky.file, kDataDir + scan.name);
  EXPECT_DOUBLE_EQ(sky.sun_zenith_deg, scan.sun_zenith_deg);
  EXPECT_EQ(sky.samples.size() + sky.flagged.size(), 81u);
  ASSERT_EQ(sky.flagged.size(), 1u);
  EXPECT_EQ(sky.flagged[0].line, 6) << "sample 0: the first row after 4 comment lines and the header";
  EXPECT_EQ(sky.flagged[0].flag, "bad");
  EXPECT_EQ(sky.samples.front().line, 7);
  EXPECT_EQ(sky.samples.back().line, 86);
  EXPECT_TRUE(sky.has_chromaticity);
  EXPECT_TRUE(sky.has_spectrum);
  // The zenith and four rings (view zenith 0, 18.08, 36.63, 56.25, 77.88 deg).
  std::vector<double> rings;
  for (const MeasuredSample& s : sky.samples)
    if (std::find(rings.begin(), rings.end(), s.view_zenith_deg) == rings.end()) rings.push_back(s.view_zenith_deg);
  EXPECT_EQ(rings.size(), 5u);
  for (const MeasuredSample& s : sky.samples) {
    ASSERT_TRUE(s.xy.has_value());
    ASSERT_TRUE(s.radiance.has_value());
  }
}

TEST_P(RealScan, LuminanceAndChromaticityAgreeWithTheFortyEightSampleSpectrum) {
  // The files' Y, x, y were computed at 1 nm (683 * sum L ybar dl, 360..830 nm); the reader's
  // spectrum is the 48 10-nm means. The 10 nm sum 683 * sum_i L_i ybar_i * 10 is 0.11 to 0.37 %
  // above the files' Y on these scans, always above (the 10 nm means against the 1 nm products):
  // the test holds it to 0 .. +0.5 %, and x, y to 0.001 (the worst is 0.00054).
  const MeasuredSky sky = read_measured_sky(kDataDir + GetParam().name);
  double worst_rel = 0.0, worst_xy = 0.0;
  for (const MeasuredSample& s : sky.samples) {
    const Xyz c = spectrum_to_xyz(*s.radiance);
    const double rel = c.Y / s.Y_cd_m2 - 1.0;
    EXPECT_GT(rel, 0.0) << "line " << s.line;
    EXPECT_LT(rel, 0.005) << "line " << s.line;
    worst_rel = std::max(worst_rel, std::abs(rel));
    const double sum = c.X + c.Y + c.Z;
    EXPECT_NEAR(c.X / sum, s.xy->x, 1e-3) << "line " << s.line;
    EXPECT_NEAR(c.Y / sum, s.xy->y, 1e-3) << "line " << s.line;
    worst_xy = std::max({worst_xy, std::abs(c.X / sum - s.xy->x), std::abs(c.Y / sum - s.xy->y)});
  }
  RecordProperty("worst_Y_relative_difference", std::to_string(worst_rel));
  RecordProperty("worst_xy_difference", std::to_string(worst_xy));
}

TEST_P(RealScan, SunDistanceFromTheGeometryEqualsTheFilesColumn) {
  // The file's sun_distance_deg has 3 decimals and its angles 4: 0.002 deg covers the rounding.
  const std::string path = kDataDir + GetParam().name;
  const MeasuredSky sky = read_measured_sky(path);
  const auto rows = rows_by_line(path);
  for (const MeasuredSample& s : sky.samples) {
    const auto& row = rows.at(s.line);
    EXPECT_DOUBLE_EQ(s.view_zenith_deg, std::stod(row.at("view_zenith_deg")));
    EXPECT_DOUBLE_EQ(s.view_azimuth_deg, std::stod(row.at("view_azimuth_deg")));
    EXPECT_DOUBLE_EQ(s.Y_cd_m2, std::stod(row.at("Y")));
    EXPECT_DOUBLE_EQ(s.radiance->v[19], std::stod(row.at("L550")));
    EXPECT_NEAR(s.sun_distance_deg, std::stod(row.at("sun_distance_deg")), 2e-3) << "line " << s.line;
  }
}

TEST_P(RealScan, LeavesOutTheDirectionsNearTheSun) {
  const MeasuredSky sky = read_measured_sky(kDataDir + GetParam().name);
  const MeasuredSky kept = without_sun_neighbourhood(sky, 10.0);
  EXPECT_EQ(kept.samples.size(), sky.samples.size() - GetParam().within_10_deg_of_sun);
  for (const MeasuredSample& s : kept.samples) EXPECT_GE(s.sun_distance_deg, 10.0);
  EXPECT_EQ(kept.flagged.size(), sky.flagged.size());
  EXPECT_EQ(kept.sun_zenith_deg, sky.sun_zenith_deg);
  EXPECT_EQ(without_sun_neighbourhood(sky, 0.0).samples.size(), sky.samples.size());
}

INSTANTIATE_TEST_SUITE_P(Kider2014, RealScan, testing::ValuesIn(kScans), [](const testing::TestParamInfo<Scan>& info) {
  std::string n = info.param.name.substr(info.param.name.size() - 8, 4);  // "0930"
  return "at_" + n;
});

TEST(SunDistance, IsTheAngleBetweenViewAndSun) {
  EXPECT_NEAR(sun_distance_deg(40.0, 0.0, 40.0), 0.0, 1e-6);
  EXPECT_NEAR(sun_distance_deg(0.0, 123.0, 35.0), 35.0, 1e-9);          // the zenith, any azimuth
  EXPECT_NEAR(sun_distance_deg(30.0, 180.0, 50.0), 80.0, 1e-9);         // through the zenith
  EXPECT_NEAR(sun_distance_deg(30.0, 0.0, 50.0), 20.0, 1e-9);           // the sun's vertical
  EXPECT_NEAR(sun_distance_deg(90.0, 90.0, 90.0), 90.0, 1e-9);          // horizon, quarter turn
  EXPECT_NEAR(sun_distance_deg(60.0, -90.0, 30.0), sun_distance_deg(60.0, 90.0, 30.0), 1e-12);
  EXPECT_NEAR(sun_distance_deg(60.0, 400.0, 30.0), sun_distance_deg(60.0, 40.0, 30.0), 1e-9);
}

// --- What the reader accepts beyond the scans' own layout ---------------------------------------

TEST(MeasuredSkyFile, TakesColumnsInAnyOrderSpacesCrlfAndAByteOrderMark) {
  const MeasuredSky sky = parse_measured_sky(
      "\xEF\xBB\xBF# site: somewhere\r\n#sun_zenith_deg=30.5, clear\r\n"
      "Y , note, view_azimuth_deg,view_zenith_deg ,flags\r\n"
      " 1200 ,a,90, 45,\r\n\r\n800,b,180,0,\r\n900,c,0,10,cloud\r\n",
      "m.csv");
  EXPECT_DOUBLE_EQ(sky.sun_zenith_deg, 30.5);
  ASSERT_EQ(sky.samples.size(), 2u);
  EXPECT_EQ(sky.samples[0].line, 4);
  EXPECT_DOUBLE_EQ(sky.samples[0].Y_cd_m2, 1200.0);
  EXPECT_DOUBLE_EQ(sky.samples[0].view_zenith_deg, 45.0);
  EXPECT_DOUBLE_EQ(sky.samples[0].view_azimuth_deg, 90.0);
  EXPECT_EQ(sky.samples[1].line, 6);
  EXPECT_NEAR(sky.samples[1].sun_distance_deg, 30.5, 1e-9);
  ASSERT_EQ(sky.flagged.size(), 1u);
  EXPECT_EQ(sky.flagged[0].line, 7);
  EXPECT_EQ(sky.flagged[0].flag, "cloud");
  EXPECT_FALSE(sky.has_chromaticity);
  EXPECT_FALSE(sky.has_spectrum);
  EXPECT_FALSE(sky.samples[0].xy.has_value());
  EXPECT_FALSE(sky.samples[0].radiance.has_value());
}

TEST(MeasuredSkyFile, AFlaggedRowIsNotReadBeyondItsFieldCount) {
  const MeasuredSky sky = parse_measured_sky("# sun_zenith_deg=20\nview_zenith_deg,view_azimuth_deg,Y,flags\n95,nan,-1,bad\n10,0,50,\n", "m.csv");
  ASSERT_EQ(sky.samples.size(), 1u);
  EXPECT_EQ(sky.flagged.size(), 1u);
}

TEST(MeasuredSkyFile, ReadsASkySampleFileOfTheSkyCommand) {
  // `skyrender sky` writes the same columns (docs/spec/reference-atmosphere.md): a model's sky
  // above the horizon reads as a measured one.
  std::string text = "# altitude_m=250 sun_zenith_deg=40 turbidity=3 model=reference\nview_zenith_deg,view_azimuth_deg,X,Y,Z";
  for (std::size_t i = 0; i < kSpectrumSamples; ++i) text += ",L" + std::to_string(360 + 10 * i);
  text += "\n20,0,1,2,3";
  for (std::size_t i = 0; i < kSpectrumSamples; ++i) text += "," + std::to_string(0.001 * static_cast<double>(i));
  text += "\n";
  const MeasuredSky sky = parse_measured_sky(text, "sky.csv");
  ASSERT_EQ(sky.samples.size(), 1u);
  EXPECT_DOUBLE_EQ(sky.sun_zenith_deg, 40.0);
  EXPECT_DOUBLE_EQ(sky.samples[0].Y_cd_m2, 2.0);
  ASSERT_TRUE(sky.samples[0].radiance.has_value());
  EXPECT_DOUBLE_EQ(sky.samples[0].radiance->v[47], 0.047);
  EXPECT_NEAR(sky.samples[0].sun_distance_deg, 20.0, 1e-9);
}

// --- Errors: each one line naming the file, the line, the column and the key -------------------

std::string error_of(const std::string& text) {
  try {
    parse_measured_sky(text, "m.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kHead = "# sun_zenith_deg=30\nview_zenith_deg,view_azimuth_deg,Y\n";

TEST(MeasuredSkyErrors, EmptyOrWithoutAHeader) {
  EXPECT_EQ(error_of(""), "m.csv: empty file (expected comments with sun_zenith_deg=NUMBER, then the header view_zenith_deg,view_azimuth_deg,Y,...)");
  EXPECT_EQ(error_of("\n  \n"), error_of(""));
  EXPECT_EQ(error_of("# sun_zenith_deg=30\n# nothing else\n"), "m.csv: no header line (only comments; expected view_zenith_deg,view_azimuth_deg,Y at least)");
}

TEST(MeasuredSkyErrors, SunZenith) {
  EXPECT_EQ(error_of("view_zenith_deg,view_azimuth_deg,Y\n0,0,100\n"),
            "m.csv: no 'sun_zenith_deg=NUMBER' in the header comments (the sun's zenith angle at the observer, degrees)");
  EXPECT_EQ(error_of("# true_sun_zenith_deg=30\nview_zenith_deg,view_azimuth_deg,Y\n0,0,100\n"),
            error_of("view_zenith_deg,view_azimuth_deg,Y\n0,0,100\n"))
      << "the key starts a word";
  EXPECT_EQ(error_of("# sun_zenith_deg=abc\n"), "m.csv:1:18: sun_zenith_deg: expected a finite number 0..120, found 'abc'");
  EXPECT_EQ(error_of("# sun_zenith_deg=nan\n"), "m.csv:1:18: sun_zenith_deg: expected a finite number 0..120, found 'nan'");
  EXPECT_EQ(error_of("# sun_zenith_deg=\n"), "m.csv:1:18: sun_zenith_deg: expected a finite number 0..120, found nothing");
  EXPECT_EQ(error_of("# sun_zenith_deg=130 (twilight)\n"), "m.csv:1:18: sun_zenith_deg: expected a finite number 0..120, found '130'");
  EXPECT_EQ(error_of("# sun_zenith_deg=30\n# sun_zenith_deg=31\n"), "m.csv:2:18: sun_zenith_deg: given twice (also on line 1)");
}

TEST(MeasuredSkyErrors, Columns) {
  EXPECT_EQ(error_of("# sun_zenith_deg=30\nview_zenith_deg,view_azimuth_deg,X\n"),
            "m.csv:2: the header has no column 'Y' (expected view_zenith_deg,view_azimuth_deg,Y at least)");
  EXPECT_EQ(error_of("# sun_zenith_deg=30\nview_zenith_deg,view_azimut_deg,Y\n"),
            "m.csv:2: the header has no column 'view_azimuth_deg' (expected view_zenith_deg,view_azimuth_deg,Y at least; did you mean "
            "'view_azimut_deg'?)");
  EXPECT_EQ(error_of("# sun_zenith_deg=30\nY\n"),
            "m.csv:2: the header has no column 'view_zenith_deg' (expected view_zenith_deg,view_azimuth_deg,Y at least)");
  EXPECT_EQ(error_of("# sun_zenith_deg=30\nview_zenith_deg,view_azimuth_deg,Y,x\n"),
            "m.csv:2: the header has column 'x' without 'y' (chromaticity needs both)");
  EXPECT_EQ(error_of("# sun_zenith_deg=30\nview_zenith_deg,view_azimuth_deg,Y,Y\n"), "m.csv:2:36: Y: the column is given twice (also at column 34)");
  EXPECT_EQ(error_of("# sun_zenith_deg=30\nview_zenith_deg,,Y\n"),
            "m.csv:2:17: header: empty column name (expected view_zenith_deg,view_azimuth_deg,Y at least)");
  EXPECT_EQ(error_of("# sun_zenith_deg=30\nview_zenith_deg,view_azimuth_deg,Y,L360,L370,L390\n"),
            "m.csv:2: the header has column 'L360' but not 'L380': the spectrum needs all 48 columns L360..L830 or none");
}

TEST(MeasuredSkyErrors, Rows) {
  EXPECT_EQ(error_of(kHead + "0,0,100\n10,0\n"), "m.csv:4: expected 3 fields as in the header (line 2), found 2");
  EXPECT_EQ(error_of(kHead + "10,0,100,7\n"), "m.csv:3: expected 3 fields as in the header (line 2), found 4");
  EXPECT_EQ(error_of(kHead), "m.csv: no usable rows: the header (line 2) is followed by no samples");
  EXPECT_EQ(error_of("# sun_zenith_deg=30\nview_zenith_deg,view_azimuth_deg,Y,flags\n0,0,100,bad\n0,0,100,x\n"),
            "m.csv: no usable rows: all 2 rows are flagged (column 'flags')");
}

TEST(MeasuredSkyErrors, Values) {
  EXPECT_EQ(error_of(kHead + "10,0,-3\n"), "m.csv:3:6: Y: expected a finite number > 0, found '-3'");
  EXPECT_EQ(error_of(kHead + "10,0,0\n"), "m.csv:3:6: Y: expected a finite number > 0, found '0'");
  EXPECT_EQ(error_of(kHead + "10,0,inf\n"), "m.csv:3:6: Y: expected a finite number > 0, found 'inf'");
  EXPECT_EQ(error_of(kHead + "10,0,NaN\n"), "m.csv:3:6: Y: expected a finite number > 0, found 'NaN'");
  EXPECT_EQ(error_of(kHead + "10,0,\n"), "m.csv:3:6: Y: expected a finite number > 0, found nothing");
  EXPECT_EQ(error_of(kHead + "10,0,12 cd\n"), "m.csv:3:6: Y: expected a finite number > 0, found '12 cd'");
  EXPECT_EQ(error_of(kHead + "95,0,100\n"), "m.csv:3:1: view_zenith_deg: expected a finite number 0..90, found '95'");
  EXPECT_EQ(error_of(kHead + "-1,0,100\n"), "m.csv:3:1: view_zenith_deg: expected a finite number 0..90, found '-1'");
  EXPECT_EQ(error_of(kHead + "10,800,100\n"), "m.csv:3:4: view_azimuth_deg: expected a finite number -360..720, found '800'");
  EXPECT_EQ(error_of("# sun_zenith_deg=30\nview_zenith_deg,view_azimuth_deg,Y,x,y\n10,0,100,0.3,1.5\n"),
            "m.csv:3:14: y: expected a finite number 0..1, found '1.5'");
}

TEST(MeasuredSkyErrors, Radiance) {
  std::string head = "# sun_zenith_deg=30\nview_zenith_deg,view_azimuth_deg,Y";
  for (std::size_t i = 0; i < kSpectrumSamples; ++i) head += ",L" + std::to_string(360 + 10 * i);
  const auto row = [](std::size_t bad_index, const std::string& bad) {
    std::string r = "10,0,100";
    for (std::size_t i = 0; i < kSpectrumSamples; ++i) r += "," + (i == bad_index ? bad : std::string("0.05"));
    return r + "\n";
  };
  EXPECT_NO_THROW(parse_measured_sky(head + "\n" + row(0, "0"), "m.csv")) << "zero radiance is allowed";
  // L500 is field 18: after "10,0,100," and 14 fields of "0.05," (5 characters each).
  EXPECT_EQ(error_of(head + "\n" + row(14, "-0.01")), "m.csv:3:80: L500: expected a finite number >= 0, found '-0.01'");
  EXPECT_EQ(error_of(head + "\n" + row(47, "inf")), "m.csv:3:245: L830: expected a finite number >= 0, found 'inf'");
}

TEST(MeasuredSkyErrors, Files) {
  const auto message = [](const std::string& path) {
    try {
      read_measured_sky(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message(kDataDir + "does_not_exist.csv").rfind(kDataDir + "does_not_exist.csv: cannot open", 0), 0u);
  EXPECT_EQ(message(kDataDir), kDataDir + ": is a folder, not a measured sky file");
}

TEST(MeasuredSkyErrors, SunExclusion) {
  const MeasuredSky sky = parse_measured_sky(kHead + "30,0,100\n60,180,100\n", "m.csv");  // 0 and 90 deg from the sun
  EXPECT_EQ(without_sun_neighbourhood(sky, 10.0).samples.size(), 1u);
  EXPECT_EQ(without_sun_neighbourhood(sky, 89.9).samples.size(), 1u);
  try {
    without_sun_neighbourhood(sky, 91.0);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "m.csv: no samples left after leaving out the 2 within 91 deg of the sun");
  }
  EXPECT_THROW(without_sun_neighbourhood(sky, -1.0), InputError);
  EXPECT_THROW(without_sun_neighbourhood(sky, std::nan("")), InputError);
  EXPECT_THROW(without_sun_neighbourhood(sky, 181.0), InputError);
}

}  // namespace
}  // namespace skyrender
