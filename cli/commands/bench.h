#pragma once
// `skyrender bench SUITE.yaml --out DIR [--threads N]` (docs/bench.md; contract in docs/spec/cli.md).
#include <string>

namespace skyrender {

struct BenchCommandOptions {
  std::string suite_file;
  std::string out_dir;
  int threads = 0;  // 0: all cores
};

// Returns the exit code: 0 done, 2 bad input (the suite, a scene the renderer cannot do), 3 failure
// while running.
int run_bench(const BenchCommandOptions& options);

}  // namespace skyrender
