#include "core/bench_suite/bench_table.h"

#include "core/common/text.h"

#include <cmath>
#include <cstdio>

namespace skyrender {
namespace {

const std::vector<std::string>& extra_columns() {
  static const std::vector<std::string> c = {
      "status", "raycast_ms_median", "shade_ms_median", "prepare_ms", "exposure_ev100", "nonfinite_pixels",
      "sky_pixels", "sky_lum_rel_err_median", "sky_lum_rel_err_p95", "sky_de2000_mean", "sky_de2000_p95",
      "terrain_pixels", "terrain_lum_rel_err_median", "terrain_lum_rel_err_p95", "terrain_de2000_mean", "terrain_de2000_p95"};
  return c;
}

// Empty for a value that could not be measured (no truth, no pixel).
std::string num(double v) { return std::isfinite(v) ? format_number(v) : ""; }

// Scene and model names are [A-Za-z0-9._-]; quote anyway if a comma or quote ever appears.
std::string cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

const std::vector<std::string>& bench_csv_contract_columns() {
  static const std::vector<std::string> c = {"scene", "model", "width", "height", "frame_ms_median", "mpix_per_s",
                                             "lum_rel_err_median", "lum_rel_err_p95", "de2000_mean", "de2000_p95",
                                             "ratio_to_none"};
  return c;
}

std::string bench_csv_header() {
  std::string h;
  for (const auto& c : bench_csv_contract_columns()) h += (h.empty() ? "" : ",") + c;
  for (const auto& c : extra_columns()) h += "," + c;
  return h;
}

std::string bench_csv_row(const BenchRow& r) {
  const bool ok = r.status == "ok";
  const bool e = ok && r.has_errors;
  const double nan = ErrorStats::kNaN;
  std::string s = cell(r.scene) + "," + cell(r.model) + "," + std::to_string(r.width) + "," + std::to_string(r.height);
  s += "," + num(ok ? r.frame_ms_median : nan) + "," + num(ok ? r.mpix_per_s() : nan);
  s += "," + num(e ? r.all.lum_rel_err_median : nan) + "," + num(e ? r.all.lum_rel_err_p95 : nan);
  s += "," + num(e ? r.all.de2000_mean : nan) + "," + num(e ? r.all.de2000_p95 : nan);
  s += "," + num(ok ? r.ratio_to_none : nan);
  s += "," + r.status + "," + num(ok ? r.raycast_ms_median : nan) + "," + num(ok ? r.shade_ms_median : nan);
  s += "," + num(ok ? r.prepare_ms : nan) + "," + num(ok ? r.exposure_ev100 : nan) + "," + (ok ? std::to_string(r.nonfinite_pixels) : "");
  for (const ErrorStats* st : {&r.sky, &r.terrain}) {
    s += "," + (ok ? std::to_string(st->pixels) : std::string());
    s += "," + num(e ? st->lum_rel_err_median : nan) + "," + num(e ? st->lum_rel_err_p95 : nan);
    s += "," + num(e ? st->de2000_mean : nan) + "," + num(e ? st->de2000_p95 : nan);
  }
  return s;
}

}  // namespace skyrender
