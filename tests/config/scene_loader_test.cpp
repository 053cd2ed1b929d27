// The scene loader: defaults, the documented reference file, and every kind of validation error
// (each names file:line:column and the key path).
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/common/error.h"
#include "core/config/scene_loader.h"
#include "core/scene/limits.h"

namespace skyrender {
namespace {

const std::string kFlight = "flight:\n  keyframes:\n    - {time_s: 0, position_m: [0, 0, 1000]}\n";

std::string error_of(const std::string& yaml) {
  try {
    parse_scene(yaml, "scene.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneLoader, MinimalSceneTakesTheDefaults) {
  const Scene s = parse_scene(kFlight, "scene.yaml");
  const Scene d;
  EXPECT_EQ(s.output.width, d.output.width);
  EXPECT_EQ(s.model.name, d.model.name);
  EXPECT_EQ(s.atmosphere, AtmosphereParameters{});
  ASSERT_EQ(s.flight.keyframes.size(), 1u);
  EXPECT_EQ(s.flight.keyframes[0].position_m.z, 1000.0);
  ASSERT_EQ(s.sun.keyframes.size(), 1u);
  EXPECT_EQ(s.frame_count(), 1);
}

// configs/scenes/reference.yaml documents every key with its default: loading it must give the
// defaults of the Scene type.
TEST(SceneLoader, ReferenceFileStatesTheDefaults) {
  const Scene s = load_scene(std::string(SKYRENDER_SOURCE_DIR) + "/configs/scenes/reference.yaml");
  const Scene d;
  EXPECT_EQ(s.output.dir, d.output.dir);
  EXPECT_EQ(s.output.width, d.output.width);
  EXPECT_EQ(s.output.height, d.output.height);
  EXPECT_EQ(s.output.exr_compression, d.output.exr_compression);
  EXPECT_EQ(s.output.png_compression_level, d.output.png_compression_level);
  EXPECT_EQ(s.output.aovs, d.output.aovs);
  EXPECT_FALSE(s.output.aovs.any());
  EXPECT_EQ(s.camera.vertical_fov_deg, d.camera.vertical_fov_deg);
  EXPECT_EQ(s.flight.fps, d.flight.fps);
  EXPECT_EQ(s.sun.keyframes[0].zenith_deg, SunKeyframe{}.zenith_deg);
  EXPECT_EQ(s.sun.keyframes[0].azimuth_deg, SunKeyframe{}.azimuth_deg);
  EXPECT_EQ(s.atmosphere, AtmosphereParameters{});
  EXPECT_EQ(s.terrain.shadows, d.terrain.shadows);
  EXPECT_EQ(s.terrain.fbm.samples, d.terrain.fbm.samples);
  EXPECT_EQ(s.terrain.fbm.relief_m, d.terrain.fbm.relief_m);
  EXPECT_EQ(s.terrain.fbm.size_m, d.terrain.fbm.size_m);
  EXPECT_EQ(s.terrain.fbm.base_wavelength_m, d.terrain.fbm.base_wavelength_m);
  EXPECT_EQ(s.terrain.fbm.octaves, d.terrain.fbm.octaves);
  EXPECT_EQ(s.terrain.fbm.persistence, d.terrain.fbm.persistence);
  EXPECT_EQ(s.terrain.heightmap.metres_per_texel, d.terrain.heightmap.metres_per_texel);
  EXPECT_EQ(s.model.name, d.model.name);
  EXPECT_EQ(s.model.interpolation, d.model.interpolation);
  EXPECT_EQ(s.model.scattering_orders, d.model.scattering_orders);
  EXPECT_EQ(s.colour.view, d.colour.view);
  EXPECT_EQ(s.colour.exposure_ev100, d.colour.exposure_ev100);
}

TEST(SceneLoader, DemoSceneLoads) {
  const Scene s = load_scene(std::string(SKYRENDER_SOURCE_DIR) + "/configs/scenes/demo.yaml");
  EXPECT_GT(s.frame_count(), 24);
  EXPECT_EQ(s.output.width, 1280);
}

struct BadCase {
  const char* name;
  std::string yaml;
  std::string expected;  // substring of the message
};

class SceneLoaderErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(SceneLoaderErrors, NamesFileLineKeyAndCause) {
  const BadCase& c = GetParam();
  const std::string msg = error_of(c.yaml);
  EXPECT_NE(msg.find("scene.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find(c.expected), std::string::npos) << "message: " << msg << "\nexpected: " << c.expected;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SceneLoaderErrors,
    ::testing::Values(
        BadCase{"UnknownTopKey", kFlight + "outptu:\n  width: 10\n", "scene.yaml:4:1: outptu: unknown key (did you mean 'output'?)"},
        BadCase{"UnknownNestedKey", kFlight + "output:\n  widht: 10\n", "scene.yaml:5:3: output.widht: unknown key (did you mean 'width'?)"},
        // A key the loader only asks about (output.formats) is known too.
        BadCase{"MisspelledFormats", kFlight + "output:\n  format: [exr]\n", "scene.yaml:5:3: output.format: unknown key (did you mean 'formats'?)"},
        BadCase{"NegativeWidth", kFlight + "output:\n  width: -5\n", "scene.yaml:5:10: output.width: expected a number in [1, 16384], found -5"},
        BadCase{"ZeroHeight", kFlight + "output:\n  height: 0\n", "output.height: expected a number in [1, 16384]"},
        BadCase{"HugeFrame", kFlight + "output:\n  width: 100000\n  height: 100000\n", "output.width: expected a number in [1, 16384], found 100000"},
        BadCase{"TooManyPixels", kFlight + "output:\n  width: 16384\n  height: 16384\n", "exceeds the limit of"},
        BadCase{"WidthNotANumber", kFlight + "output:\n  width: wide\n", "output.width: expected a number, found 'wide'"},
        BadCase{"WidthNotInteger", kFlight + "output:\n  width: 10.5\n", "output.width: expected an integer"},
        BadCase{"BadFormat", kFlight + "output:\n  formats: [exr, jpg]\n", "output.formats[1]: expected exr or png, found 'jpg'"},
        BadCase{"TurbidityZero", kFlight + "atmosphere:\n  turbidity: 0\n", "scene.yaml:5:14: atmosphere.turbidity: expected a number in [1, 20], found 0"},
        BadCase{"TurbidityNaN", kFlight + "atmosphere:\n  turbidity: .nan\n", "atmosphere.turbidity: expected a finite number, found '.nan'"},
        BadCase{"TurbidityInf", kFlight + "atmosphere:\n  turbidity: .inf\n", "atmosphere.turbidity: expected a finite number, found '.inf'"},
        BadCase{"AltitudeBelowGround", "flight:\n  keyframes:\n    - {time_s: 0, position_m: [0, 0, -10]}\n",
                "flight.keyframes[0].position_m[2] (altitude above the ground sphere, m): expected a number in [0, 60000]"},
        BadCase{"AltitudeAboveTop", "flight:\n  keyframes:\n    - {time_s: 0, position_m: [0, 0, 70000]}\n", "expected a number in [0, 60000], found 70000"},
        BadCase{"PositionNotThree", "flight:\n  keyframes:\n    - {time_s: 0, position_m: [0, 0]}\n", "flight.keyframes[0].position_m: expected a list of 3 numbers"},
        BadCase{"MissingPosition", "flight:\n  keyframes:\n    - {time_s: 0}\n", "flight.keyframes[0].position_m: missing"},
        BadCase{"TimesNotIncreasing",
                "flight:\n  keyframes:\n    - {time_s: 1, position_m: [0, 0, 10]}\n    - {time_s: 1, position_m: [0, 0, 10]}\n",
                "flight.keyframes[1].time_s: keyframe times must increase strictly"},
        BadCase{"NoKeyframes", "flight:\n  fps: 24\n", "flight.keyframes: expected a non-empty list"},
        BadCase{"NoFlight", "output:\n  width: 10\n", "flight: missing"},
        BadCase{"LookAtAndHeading", "flight:\n  keyframes:\n    - {time_s: 0, position_m: [0, 0, 10], look_at_m: [1, 0, 10], heading_deg: 3}\n",
                "give either look_at_m or heading_deg/pitch_deg, not both"},
        BadCase{"ModelTypo", kFlight + "model:\n  name: hofman-preetham\n", "scene.yaml:5:9: model.name: unknown model 'hofman-preetham' (did you mean 'hoffman-preetham'?); models: reference, thesis"},
        BadCase{"SunZenithRange", kFlight + "sun:\n  zenith_deg: 200\n", "sun.zenith_deg: expected a number in [0, 120]"},
        BadCase{"SunBoth", kFlight + "sun:\n  zenith_deg: 20\n  keyframes: [{time_s: 0, zenith_deg: 10}]\n", "give either keyframes or a fixed zenith_deg/azimuth_deg"},
        BadCase{"ShadowsNotBool", kFlight + "terrain:\n  shadows: maybe\n", "terrain.shadows: expected true or false, found 'maybe'"},
        BadCase{"MissingHeightmap", kFlight + "terrain:\n  type: heightmap\n  heightmap:\n    file: no/such.png\n", "terrain.heightmap.file: no such file: no/such.png"},
        BadCase{"HeightmapWithoutFile", kFlight + "terrain:\n  type: heightmap\n", "terrain.heightmap.file: terrain.type is heightmap: a heightmap file is required"},
        BadCase{"DuplicateKey", kFlight + "output:\n  width: 10\n  width: 20\n", "scene.yaml:6:3: output.width: duplicate key"},
        BadCase{"MappingExpected", kFlight + "output: 5\n", "output: expected a mapping of keys, found '5'"},
        BadCase{"MalformedYaml", kFlight + "output: [1, 2\n", "scene.yaml:"},
        BadCase{"TabIndentation", "flight:\n\tkeyframes: []\n", "(syntax)"},
        BadCase{"TwoDocuments", kFlight + "---\noutput: {}\n", "expected one YAML document"},
        BadCase{"EmptyFile", "", "the scene is empty"},
        BadCase{"ExposureRange", kFlight + "colour:\n  exposure_ev100: 99\n", "colour.exposure_ev100: expected a number in [-10, 30]"},
        BadCase{"FovRange", kFlight + "camera:\n  vertical_fov_deg: 180\n", "camera.vertical_fov_deg: expected a number in [0.1, 179]"}),
    [](const ::testing::TestParamInfo<BadCase>& i) { return std::string(i.param.name); });

// Issue 19: a command-line override and the scene key it replaces share one set of limits
// (core/scene/limits.h). At each limit and one step beyond it, the scene key and the option
// check must agree: both accept, or both refuse.
std::string option_error(const std::function<void()>& check) {
  try {
    check();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string scene_with(const std::string& block) { return kFlight + block; }

TEST(SceneLoader, OverridesAndSceneKeysShareTheirLimits) {
  struct Limit {
    std::string key_yaml;  // printf-style with %g for the value
    std::string option;
    double min, max, step;
  };
  const std::vector<Limit> limits = {
      {"output: {width: %g}\n", "--width", kMinFrameSide_px, kMaxFrameSide_px, 1},
      {"output: {height: %g}\n", "--height", kMinFrameSide_px, kMaxFrameSide_px, 1},
      {"atmosphere: {turbidity: %g}\n", "--turbidity", kMinTurbidity, kMaxTurbidity, 0.5},
      {"sun: {zenith_deg: %g}\n", "--sun-zenith-deg", kMinSunZenith_deg, kMaxSunZenith_deg, 0.5},
      {"flight:\n  keyframes:\n    - {time_s: 0, position_m: [0, 0, %g]}\n", "--altitude-m", kMinAltitude_m, kMaxAltitude_m, 1},
  };
  for (const Limit& l : limits) {
    for (const double v : {l.min, l.max, l.min - l.step, l.max + l.step}) {
      char block[256];
      std::snprintf(block, sizeof block, l.key_yaml.c_str(), v);
      // The flight block replaces kFlight for the altitude case.
      const std::string yaml = l.option == "--altitude-m" ? std::string(block) : scene_with(block);
      const bool scene_ok = error_of(yaml) == "(no error)";
      const std::string option_msg = option_error([&] { check_option_range(l.option, v, l.min, l.max); });
      const bool option_ok = option_msg == "(no error)";
      EXPECT_EQ(scene_ok, option_ok) << l.option << " " << v << ": scene: " << error_of(yaml) << "; option: " << option_msg;
      EXPECT_EQ(option_ok, v >= l.min && v <= l.max) << l.option << " " << v;
      if (!option_ok) {
        EXPECT_EQ(option_msg.rfind(l.option + " ", 0), 0u) << "names the option: " << option_msg;
      }
    }
  }
  // The whole frame: the same check, and the same words, for the keys and the options.
  EXPECT_EQ(frame_size_problem(8192, 8192), std::nullopt);
  ASSERT_TRUE(frame_size_problem(8192, 8193).has_value());
  EXPECT_NE(error_of(scene_with("output: {width: 8192, height: 8193}\n")).find(*frame_size_problem(8192, 8193)), std::string::npos);
  EXPECT_EQ(error_of(scene_with("output: {width: 8192, height: 8192}\n")), "(no error)");
}

TEST(SceneLoader, FormatsOptionUsesTheSceneKeysFormatNames) {
  for (const auto& [text, exr, png] : std::vector<std::tuple<std::string, bool, bool>>{
           {"exr,png", true, true}, {"png,exr", true, true}, {"exr", true, false}, {"png", false, true}, {"none", false, false}}) {
    const ImageFormats f = parse_formats_option(text);
    EXPECT_EQ(f.exr, exr) << text;
    EXPECT_EQ(f.png, png) << text;
  }
  for (const std::string bad : {"", "jpg", "exr,", ",png", "exr,exr", "none,exr", "EXR", "exr png"}) {
    const std::string msg = option_error([&] { parse_formats_option(bad); });
    EXPECT_EQ(msg.rfind("--formats " + bad + ": ", 0), 0u) << "'" << bad << "': " << msg;
  }
  // What the option refuses as an element, the scene key refuses too.
  EXPECT_NE(error_of(scene_with("output: {formats: [jpg]}\n")).find("expected exr or png, found 'jpg'"), std::string::npos);
  ImageFormats formats;
  EXPECT_EQ(add_image_format("jpg", formats), std::optional<std::string>("expected exr or png, found 'jpg'"));
  EXPECT_FALSE(formats.exr || formats.png);
}

TEST(SceneLoader, FrameRangeMustStartInsideTheSequence) {
  EXPECT_EQ(frame_range_problem(0, 1, 1), std::nullopt);
  EXPECT_EQ(frame_range_problem(2, 100, 3), std::nullopt);  // past the end: up to the last frame
  ASSERT_TRUE(frame_range_problem(3, 4, 3).has_value());
  EXPECT_NE(frame_range_problem(3, 4, 3)->find("3 frame(s)"), std::string::npos) << *frame_range_problem(3, 4, 3);
  EXPECT_TRUE(frame_range_problem(2, 2, 3).has_value());
  EXPECT_TRUE(frame_range_problem(-1, 2, 3).has_value());
  EXPECT_EQ(parse_frames_option("5:9"), std::make_pair(5, 9));
  EXPECT_EQ(parse_shard_option("1/3"), std::make_pair(1, 3));
  for (const std::string bad : {"5:2", "3", "a:b", "1:2x", ":2", "-1:2"})
    EXPECT_EQ(option_error([&] { parse_frames_option(bad); }).rfind("--frames " + bad + ": ", 0), 0u) << bad;
  for (const std::string bad : {"3/3", "1/0", "x", "-1/2", "1/"})
    EXPECT_EQ(option_error([&] { parse_shard_option(bad); }).rfind("--shard " + bad + ": ", 0), 0u) << bad;
}

TEST(SceneLoader, MissingFileIsAnInputError) {
  try {
    load_scene("no/such/scene.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/scene.yaml"), std::string::npos);
  }
}

TEST(SceneLoader, FrameCountAndTimes) {
  const Scene s = parse_scene("flight:\n  fps: 10\n  keyframes:\n    - {time_s: 1, position_m: [0, 0, 10]}\n    - {time_s: 3, position_m: [0, 0, 20]}\n",
                              "scene.yaml");
  EXPECT_EQ(s.frame_count(), 21);  // t = 1.0, 1.1, ..., 3.0
  EXPECT_DOUBLE_EQ(s.frame_time_s(0), 1.0);
  EXPECT_NEAR(s.frame_time_s(20), 3.0, 1e-12);
}

}  // namespace
}  // namespace skyrender

namespace skyrender {
namespace {

// Inputs found by fuzzing (tests/fuzz): each is bad input, exit 2 with a message, never a crash,
// an escaped yaml-cpp exception or a hang.
TEST(SceneLoader, FuzzFindingsAreInputErrors) {
  for (const std::string& yaml : {std::string("{}: 1\n"), std::string(","), std::string("flight:\n  {a: 1}: 2\n"),
                                  std::string("[1, 2]\n"), std::string("? [a]\n: b\n")}) {
    const std::string msg = error_of(yaml);
    EXPECT_NE(msg.find("scene.yaml"), std::string::npos) << "input: " << yaml << " message: " << msg;
  }
  // A leading document marker is fine; a second document is not.
  EXPECT_NO_THROW(parse_scene("---\n" + kFlight, "scene.yaml"));
  EXPECT_NE(error_of(kFlight + "...\n"), "(no error)");
}

}  // namespace
}  // namespace skyrender
