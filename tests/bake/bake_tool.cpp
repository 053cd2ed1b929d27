// thesis_bake_tool: the bake and info commands without the CLI11 front end, for baking the
// shipped LUT and for the tests (until cli/main.cpp registers them, and after: same functions).
//   thesis_bake_tool bake [CONFIG.yaml|-] OUT.lut [REPORT.csv] [THREADS]
//   thesis_bake_tool info LUT
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli/commands/bake.h"
#include "cli/commands/info.h"

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (cmd == "bake" && argc >= 4) {
    skyrender::BakeOptions o;
    o.config_file = std::string(argv[2]) == "-" ? "" : argv[2];
    o.out_file = argv[3];
    if (argc > 4) o.report_file = argv[4];
    if (argc > 5) o.threads = std::atoi(argv[5]);
    return skyrender::run_bake(o);
  }
  if (cmd == "info" && argc == 3) return skyrender::run_info({argv[2]});
  std::fprintf(stderr, "usage: thesis_bake_tool bake CONFIG|- OUT.lut [REPORT.csv] [THREADS] | info LUT\n");
  return 2;
}
