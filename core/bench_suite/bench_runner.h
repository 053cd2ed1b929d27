#pragma once
// The bench run (docs/bench.md): every scene of a suite with every model, on the same rays, hits
// and lighting (one FrameRenderer per scene, shared by the models), the truth model's frame as the
// reference of the errors, the frame times interleaved across models so that load from elsewhere
// on the machine falls on all models alike.
//
// Writes into out_dir: bench.csv (bench_table.h), bench.json (the same rows with every timed frame,
// plus the run's set-up and the models skipped and why), and per scene a folder with each model's
// frame (<model>.exr scene-linear, <model>.png display) and false-colour error maps
// (<model>.lum_err.png on the Turbo map, kLumErrScale; <model>.de2000.png on `skyrender diff`'s
// ramp, core/compare/false_colour.h; docs/bench.md). Every file is written
// atomically.
#include <string>
#include <utility>
#include <vector>

#include "core/bench_suite/bench_suite.h"
#include "core/bench_suite/bench_table.h"
#include "core/compare/false_colour.h"

namespace skyrender {

struct BenchRunOptions {
  std::string out_dir;
  bool progress = false;  // a progress line on stderr
};

struct BenchSkippedModel {
  std::string model, reason;  // make_model threw: not in this build, no LUT, ...
};

struct BenchRunResult {
  std::vector<BenchRow> rows;  // scene-major, in suite order; models in suite order
  std::vector<BenchSkippedModel> skipped;
  bool truth_available = false;
};

// The false-colour scales of the error maps (documented in docs/bench.md and the plots).
inline constexpr FalseColourScale kLumErrScale{1e-3, 10.0, true};   // relative error 0.1 % .. 1000 %, log

// EV100 that a reflected-light meter (ISO 2720, K = 12.5 cd s m^-2 ISO) would set for a median
// luminance L: EV100 = log2(L * 100 / 12.5).
double auto_exposure_ev100(double median_luminance_cd_m2);

// Throws InputError for scenes the suite cannot render (a camera below the terrain), RunError for
// failures while running or writing.
BenchRunResult run_suite(const BenchSuite& suite, const BenchRunOptions& options);

}  // namespace skyrender
