// Golden frames: every scene of tests/golden/scenes rendered with every available model by the
// real executable and compared with `skyrender diff` against tests/golden/frames/<scene>/<model>
// (.exr and .png; or .refused: the fragment of the exit-2 message of a model that cannot render
// the scene). scripts/update_goldens.sh regenerates them, so a change of look is a reviewed commit.
// And: the bytes of a frame do not depend on the thread count or the run.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <ostream>

#include "core/sky/model_registry.h"
#include "tests/pipeline/pipeline_test_support.h"

namespace skyrender {
namespace {

namespace fs = std::filesystem;
using namespace pipeline_test;

// A change of look moves the mean CIEDE2000 by far more than 0.1 and some pixel by more than 1 %;
// what may differ between machines (libm, FMA) stays well below both. EXR values are kcd m^-2:
// 0.001 is 1 cd m^-2. PNG: 2 code values.
const std::vector<std::string> kExrThresholds = {"--max-mean-de2000", "0.1", "--max-abs", "0.001", "--max-rel", "0.01"};
const std::vector<std::string> kPngThresholds = {"--max-mean-de2000", "0.1", "--max-abs", "0.0079", "--max-rel", "0"};

struct GoldenCase {
  std::string scene;  // file stem in tests/golden/scenes
  std::string model;
};
void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.scene << " / " << c.model; }

std::vector<GoldenCase> golden_cases() {
  std::vector<std::string> scenes;
  for (const auto& e : fs::directory_iterator(source_tests_dir("golden") / "scenes"))
    if (e.path().extension() == ".yaml") scenes.push_back(e.path().stem().string());
  std::sort(scenes.begin(), scenes.end());
  std::vector<GoldenCase> cases;
  for (const auto& s : scenes)
    for (const auto& m : available_model_names()) cases.push_back({s, m});
  return cases;
}

std::string case_name(const testing::TestParamInfo<GoldenCase>& info) {
  std::string n = info.param.scene + "_" + info.param.model;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

class GoldenFrame : public testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenFrame, MatchesTheGolden) {
  const GoldenCase& c = GetParam();
  const fs::path scene = source_tests_dir("golden") / "scenes" / (c.scene + ".yaml");
  const fs::path golden = source_tests_dir("golden") / "frames" / c.scene / c.model;
  TempDir out("golden_" + c.scene + "_" + c.model);
  const CommandResult r = run_skyrender({"render", scene.string(), "--model", c.model, "--out", out.path().string()},
                                        {"XDG_CACHE_HOME=" + shared_cache_dir()});
  ASSERT_FALSE(r.signalled) << "killed by signal " << r.exit_code - 128 << "\n" << r.err;

  const fs::path refused = golden.string() + ".refused";
  if (fs::exists(refused)) {
    std::string fragment = file_bytes(refused);
    while (!fragment.empty() && (fragment.back() == '\n' || fragment.back() == '\r')) fragment.pop_back();
    EXPECT_EQ(r.exit_code, 2) << c.model << " was expected to refuse " << c.scene << " (" << fragment
                              << "); if it renders now, run scripts/update_goldens.sh\n" << r.err;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    EXPECT_TRUE(files_below(out.path()).empty());
    return;
  }
  ASSERT_TRUE(fs::exists(golden.string() + ".exr")) << "no golden for " << c.scene << " / " << c.model << ": run scripts/update_goldens.sh";
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& [ext, thresholds] : {std::pair{".exr", kExrThresholds}, std::pair{".png", kPngThresholds}}) {
    std::vector<std::string> args = {"diff", (out.path() / ("frame_00000" + std::string(ext))).string(), golden.string() + ext};
    args.insert(args.end(), thresholds.begin(), thresholds.end());
    const CommandResult d = run_skyrender(args);
    EXPECT_EQ(d.exit_code, 0) << ext << ": " << d.out << d.err;
    EXPECT_NE(d.out.find("PASS"), std::string::npos) << d.out << d.err;
  }
}

INSTANTIATE_TEST_SUITE_P(Golden, GoldenFrame, testing::ValuesIn(golden_cases()), case_name);

TEST(GoldenFrames, NoGoldenWithoutAScene) {
  // Every golden belongs to a scene and a model of the contract (a renamed scene or model leaves
  // none behind).
  const fs::path frames = source_tests_dir("golden") / "frames";
  for (const auto& scene_dir : fs::directory_iterator(frames)) {
    EXPECT_TRUE(fs::exists(source_tests_dir("golden") / "scenes" / (scene_dir.path().filename().string() + ".yaml"))) << scene_dir.path();
    for (const auto& f : fs::directory_iterator(scene_dir)) {
      const std::string model = f.path().stem().string();
      EXPECT_NO_THROW(find_model(model)) << f.path();
    }
  }
}

TEST(Determinism, BitIdenticalForOneAndTwoThreadsAndBetweenRuns) {
  const fs::path scene = source_tests_dir("golden") / "scenes" / "noon.yaml";
  TempDir dir("determinism");
  const std::vector<std::string> runs = {"t1", "t2", "t2_again"};
  const std::vector<std::string> threads = {"1", "2", "2"};
  const std::vector<std::string> models = {"reference", "nielsen"};
  for (const std::string& model : models) {
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const CommandResult r = run_skyrender({"render", scene.string(), "--model", model, "--threads", threads[i], "--frames", "0:1", "--out",
                                             dir / (model + runs[i])},
                                            {"XDG_CACHE_HOME=" + shared_cache_dir()});
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    for (const char* file : {"frame_00000.exr", "frame_00000.png"}) {
      const std::string first = file_bytes(fs::path(dir / (model + runs[0])) / file);
      ASSERT_FALSE(first.empty());
      for (std::size_t i = 1; i < runs.size(); ++i)
        EXPECT_TRUE(first == file_bytes(fs::path(dir / (model + runs[i])) / file)) << model << " " << file << ": " << runs[0] << " vs " << runs[i];
    }
  }
}

}  // namespace
}  // namespace skyrender
