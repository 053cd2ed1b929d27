#include "cli/commands/info.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <vector>

#include "core/common/atomic_file.h"
#include "cli/run_command.h"
#include "core/common/error.h"
#include "core/sky/perez_lut/atmosphere_hash.h"
#include "core/sky/perez_lut/lut_file.h"
#include "core/sky/perez_lut/thesis_model.h"

namespace skyrender {
namespace {

void print_axis(const char* name, const std::vector<double>& v, double scale, const char* unit) {
  std::printf("%-16s %zu:", name, v.size());
  for (double x : v) std::printf(" %g", x * scale);
  std::printf(" %s\n", unit);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

int run_info(const InfoOptions& options) {
  return run_command("info", [&] {
    if (options.lut_file.empty()) throw InputError("a LUT file is required");
    const std::string bytes = read_file(options.lut_file);
    const ThesisLut lut = parse_lut(bytes, options.lut_file);
    std::printf("file             %s (%zu bytes)\n", options.lut_file.c_str(), bytes.size());
    std::printf("format           thesis LUT version %u\n", kLutFormatVersion);
    std::printf("solver           %s (%s)\n", lut.solver_name.c_str(), lut.solver_version.c_str());
    std::printf("directions       %s, %u per map\n", std::string(to_string(lut.direction_set)).c_str(), lut.direction_count);
    std::printf("horizon mapping  %s\n", std::string(to_string(lut.horizon_mapping)).c_str());
    print_axis("layers", lut.grid.layer_altitudes_m, 1e-3, "km");
    print_axis("turbidities", lut.grid.turbidities, 1.0, "");
    print_axis("sun zeniths", lut.grid.sun_zeniths_deg, 1.0, "deg");
    // The thesis model honours every atmosphere key: a scene's must hash to this (turbidity, the
    // LUT's axis, excepted), docs/atmosphere.md.
    const bool reference_atmosphere = lut.atmosphere_hash == atmosphere_hash(AtmosphereParameters{});
    std::printf("atmosphere hash  %016llx (%s; a scene's atmosphere must match it but for turbidity)\n",
                static_cast<unsigned long long>(lut.atmosphere_hash),
                reference_atmosphere ? "the reference atmosphere's keys" : "not the reference atmosphere: the bake config's");
    std::printf("input hash       %016llx\n", static_cast<unsigned long long>(lut.input_hash));
    std::printf("checksum         %016llx (FNV-1a 64, verified)\n", static_cast<unsigned long long>(lut_checksum(bytes)));
    std::vector<double> rms, worst, dx, dy;
    std::size_t converged = 0;
    for (const LutCell& c : lut.cells) {
      rms.push_back(c.fit.rms_rel_Y);
      worst.push_back(c.fit.max_rel_Y);
      dx.push_back(c.fit.max_abs_dx);
      dy.push_back(c.fit.max_abs_dy);
      converged += c.fit.converged ? 1 : 0;
    }
    std::printf("cells            %zu, %zu converged\n", lut.cells.size(), converged);
    std::printf("fit RMS rel. Y   median %.3g, p95 %.3g, max %.3g\n", percentile(rms, 0.5), percentile(rms, 0.95),
                percentile(rms, 1.0));
    std::printf("fit max rel. Y   median %.3g, p95 %.3g, max %.3g\n", percentile(worst, 0.5), percentile(worst, 0.95),
                percentile(worst, 1.0));
    std::printf("fit max |dx|     median %.3g, max %.3g\n", percentile(dx, 0.5), percentile(dx, 1.0));
    std::printf("fit max |dy|     median %.3g, max %.3g\n", percentile(dy, 0.5), percentile(dy, 1.0));
    std::printf("valid range      %s\n", thesis_valid_range(lut.grid, options.lut_file).c_str());
    return 0;
  });
}

}  // namespace skyrender
