// One end-to-end bench run: a 2-scene 32x18 suite with `none` and `hoffman-preetham`, the latter
// as the truth (`truth:`), so that the plumbing is checked whatever `reference` costs or whether it
// exists: the truth's own errors are zero, none's black sky is a relative error of exactly 1, the
// ratio of none to itself is 1, the files are there.
#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/bench_suite/bench_runner.h"
#include "core/common/error.h"
#include "core/output/image_writers.h"

#include <yaml-cpp/yaml.h>

namespace skyrender {
namespace {

namespace fs = std::filesystem;

const char* kSuite =
    "width: 32\n"
    "height: 18\n"
    "models: [none, hoffman-preetham]\n"
    "truth: hoffman-preetham\n"
    "terrain: {samples: 129}\n"
    "scenes:\n"
    "  - {name: noon-down, altitude_m: 4000, sun_zenith_deg: 30, sun_azimuth_deg: 180, look: toward-sun, pitch_deg: -45, turbidity: 4}\n"
    "  - {name: sunset-level, altitude_m: 10000, sun_zenith_deg: 86, sun_azimuth_deg: 270, look: away-from-sun, turbidity: 2}\n";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("skyrender_bench_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

TEST(BenchRun, TwoScenesTwoModelsEndToEnd) {
  const BenchSuite suite = parse_suite(kSuite, "suite.yaml");
  const fs::path out = fresh_dir("e2e");
  const BenchRunResult r = run_suite(suite, {out.string(), false});
  ASSERT_EQ(r.rows.size(), 4u);
  EXPECT_TRUE(r.truth_available);
  EXPECT_TRUE(r.skipped.empty());
  const char* order[4][2] = {{"noon-down", "none"}, {"noon-down", "hoffman-preetham"}, {"sunset-level", "none"},
                             {"sunset-level", "hoffman-preetham"}};
  for (std::size_t i = 0; i < 4; ++i) {
    const BenchRow& row = r.rows[i];
    EXPECT_EQ(row.scene, order[i][0]);
    EXPECT_EQ(row.model, order[i][1]);
    EXPECT_EQ(row.status, "ok");
    EXPECT_EQ(row.frame_ms.size(), 5u);
    EXPECT_GT(row.frame_ms_median, 0.0);
    EXPECT_EQ(row.sky.pixels + row.terrain.pixels, 32u * 18u);
    EXPECT_EQ(row.nonfinite_pixels, 0u);
    EXPECT_TRUE(std::isfinite(row.exposure_ev100));
    ASSERT_TRUE(row.has_errors);
    if (row.model == "hoffman-preetham") {  // the truth against itself
      EXPECT_EQ(row.all.lum_rel_err_median, 0.0);
      EXPECT_EQ(row.all.lum_rel_err_p95, 0.0);
      EXPECT_EQ(row.all.de2000_mean, 0.0);
      EXPECT_EQ(row.all.de2000_p95, 0.0);
    } else {
      EXPECT_DOUBLE_EQ(row.ratio_to_none, 1.0);
      EXPECT_GT(row.all.de2000_mean, 0.0);
    }
  }
  // The level view at 10 km sees sky and terrain; none's sky is black: relative error exactly 1.
  const BenchRow& none_level = r.rows[2];
  EXPECT_GT(none_level.sky.pixels, 0u);
  EXPECT_GT(none_level.terrain.pixels, 0u);
  EXPECT_EQ(none_level.sky.lum_rel_err_median, 1.0);
  EXPECT_EQ(none_level.sky.lum_rel_err_p95, 1.0);
  // Looking 45 degrees down (the frame spans 15 to 75 degrees below the horizon) from 4 km: terrain only.
  EXPECT_EQ(r.rows[0].sky.pixels, 0u);
  // Both models of a scene share the exposure (from the truth frame).
  EXPECT_EQ(r.rows[0].exposure_ev100, r.rows[1].exposure_ev100);

  // The files.
  const std::string csv = slurp(out / "bench.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), bench_csv_header());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_NE(csv.find("\nsunset-level,hoffman-preetham,32,18,"), std::string::npos);
  // bench.json parses (JSON is YAML here) and holds the same rows with every timed frame.
  const YAML::Node json = YAML::LoadFile((out / "bench.json").string());
  EXPECT_EQ(json["truth"].as<std::string>(), "hoffman-preetham");
  EXPECT_EQ(json["timed_frames"].as<int>(), 5);
  ASSERT_EQ(json["rows"].size(), 4u);
  EXPECT_EQ(json["rows"][3]["scene"].as<std::string>(), "sunset-level");
  EXPECT_EQ(json["rows"][3]["frame_ms"].size(), 5u);
  EXPECT_EQ(json["rows"][3]["all"]["de2000_mean"].as<double>(), 0.0);
  EXPECT_EQ(json["skipped_models"].size(), 0u);
  for (const char* f : {"none.exr", "none.png", "none.lum_err.png", "none.de2000.png", "hoffman-preetham.exr", "hoffman-preetham.png"})
    EXPECT_TRUE(fs::exists(out / "sunset-level" / f)) << f;
  EXPECT_FALSE(fs::exists(out / "sunset-level" / "hoffman-preetham.lum_err.png"));  // the truth has no error map
  const FrameImage png = read_image((out / "noon-down" / "none.png").string());
  EXPECT_EQ(png.width, 32);
  EXPECT_EQ(png.height, 18);
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "a temporary file was left: " << e.path();
  fs::remove_all(out);
}

TEST(BenchRun, CameraBelowTheTerrainIsAnInputErrorNamingTheScene) {
  const BenchSuite suite = parse_suite(
      "width: 16\nheight: 8\nmodels: [none]\ntruth: none\nterrain: {samples: 65}\n"
      "scenes:\n  - {name: buried, altitude_m: 1, sun_zenith_deg: 30, look: toward-sun}\n",
      "suite.yaml");
  const fs::path out = fresh_dir("buried");
  try {
    run_suite(suite, {out.string(), false});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("suite.yaml:7:5: scenes[buried]: the camera at altitude 1.000000 m is below the terrain (", 0), 0u)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(out / "bench.csv"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace skyrender
