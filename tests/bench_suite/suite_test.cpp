// The suite loader: defaults, the look shortcut, and every error naming file:line:column.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "core/bench_suite/bench_suite.h"
#include "core/common/error.h"
#include "core/sky/model_registry.h"

namespace skyrender {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_suite(text, "suite.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kMinimal =
    "scenes:\n"
    "  - name: noon\n"
    "    altitude_m: 3000\n"
    "    sun_zenith_deg: 30\n"
    "    sun_azimuth_deg: 180\n"
    "    look: away-from-sun\n";

TEST(BenchSuite, DefaultsAndLookShortcut) {
  const BenchSuite s = parse_suite(kMinimal, "suite.yaml");
  EXPECT_EQ(s.width, 320);
  EXPECT_EQ(s.height, 180);
  EXPECT_EQ(s.timed_frames, 5);
  EXPECT_EQ(s.models, available_model_names());
  EXPECT_EQ(s.truth, "reference");
  EXPECT_FALSE(s.exposure_ev100.has_value());
  ASSERT_EQ(s.scenes.size(), 1u);
  EXPECT_EQ(s.scenes[0].name, "noon");
  EXPECT_DOUBLE_EQ(s.scenes[0].heading_deg, 0.0);  // away from a sun in the south: north
  EXPECT_EQ(s.scenes[0].line, 2);
  EXPECT_EQ(s.scenes[0].column, 5);
  EXPECT_EQ(suite_location(s, s.scenes[0]), "suite.yaml:2:5: scenes[noon]");
}

TEST(BenchSuite, ExplicitValues) {
  const BenchSuite s = parse_suite(
      "width: 32\nheight: 18\ntimed_frames: 7\nmodels: [none, hoffman-preetham]\ntruth: hoffman-preetham\n"
      "exposure_ev100: 12.5\nterrain: {samples: 129}\n"
      "scenes:\n  - {name: a, altitude_m: 500, sun_zenith_deg: 86, sun_azimuth_deg: 90, look: toward-sun, turbidity: 8}\n"
      "  - {name: b, altitude_m: 500, sun_zenith_deg: 86, sun_azimuth_deg: 270, heading_deg: 10, pitch_deg: -20}\n",
      "suite.yaml");
  EXPECT_EQ(s.width, 32);
  EXPECT_EQ(s.timed_frames, 7);
  EXPECT_EQ(s.models, (std::vector<std::string>{"none", "hoffman-preetham"}));
  EXPECT_EQ(s.truth, "hoffman-preetham");
  ASSERT_TRUE(s.exposure_ev100.has_value());
  EXPECT_DOUBLE_EQ(*s.exposure_ev100, 12.5);
  EXPECT_EQ(s.terrain.samples, 129);
  EXPECT_DOUBLE_EQ(s.scenes[0].heading_deg, 90.0);
  EXPECT_DOUBLE_EQ(s.scenes[0].turbidity, 8.0);
  EXPECT_DOUBLE_EQ(s.scenes[1].heading_deg, 10.0);
  EXPECT_DOUBLE_EQ(s.scenes[1].pitch_deg, -20.0);
  EXPECT_FALSE(parse_suite(std::string("exposure_ev100: auto\n") + kMinimal, "suite.yaml").exposure_ev100.has_value());
}

TEST(BenchSuite, ErrorsNameFileLineColumnAndKey) {
  EXPECT_EQ(error_of(std::string(kMinimal) + "    pich_deg: 3\n"),
            "suite.yaml:7:5: scenes[0].pich_deg: unknown key (did you mean 'pitch_deg'?); known keys: aerosol_optical_depth_550, "
            "altitude_m, heading_deg, look, name, pitch_deg, sun_azimuth_deg, sun_zenith_deg, turbidity, x_m, y_m");
  std::string models;  // the registry's, in its order
  for (const std::string& m : available_model_names()) models += (models.empty() ? "" : ", ") + m;
  EXPECT_EQ(error_of(std::string("models: [none, hofman-preetham]\n") + kMinimal),
            "suite.yaml:1:16: models[1]: unknown model 'hofman-preetham' (did you mean 'hoffman-preetham'?); models: " + models);
  EXPECT_EQ(error_of(std::string("models: [none, none]\n") + kMinimal), "suite.yaml:1:16: models[1]: model 'none' listed twice");
  EXPECT_EQ(error_of(std::string("models: [none]\ntruth: reference\n") + kMinimal),
            "suite.yaml:2:8: truth: the truth model 'reference' is not one of the suite's models");
  EXPECT_EQ(error_of(std::string("timed_frames: 3\n") + kMinimal), "suite.yaml:1:15: timed_frames: expected a number in [5, 1000], found 3");
  EXPECT_EQ(error_of(std::string(kMinimal) + "  - {name: noon, altitude_m: 10, sun_zenith_deg: 3, look: toward-sun}\n"),
            "suite.yaml:7:12: scenes[1].name: scene name 'noon' used twice");
  EXPECT_EQ(error_of("scenes:\n  - {name: a, altitude_m: 10, look: toward-sun, heading_deg: 3}\n"),
            "suite.yaml:2:37: scenes[0].look: give exactly one of look (toward-sun, away-from-sun) or heading_deg");
  EXPECT_EQ(error_of("scenes:\n  - {name: a, altitude_m: 10, look: sideways}\n"),
            "suite.yaml:2:37: scenes[0].look: expected one of toward-sun, away-from-sun, found 'sideways'");
  EXPECT_EQ(error_of("scenes:\n  - {name: a/b, altitude_m: 10, look: toward-sun}\n"),
            "suite.yaml:2:12: scenes[0].name: expected a scene name of letters, digits, '.', '_', '-' (it names a folder), found 'a/b'");
  EXPECT_EQ(error_of("scenes:\n  - {name: a, altitude_m: .nan, look: toward-sun}\n"),
            "suite.yaml:2:27: scenes[0].altitude_m: expected a finite number, found '.nan'");
  EXPECT_EQ(error_of("width: 320\nscenes: []\n"), "suite.yaml:2:9: scenes: expected a non-empty list of scenes {name, altitude_m, sun_zenith_deg, ...}");
  EXPECT_EQ(error_of("scenes: [\n"), error_of("scenes: [\n"));
  EXPECT_NE(error_of("scenes: [\n").find("suite.yaml:"), std::string::npos);
  EXPECT_NE(error_of("scenes: [\n").find("(syntax)"), std::string::npos);
  EXPECT_EQ(error_of(std::string("{}: 1\n") + kMinimal), "suite.yaml:1:1: (top level): expected a key name, found a mapping");
  EXPECT_EQ(error_of(std::string(kMinimal) + "---\nwidth: 3\n"), "suite.yaml:7:1: (syntax): expected one YAML document, found a second ('---')");
  EXPECT_NE(error_of(","), "(no error)");  // yaml-cpp's LoadAll would not return on this
  EXPECT_EQ(error_of(""), "suite.yaml: the suite is empty; expected a mapping (see configs/bench/suite.yaml)");
}

TEST(BenchSuite, MissingFileIsAnInputErrorNamingIt) {
  try {
    load_suite("no/such/suite.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "no/such/suite.yaml: cannot read the suite file (does it exist?)");
  }
}

TEST(BenchSuite, ShippedSuiteLoadsAndCoversTheIssue) {
  const BenchSuite s = load_suite(SKYRENDER_SOURCE_DIR "/configs/bench/suite.yaml");
  std::set<double> turbidities, altitudes;
  bool low_sun_east = false, high_sun = false, low_sun_west = false, toward = false, away = false, near = false, far = false;
  for (const auto& sc : s.scenes) {
    turbidities.insert(sc.turbidity);
    altitudes.insert(sc.altitude_m);
    low_sun_east |= sc.sun_zenith_deg > 80.0 && sc.sun_azimuth_deg < 180.0;
    low_sun_west |= sc.sun_zenith_deg > 80.0 && sc.sun_azimuth_deg > 180.0;
    high_sun |= sc.sun_zenith_deg < 45.0;
    const double off_sun = std::fmod(std::abs(sc.heading_deg - sc.sun_azimuth_deg), 360.0);
    toward |= off_sun == 0.0;
    away |= off_sun == 180.0;
    near |= sc.pitch_deg <= -10.0;
    far |= sc.pitch_deg >= -3.0;
  }
  EXPECT_TRUE(toward && away && near && far);
  EXPECT_EQ(turbidities, (std::set<double>{2.0, 4.0, 8.0}));
  EXPECT_EQ(altitudes, (std::set<double>{500.0, 3000.0, 10000.0, 20000.0, 30000.0}));
  EXPECT_TRUE(low_sun_east && low_sun_west && high_sun);
}

}  // namespace
}  // namespace skyrender

namespace skyrender {
namespace {

// The default terrain may change (raytrace/): the shipped suite's cameras must still clear it, by
// a margin, or `skyrender bench configs/bench/suite.yaml` would stop with an input error.
TEST(BenchSuite, ShippedSuiteCamerasClearTheDefaultTerrain) {
  const BenchSuite s = load_suite(SKYRENDER_SOURCE_DIR "/configs/bench/suite.yaml");
  const Heightfield terrain = make_fbm_heightfield(s.terrain);
  for (const auto& sc : s.scenes) {
    const double ground = terrain.contains(sc.x_m, sc.y_m) ? terrain.height_at(sc.x_m, sc.y_m) : 0.0;
    EXPECT_GT(sc.altitude_m - ground, 100.0) << sc.name << ": ground at " << ground << " m";
  }
}

}  // namespace
}  // namespace skyrender
