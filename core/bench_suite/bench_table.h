#pragma once
// One row of bench.csv per scene and model (docs/spec/cli.md, `bench`): the contract's eleven columns in
// their order, then this project's extra columns (status, timing split, sky/terrain errors).
// Numbers that do not exist (no truth, a refused scene, no `none` in the suite) are empty cells.
#include <string>
#include <vector>

#include "core/bench_suite/error_metrics.h"

namespace skyrender {

struct BenchRow {
  std::string scene, model;
  int width = 0, height = 0;
  // "ok"; "refused" (the model's documented refusal of the scene's conditions; no numbers).
  std::string status = "ok";
  std::string note;                // the refusal's reason
  double frame_ms_median = ErrorStats::kNaN;  // ray cast + shade, median over the timed frames
  double raycast_ms_median = ErrorStats::kNaN, shade_ms_median = ErrorStats::kNaN;
  double prepare_ms = ErrorStats::kNaN;       // the model's prepare() for the scene, timed alone
  double ratio_to_none = ErrorStats::kNaN;    // frame_ms_median / none's, same scene, same run
  double exposure_ev100 = ErrorStats::kNaN;   // of the display encoding the ΔE compares
  std::vector<double> frame_ms;               // every timed frame
  std::uint64_t nonfinite_pixels = 0;
  bool has_errors = false;                    // a truth frame existed
  ErrorStats all, sky, terrain;

  double mpix_per_s() const { return static_cast<double>(width) * height / 1e6 / (frame_ms_median / 1000.0); }
};

// The contract's columns, exactly (tests/bench checks them against docs/spec/cli.md).
const std::vector<std::string>& bench_csv_contract_columns();
// The contract's columns then the extra ones, comma-separated, no newline.
std::string bench_csv_header();
std::string bench_csv_row(const BenchRow& row);

}  // namespace skyrender
