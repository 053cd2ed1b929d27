#pragma once
// `skyrender bake [--config FILE.yaml] --out FILE.lut [--report FILE.csv] [--threads N]`
// (docs/spec/cli.md): simulate every LUT cell, fit the Perez parameters, write the LUT (and the report).
// Parsed in cli/main.cpp; needs sr_thesis.
#include <string>

namespace skyrender {

struct BakeOptions {
  std::string config_file;  // empty: configs/lut/default.yaml as built in
  std::string out_file;
  std::string report_file;  // empty: no report
  int threads = 0;          // 0: all cores
};

// Returns the exit code: 0 ok, 2 bad input, 3 failure; one-line errors on stderr.
int run_bake(const BakeOptions& options);

}  // namespace skyrender
