#pragma once
// `skyrender diff A B [--out DIFF.exr] [--max-mean-de2000 X] [--max-abs Y] [--max-rel R]`
// (docs/spec/cli.md): compares two frames (EXR with EXR, PNG with PNG; core/compare/image_diff.h), prints
// one summary line on stdout and optionally writes a false-colour CIEDE2000 image.
#include <string>

namespace skyrender {

struct DiffCommandOptions {
  std::string a, b;
  std::string out;               // false-colour image (.exr: plus a de2000 channel; .png); empty: none
  double max_mean_de2000 = 1.0;  // mean CIEDE2000 on display values
  double max_abs = -1.0;         // < 0: unset; else per channel value, in the files' units (EXR kcd/m^2, PNG [0, 1])
  double max_rel = 1e-3;         // with max_abs: a value fails only when also beyond this fraction of |A|+|B| over 2
};

// Returns the exit code: 0 within the thresholds, 1 beyond, 2 bad input (unreadable, corrupt,
// different sizes or kinds), 3 failure while writing --out.
int run_diff(const DiffCommandOptions& options);

}  // namespace skyrender
