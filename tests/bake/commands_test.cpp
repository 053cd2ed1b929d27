// The bake and info commands: exit codes, one-line errors, outputs written whole or not at all.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "cli/commands/bake.h"
#include "cli/commands/info.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/sky/perez_lut/lut_file.h"

namespace skyrender {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("thesis_commands_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return path / name;
  }
  std::size_t file_count() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(path), {})); }
};

int bake(const std::string& config, const std::string& out) {
  BakeOptions o;
  o.config_file = config;
  o.out_file = out;
  return run_bake(o);
}

const char* kSmallSynthetic =
    "layers_km: [0, 30]\nturbidities: [2, 4]\nsun_zeniths_deg: [30, 60]\ndirections: thesis271\nsource: synthetic\n";

TEST(BakeCommand, BakesAReportAndALutThatInfoReads) {
  TempDir dir;
  const fs::path config = dir.write("grid.yaml", kSmallSynthetic);
  BakeOptions o{config.string(), (dir.path / "small.lut").string(), (dir.path / "report.csv").string(), 1};
  ASSERT_EQ(run_bake(o), 0);
  EXPECT_EQ(read_lut(dir.path / "small.lut").cells.size(), 8u);
  const std::string report = read_file(dir.path / "report.csv");
  EXPECT_EQ(std::count(report.begin(), report.end(), '\n'), 9);
  EXPECT_EQ(dir.file_count(), 3u);  // no temporary files left behind
  EXPECT_EQ(run_info({(dir.path / "small.lut").string()}), 0);
}

TEST(BakeCommand, BadInputIsExitTwoAndWritesNothing) {
  TempDir dir;
  EXPECT_EQ(bake("", ""), 2);  // no --out
  const fs::path bad = dir.write("bad.yaml", "layers_km: [0, 30]\nturbidities: [2]\nsun_zeniths_deg: [30, 60]\n");
  EXPECT_EQ(bake(bad.string(), (dir.path / "x.lut").string()), 2);
  EXPECT_EQ(bake((dir.path / "missing.yaml").string(), (dir.path / "x.lut").string()), 2);
  EXPECT_EQ(bake(dir.write("ok.yaml", kSmallSynthetic).string(), (dir.path / "no/such/dir/x.lut").string()), 2);
  EXPECT_FALSE(fs::exists(dir.path / "x.lut"));
  EXPECT_EQ(dir.file_count(), 2u);  // the two configs written
}

TEST(InfoCommand, RefusesMissingTruncatedAndCorruptFiles) {
  TempDir dir;
  const fs::path config = dir.write("grid.yaml", kSmallSynthetic);
  ASSERT_EQ(bake(config.string(), (dir.path / "good.lut").string()), 0);
  const std::string bytes = read_file(dir.path / "good.lut");
  dir.write("truncated.lut", bytes.substr(0, bytes.size() - 100));
  std::string corrupt = bytes;
  corrupt[bytes.size() / 2] ^= 4;
  dir.write("corrupt.lut", corrupt);
  EXPECT_EQ(run_info({(dir.path / "missing.lut").string()}), 2);
  EXPECT_EQ(run_info({(dir.path / "truncated.lut").string()}), 2);
  EXPECT_EQ(run_info({(dir.path / "corrupt.lut").string()}), 2);
  EXPECT_EQ(run_info({(dir.path / "good.lut").string()}), 0);
}

}  // namespace
}  // namespace skyrender

#include "core/bake/bake.h"
#include "core/sky/perez_lut/thesis_model.h"

namespace skyrender {
namespace {

TEST(BakeLutFileIfMissing, BakesAMissingLutThatTheModelThenLoads) {
  TempDir dir;
  ThesisModelSettings s;
  s.lut_path = (dir.path / "baked.lut").string();
  EXPECT_THROW(make_thesis_model(AtmosphereParameters{}, s), InputError);  // no file yet
  EXPECT_THROW(bake_lut_file_if_missing(s.lut_path, "", AtmosphereParameters{}), InputError);
  const std::string grid = dir.write("grid.yaml", kSmallSynthetic).string();
  EXPECT_TRUE(bake_lut_file_if_missing(s.lut_path, grid, AtmosphereParameters{}));
  EXPECT_FALSE(bake_lut_file_if_missing(s.lut_path, grid, AtmosphereParameters{}));  // there now
  auto model = make_thesis_model(AtmosphereParameters{}, s);
  EXPECT_TRUE(fs::exists(s.lut_path));
  EXPECT_EQ(model->name(), "thesis");
  EXPECT_TRUE(model->prepare({1000.0, 0.7}));
  EXPECT_TRUE(is_finite(model->sky_radiance({0.0, 0.0, 1.0})));
}

}  // namespace
}  // namespace skyrender
