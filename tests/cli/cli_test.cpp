// The command line as users and scripts meet it: exit codes (cli.md), one-line messages naming
// the file, help text, and no partial outputs.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct CommandResult {
  int code;
  std::string output;  // stdout and stderr
};

CommandResult run(const std::string& args) {
  const std::string cmd = std::string(SKYRENDER_BINARY) + " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = p ? ::pclose(p) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("skyrender_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

const char* kTiny = R"(output: {width: 32, height: 18}
flight:
  keyframes:
    - {time_s: 0, position_m: [0, -40000, 3500], heading_deg: 10, pitch_deg: -6}
terrain: {fbm: {samples: 129, size_m: 50000}}
)";

TEST(Cli, VersionAndHelp) {
  const CommandResult v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.output.find("skyrender "), std::string::npos);
  const CommandResult h = run("render --help");
  EXPECT_EQ(h.code, 0);
  // Every option of the contract, each with its help text on its line, and the default where
  // there is one.
  for (const char* opt : {"--out", "--model", "--frames", "--shard", "--resume", "--threads", "--width", "--height", "--formats"}) {
    const std::size_t at = h.output.find(std::string("  ") + opt);
    ASSERT_NE(at, std::string::npos) << opt << " missing from: " << h.output;
    const std::string line = h.output.substr(at, h.output.find('\n', at) - at);
    EXPECT_GT(line.size(), std::string(opt).size() + 30) << "no help text: " << line;
    if (std::string(opt) != "--resume") {
      EXPECT_NE(line.find("default"), std::string::npos) << "no default: " << line;
    }
  }
  EXPECT_NE(h.output.find("nothing is skipped"), std::string::npos) << "--resume with --formats none";
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("frobnicate").code, 2);
  EXPECT_EQ(run("render").code, 2);  // the scene is required
  EXPECT_EQ(run("render x.yaml --threads 0").code, 2);
}

