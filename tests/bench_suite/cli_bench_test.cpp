// `skyrender bench` as scripts meet it: exit codes (docs/spec/cli.md), one-line messages naming the file, the
// table on success, nothing written on bad input. Skipped while cli/main.cpp does not register the
// command yet (docs/bench.md, "Wiring").
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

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
  const fs::path d = fs::temp_directory_path() / ("skyrender_cli_bench_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

class CliBench : public ::testing::Test {
 protected:
  void SetUp() override {
    // (`skyrender bench --help` succeeds even then: CLI11 prints the top-level help.)
    if (run("--help").output.find("\n  bench ") == std::string::npos) GTEST_SKIP() << "cli/main.cpp does not register `bench` yet";
  }
};

TEST_F(CliBench, HelpListsTheOptions) {
  const CommandResult h = run("bench --help");
  for (const char* opt : {"--out", "--threads"}) EXPECT_NE(h.output.find(opt), std::string::npos) << opt;
}

TEST_F(CliBench, BadInputExitsTwoWithOneLineNamingTheFile) {
  const fs::path d = temp_dir("bad");
  const CommandResult missing = run("bench " + (d / "nope.yaml").string() + " --out " + (d / "out").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(missing.output, "skyrender bench: " + (d / "nope.yaml").string() + ": cannot read the suite file (does it exist?)\n");
  std::ofstream(d / "bad.yaml") << "width: 32\nscenes:\n  - {name: a, altitude_m: 3000, look: toward-sun, pich_deg: 3}\n";
  const CommandResult bad = run("bench " + (d / "bad.yaml").string() + " --out " + (d / "out").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.output.rfind("skyrender bench: " + (d / "bad.yaml").string() + ":3:51: scenes[0].pich_deg: unknown key", 0), 0u) << bad.output;
  EXPECT_EQ(std::count(bad.output.begin(), bad.output.end(), '\n'), 1);
  EXPECT_FALSE(fs::exists(d / "out"));
  EXPECT_EQ(run("bench " + (d / "bad.yaml").string()).code, 2);  // --out is required
  fs::remove_all(d);
}

TEST_F(CliBench, TinySuiteWritesTheTable) {
  const fs::path d = temp_dir("ok");
  std::ofstream(d / "suite.yaml") << "width: 16\nheight: 8\nmodels: [none, hoffman-preetham]\ntruth: hoffman-preetham\n"
                                     "terrain: {samples: 65}\n"
                                     "scenes:\n  - {name: a, altitude_m: 5000, sun_zenith_deg: 40, look: away-from-sun}\n";
  const CommandResult r = run("bench " + (d / "suite.yaml").string() + " --out " + (d / "out").string() + " --threads 1");
  EXPECT_EQ(r.code, 0) << r.output;
  std::ifstream in(d / "out" / "bench.csv");
  std::string header, row1, row2, extra;
  std::getline(in, header), std::getline(in, row1), std::getline(in, row2);
  EXPECT_EQ(header.rfind("scene,model,width,height,frame_ms_median,", 0), 0u);
  EXPECT_EQ(row1.rfind("a,none,16,8,", 0), 0u);
  EXPECT_EQ(row2.rfind("a,hoffman-preetham,16,8,", 0), 0u);
  EXPECT_FALSE(std::getline(in, extra));
  fs::remove_all(d);
}

}  // namespace
