// The command line against its contract, the repository's copy docs/spec/cli.md: every command
// and option the contract lists is in `skyrender COMMAND --help`, every command of `--help` is in
// the contract, and the contract's model table is the registry's. What the contract has and this
// build does not yet is listed below by name, so that the list cannot go stale in either direction:
// a listed item that appears in the build fails the test until it is removed from the list.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "core/sky/model_registry.h"

namespace skyrender {
namespace {

// Contract commands and options not in this build (docs/spec/cli.md; the issues that build them).
const std::set<std::string> kNotYetBuilt = {};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string run_stdout(const std::string& args) {
  const std::string cmd = std::string(SKYRENDER_BINARY) + " " + args + " 2>/dev/null";
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  pclose(p);
  return out;
}

// The "## Commands" block: `skyrender NAME --opt ...` lines, continuation lines indented.
std::map<std::string, std::set<std::string>> contract_commands(const std::string& text) {
  std::map<std::string, std::set<std::string>> commands;
  const std::size_t start = text.find("## Commands");
  const std::size_t open = text.find("```", start);
  const std::size_t close = text.find("```", open + 3);
  std::istringstream block(text.substr(open + 3, close - open - 3));
  std::string line, current;
  while (std::getline(block, line)) {
    std::istringstream words(line);
    std::string w;
    if (line.rfind("skyrender ", 0) == 0) {
      words >> w >> current;  // "skyrender", the command
      if (current.rfind("--", 0) == 0) {  // `skyrender --version`
        current.clear();
        continue;
      }
      commands[current];
    }
    while (words >> w) {
      const std::size_t dash = w.find("--");
      if (dash == std::string::npos || current.empty()) continue;
      std::string option = w.substr(dash);
      option = option.substr(0, option.find_first_of(" ]|"));
      commands[current].insert(option);
    }
  }
  return commands;
}

TEST(Contract, EveryCommandAndOptionOfTheContractIsInTheHelp) {
  const std::string text = read_text(std::string(SKYRENDER_SOURCE_DIR) + "/docs/spec/cli.md");
  const auto commands = contract_commands(text);
  ASSERT_GE(commands.size(), 6u);
  const std::string top_help = run_stdout("--help");
  for (const auto& [command, options] : commands) {
    const bool listed = kNotYetBuilt.count(command) > 0;
    const bool built = top_help.find("  " + command + " ") != std::string::npos || top_help.find("  " + command + "\n") != std::string::npos;
    EXPECT_NE(listed, built) << command << (built ? ": built, remove it from kNotYetBuilt" : ": in the contract, not in --help");
    if (!built) continue;
    const std::string help = run_stdout(command + " --help");
    for (const std::string& option : options) {
      const bool option_listed = kNotYetBuilt.count(command + " " + option) > 0;
      const bool option_built = help.find(option) != std::string::npos;
      EXPECT_NE(option_listed, option_built) << command << " " << option
                                             << (option_built ? ": built, remove it from kNotYetBuilt" : ": in the contract, not in --help");
    }
  }
}

TEST(Contract, EveryCommandOfTheHelpIsInTheContract) {
  const auto commands = contract_commands(read_text(std::string(SKYRENDER_SOURCE_DIR) + "/docs/spec/cli.md"));
  const std::string help = run_stdout("--help");
  const std::size_t start = help.find("Subcommands:");
  ASSERT_NE(start, std::string::npos) << help;
  std::istringstream lines(help.substr(start));
  std::string line;
  std::getline(lines, line);
  int n = 0;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string name;
    if (!(words >> name)) break;
    EXPECT_TRUE(commands.count(name)) << name << ": a command of --help that docs/spec/cli.md does not list";
    ++n;
  }
  EXPECT_GE(n, 6);
}

// The model table of the contract ("| `name` | ... |" rows under "## Models") is the registry.
TEST(Contract, TheModelTableIsTheRegistry) {
  const std::string text = read_text(std::string(SKYRENDER_SOURCE_DIR) + "/docs/spec/cli.md");
  const std::size_t start = text.find("## Models"), end = text.find("## Commands");
  std::istringstream rows(text.substr(start, end - start));
  std::vector<std::string> contract;
  std::string row;
  while (std::getline(rows, row))
    if (row.rfind("| `", 0) == 0) contract.push_back(row.substr(3, row.find('`', 3) - 3));
  std::vector<std::string> registry;
  for (const ModelEntry& e : model_registry()) registry.emplace_back(e.name);
  EXPECT_EQ(contract, registry);
  // --help names every model this build has.
  const std::string help = run_stdout("--help");
  for (const std::string& name : available_model_names()) EXPECT_NE(help.find(name), std::string::npos) << name;
}

}  // namespace
}  // namespace skyrender