TEST(Cli, MissingOrMalformedSceneExitsTwoNamingTheFile) {
  const fs::path d = temp_dir("bad");
  const CommandResult missing = run("render " + (d / "nope.yaml").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find("nope.yaml"), std::string::npos) << missing.output;
  write(d / "bad.yaml", std::string(kTiny) + "camera: {vertical_fov_deg: -3}\n");
  const CommandResult bad = run("render " + (d / "bad.yaml").string() + " --out " + (d / "o").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("bad.yaml:6:"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("camera.vertical_fov_deg"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(d / "o" / "frame_00000.exr"));
  fs::remove_all(d);
}

TEST(Cli, BadFrameRangesShardsAndModelsExitTwo) {
  const fs::path d = temp_dir("ranges");
  write(d / "s.yaml", kTiny);
  const std::string base = "render " + (d / "s.yaml").string() + " --out " + (d / "o").string();
  for (const char* bad : {"--frames 5:2", "--frames 3", "--frames a:b", "--shard 3/3", "--shard 1/0", "--shard x", "--model bogus"}) {
    const CommandResult r = run(base + " " + bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
  }
  fs::remove_all(d);
}

// The overrides of issue 19: each refused like the scene key it replaces (exit 2, one line naming
// the option and what was expected), before anything is built or written.
struct Refusal {
  const char* args;
  std::vector<std::string> fragments;
};

TEST(Cli, OverridesAreCheckedLikeTheSceneKeysTheyReplace) {
  const fs::path d = temp_dir("overrides");
  write(d / "s.yaml", kTiny);
  // A scene 8192 wide: --height 16384 alone makes the frame too large.
  std::string wide = kTiny;
  wide.replace(wide.find("width: 32"), 9, "width: 8192");
  write(d / "wide.yaml", wide);
  write(d / "a_file", "x");
  const std::string out = (d / "o").string();
  const std::vector<Refusal> cases = {
      {"s.yaml --width 16384 --height 16384", {"--width 16384 --height 16384: a 16384x16384 frame exceeds the limit of 67108864 pixels"}},
      {"wide.yaml --height 16384", {"--height 16384 (with output.width 8192 of ", "wide.yaml", "67108864 pixels"}},
      {"s.yaml --width 0", {"--width 0: expected 1..16384"}},
      {"s.yaml --width 16385", {"--width 16385: expected 1..16384"}},
      {"s.yaml --height -4", {"--height -4: expected 1..16384"}},
      {"s.yaml --threads 0", {"--threads 0: expected 1..1024"}},
      {"s.yaml --threads 1025", {"--threads 1025: expected 1..1024"}},
      {"s.yaml --frames 1:3", {"--frames 1:3", "1 frame(s)"}},
      {"s.yaml --frames 4:2", {"--frames 4:2", "0 <= A < B"}},
      {"s.yaml --shard 2/2", {"--shard 2/2", "0 <= I < N"}},
      {"s.yaml --formats jpg", {"--formats jpg", "'jpg' is not a format", "exr,png, exr, png or none"}},
      {"s.yaml --formats none,exr", {"--formats none,exr", "none cannot be combined"}},
      {"s.yaml --formats exr,exr", {"--formats exr,exr", "listed twice"}},
      {"s.yaml --formats ''", {"--formats : "}},
      {"s.yaml --model nielson", {"--model", "nielson", "did you mean 'nielsen'"}},
      {"s.yaml --out ''", {"--out: expected a folder name"}},
  };
  for (const Refusal& c : cases) {
    const std::string args = std::string(c.args).find("--out") == std::string::npos ? std::string(c.args) + " --out " + out : c.args;
    const CommandResult r = run("render " + (d / "").string() + args);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.args << ": " << r.output;
    for (const auto& f : c.fragments) EXPECT_NE(r.output.find(f), std::string::npos) << c.args << ": '" << f << "' not in " << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.args << ": output folder created";
  }
  const CommandResult file_out = run("render " + (d / "s.yaml").string() + " --out " + (d / "a_file").string());
  EXPECT_EQ(file_out.code, 2) << file_out.output;
  EXPECT_NE(file_out.output.find("--out " + (d / "a_file").string() + ": exists and is not a folder"), std::string::npos) << file_out.output;

  // The scene keys refuse the same values: the frame size and the side range.
  write(d / "big.yaml", std::string(kTiny).replace(std::string(kTiny).find("{width: 32, height: 18}"), 23, "{width: 16384, height: 16384}"));
  const CommandResult big = run("render " + (d / "big.yaml").string() + " --out " + out);
  EXPECT_EQ(big.code, 2) << big.output;
  EXPECT_NE(big.output.find("a 16384x16384 frame exceeds the limit of 67108864 pixels"), std::string::npos) << big.output;

  // At the limits, accepted: the last frame of the sequence, a 1-pixel-wide frame.
  EXPECT_EQ(run("render " + (d / "s.yaml").string() + " --model none --frames 0:5 --width 1 --out " + out).code, 0);
  EXPECT_TRUE(fs::exists(fs::path(out) / "frame_00000.exr"));
  fs::remove_all(d);
}

// Issue 17.5: a misspelt --model is refused before the scene's terrain, BVH and lighting are
// built. The terrain here is the largest a scene allows (8193^2 samples, seconds to build and
// about a gigabyte of BVH): the refusal must name the option, suggest the model, and leave no
// output folder, as it does before anything is built.
TEST(Cli, AMisspeltModelIsRefusedBeforeTheTerrainIsBuilt) {
  const fs::path d = temp_dir("early_model");
  std::string scene = kTiny;
  scene.replace(scene.find("samples: 129"), 12, "samples: 8193");
  write(d / "huge.yaml", scene);
  const CommandResult r = run("render " + (d / "huge.yaml").string() + " --model tehsis --out " + (d / "o").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--model: unknown model 'tehsis' (did you mean 'thesis'?)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "o"));
  // The same name in the scene: the loader's error, with the key's line.
  write(d / "named.yaml", std::string(kTiny) + "model: {name: tehsis}\n");
  const CommandResult in_scene = run("render " + (d / "named.yaml").string() + " --out " + (d / "o").string());
  EXPECT_EQ(in_scene.code, 2) << in_scene.output;
  EXPECT_NE(in_scene.output.find("named.yaml:6:"), std::string::npos) << in_scene.output;
  EXPECT_NE(in_scene.output.find("did you mean 'thesis'"), std::string::npos) << in_scene.output;
  EXPECT_FALSE(fs::exists(d / "o"));
  fs::remove_all(d);
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Cli, FormatsOverrideTheScenesOutputFormats) {
  const fs::path d = temp_dir("formats");
  write(d / "s.yaml", kTiny);
  const std::string base = "render " + (d / "s.yaml").string() + " --model none";
  ASSERT_EQ(run(base + " --formats none --out " + (d / "none").string()).code, 0);
  EXPECT_EQ(names_in(d / "none"), (std::vector<std::string>{"fps.csv", "run.json"}));
  // With no files there is nothing complete to skip: --resume renders the frame again.
  ASSERT_EQ(run(base + " --formats none --resume --out " + (d / "none").string()).code, 0);
  std::ifstream run_json(d / "none" / "run.json");
  const std::string summary((std::istreambuf_iterator<char>(run_json)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("\"frames_rendered\": 1"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"frames_skipped\": 0"), std::string::npos) << summary;
  ASSERT_EQ(run(base + " --formats exr --out " + (d / "exr").string()).code, 0);
  EXPECT_EQ(names_in(d / "exr"), (std::vector<std::string>{"fps.csv", "frame_00000.exr", "run.json"}));
  ASSERT_EQ(run(base + " --formats png --out " + (d / "png").string()).code, 0);
  EXPECT_EQ(names_in(d / "png"), (std::vector<std::string>{"fps.csv", "frame_00000.png", "run.json"}));
  // The override wins over the scene's output.formats.
  write(d / "png_only.yaml", std::string(kTiny).replace(0, std::string("output: {width: 32, height: 18}").size(),
                                                       "output: {width: 32, height: 18, formats: [png]}"));
  ASSERT_EQ(run("render " + (d / "png_only.yaml").string() + " --model none --formats exr,png --out " + (d / "both").string()).code, 0);
  EXPECT_EQ(names_in(d / "both"), (std::vector<std::string>{"fps.csv", "frame_00000.exr", "frame_00000.png", "run.json"}));
  fs::remove_all(d);
}

TEST(Cli, RenderWritesCompleteFilesOnly) {
  const fs::path d = temp_dir("ok");
  write(d / "s.yaml", kTiny);
  const CommandResult r = run("render " + (d / "s.yaml").string() + " --out " + (d / "o").string() + " --model none");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"frame_00000.exr", "frame_00000.png", "fps.csv", "run.json"}) EXPECT_TRUE(fs::exists(d / "o" / f)) << f;
  for (const auto& e : fs::directory_iterator(d / "o")) EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos);
  fs::remove_all(d);
}

