// bench.csv: the header is exactly the contract's (docs/spec/cli.md) followed by the extra columns; rows
// have as many cells as the header and empty cells where a number does not exist.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/bench_suite/bench_table.h"

namespace skyrender {
namespace {

const char* kContract =
    "scene,model,width,height,frame_ms_median,mpix_per_s,lum_rel_err_median,lum_rel_err_p95,de2000_mean,de2000_p95,ratio_to_none";

std::size_t cells(const std::string& line) { return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1; }

TEST(BenchTable, HeaderStartsWithTheContractColumns) {
  const std::string h = bench_csv_header();
  EXPECT_EQ(h.substr(0, std::string(kContract).size() + 1), std::string(kContract) + ",");
  std::string joined;
  for (const auto& c : bench_csv_contract_columns()) joined += (joined.empty() ? "" : ",") + c;
  EXPECT_EQ(joined, kContract);
}

// The columns in the `bench` paragraph of the contract (the repository's copy, docs/spec/cli.md)
// must be ours.
TEST(BenchTable, HeaderMatchesTheContractFile) {
  const std::filesystem::path spec = std::filesystem::path(SKYRENDER_SOURCE_DIR) / "docs" / "spec" / "cli.md";
  std::ifstream in(spec);
  ASSERT_TRUE(in) << spec;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::size_t start = text.find("`scene,model,");
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = text.find('`', start + 1);
  std::string columns;
  for (char c : text.substr(start + 1, end - start - 1))
    if (c != ' ' && c != '\n') columns += c;
  EXPECT_EQ(columns, kContract);
}

TEST(BenchTable, RowsHaveEveryCellAndEmptyCellsForMissingNumbers) {
  BenchRow ok;
  ok.scene = "noon", ok.model = "none", ok.width = 320, ok.height = 180;
  ok.frame_ms_median = 10.0, ok.ratio_to_none = 1.0, ok.has_errors = true;
  ok.all.lum_rel_err_median = 0.5, ok.all.lum_rel_err_p95 = 1.0, ok.all.de2000_mean = 3.0, ok.all.de2000_p95 = 7.0;
  const std::string row = bench_csv_row(ok);
  EXPECT_EQ(cells(row), cells(bench_csv_header()));
  EXPECT_EQ(row.substr(0, 43), "noon,none,320,180,10,5.76,0.5,1,3,7,1,ok,,,");

  BenchRow refused = ok;
  refused.status = "refused";
  const std::string r = bench_csv_row(refused);
  EXPECT_EQ(cells(r), cells(bench_csv_header()));
  EXPECT_EQ(r.substr(0, 37), "noon,none,320,180,,,,,,,,refused,,,,,");

  BenchRow no_truth = ok;
  no_truth.has_errors = false;
  EXPECT_EQ(bench_csv_row(no_truth).substr(0, 29), "noon,none,320,180,10,5.76,,,,");
}

}  // namespace
}  // namespace skyrender
