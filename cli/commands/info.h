#pragma once
// `skyrender info FILE.lut` (docs/spec/cli.md): the LUT's header, grid, hashes, checksum, fit-error summary
// and the thesis model's valid range. Parsed in cli/main.cpp; needs sr_thesis.
#include <string>

namespace skyrender {

struct InfoOptions {
  std::string lut_file;
};

// Returns the exit code: 0 ok, 2 bad input (missing, truncated, corrupt LUT), 3 failure.
int run_info(const InfoOptions& options);

}  // namespace skyrender