TEST(Cli, SkyWritesTheSampleFileAndRefusesBadCases) {
  const fs::path d = temp_dir("sky");
  const std::string out = (d / "s.csv").string();
  const CommandResult ok = run("sky --model hoffman-preetham --altitude-m 500 --sun-zenith-deg 30 --turbidity 3 --out " + out);
  ASSERT_EQ(ok.code, 0) << ok.output;
  std::ifstream in(out);
  std::string first, used, ignored, header, line;
  std::getline(in, first);
  std::getline(in, used);
  std::getline(in, ignored);
  std::getline(in, header);
  EXPECT_EQ(first, "# altitude_m=500 sun_zenith_deg=30 turbidity=3 model=hoffman-preetham");
  EXPECT_EQ(used, "# atmosphere_used=turbidity=3 aerosol_optical_depth_550=0.216924199 aerosol_g=0.8 ground_albedo=0.1 rayleigh_scale_height_m=8000");
  EXPECT_EQ(ignored, "# atmosphere_ignored=angstrom_alpha=1.3 aerosol_single_scattering_albedo=0.9 aerosol_scale_height_m=1200 "
                     "ozone_column_du=300 molecular_profile=exponential");
  EXPECT_EQ(header, "view_zenith_deg,view_azimuth_deg,X,Y,Z");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 271);

  EXPECT_EQ(run("sky --model hoffman-preetham --altitude-m -5 --sun-zenith-deg 30 --turbidity 3 --out " + out).code, 2);
  EXPECT_EQ(run("sky --model hoffman-preetham --altitude-m 5 --sun-zenith-deg 30 --turbidity 0 --out " + out).code, 2);
  // The scene's ranges: sun.zenith_deg 0..120, atmosphere.turbidity 1..20, an altitude of the
  // flight 0..60000; --length-m 0..1e7 (a negative length used to mean the whole sky).
  for (const auto& [args, fragment] : std::vector<std::pair<std::string, std::string>>{
           {"--altitude-m 500 --sun-zenith-deg 121 --turbidity 3", "--sun-zenith-deg 121: expected 0..120"},
           {"--altitude-m 500 --sun-zenith-deg 30 --turbidity 20.5", "--turbidity 20.5: expected 1..20"},
           {"--altitude-m 60001 --sun-zenith-deg 30 --turbidity 3", "--altitude-m 60001: expected 0..60000"},
           {"--altitude-m 500 --sun-zenith-deg 30 --turbidity 3 --length-m -5", "--length-m -5: expected 0..1e+07"},
           {"--altitude-m 500 --sun-zenith-deg 30 --turbidity 3 --length-m 2e7", "--length-m 2e+07: expected 0..1e+07"},
       }) {
    const CommandResult r = run("sky --model none " + args + " --out " + (d / "refused.csv").string());
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(d / "refused.csv")) << args;
  }
  // The ends of the ranges are accepted, and --turbidity may be left out (default 3).
  EXPECT_EQ(run("sky --model none --altitude-m 60000 --sun-zenith-deg 120 --turbidity 20 --length-m 0 --out " + out).code, 0);
  const CommandResult no_turbidity = run("sky --model none --altitude-m 0 --sun-zenith-deg 0 --out " + out);
  EXPECT_EQ(no_turbidity.code, 0) << no_turbidity.output;
  write(d / "dirs.csv", "view_zenith_deg,view_azimuth_deg\n10,20\nfoo\n");
  const CommandResult bad_dirs = run("sky --model none --altitude-m 5 --sun-zenith-deg 30 --turbidity 3 --directions " + (d / "dirs.csv").string() +
                           " --out " + (d / "t.csv").string());
  EXPECT_EQ(bad_dirs.code, 2);
  EXPECT_NE(bad_dirs.output.find("dirs.csv:3"), std::string::npos) << bad_dirs.output;
  EXPECT_FALSE(fs::exists(d / "t.csv"));
  fs::remove_all(d);
}

}  // namespace

namespace skyrender {
namespace {

std::string slurp_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `sky --atmosphere`: the file's keys reach the model and the sample file says what the model
// used and ignored; an optical depth gives the same sky as the turbidity it converts to.
TEST(Cli, SkyTakesAnAtmosphereFileAndSaysWhatWasIgnored) {
  const fs::path d = temp_dir("sky_atmosphere");
  write(d / "a.yaml", "atmosphere:\n  aerosol_optical_depth_550: 0.1084621\n  angstrom_alpha: 0.8\n");
  const std::string common = "sky --model nielsen --altitude-m 0 --sun-zenith-deg 40 --directions thesis271";
  const CommandResult a = run(common + " --atmosphere " + (d / "a.yaml").string() + " --out " + (d / "a.csv").string());
  ASSERT_EQ(a.code, 0) << a.output;
  const std::string text = slurp_file(d / "a.csv");
  EXPECT_NE(text.find("# atmosphere_used=turbidity=2"), std::string::npos) << text.substr(0, 400);
  EXPECT_NE(text.find("# atmosphere_ignored=angstrom_alpha=0.8 "), std::string::npos) << text.substr(0, 400);
  // tau_a(550) = tau_R(550) is T = 2: the same sky as --turbidity 2 (nielsen ignores alpha), to
  // the 7 digits of the optical depth given.
  const CommandResult t = run(common + " --turbidity 2 --out " + (d / "t.csv").string());
  ASSERT_EQ(t.code, 0) << t.output;
  auto luminances = [](const std::string& s) {
    std::vector<double> y;
    std::istringstream in(s.substr(s.find("view_zenith_deg")));
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream f(line);
      std::string field;
      for (int i = 0; i < 4 && std::getline(f, field, ','); ++i) {}
      y.push_back(std::stod(field));  // the fourth column, Y
    }
    return y;
  };
  const std::vector<double> ya = luminances(text), yt = luminances(slurp_file(d / "t.csv"));
  ASSERT_EQ(ya.size(), 271u);
  ASSERT_EQ(yt.size(), 271u);
  for (std::size_t i = 0; i < ya.size(); ++i) EXPECT_NEAR(ya[i], yt[i], 1e-5 * yt[i]) << i;
  fs::remove_all(d);
}

}  // namespace
}  // namespace skyrender
