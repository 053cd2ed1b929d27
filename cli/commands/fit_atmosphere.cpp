#include "cli/commands/fit_atmosphere.h"

#include <cstdio>
#include <filesystem>

#include "cli/run_command.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/text.h"
#include "core/config/atmosphere_block.h"
#include "core/fit/atmosphere_fit.h"
#include "core/measured/measured_sky.h"
#include "core/scene/limits.h"
#include "core/sky/model_registry.h"

namespace skyrender {
namespace {

std::string pct(double v) { return format_number(100.0 * v, 3) + " %"; }

std::string figures_text(const FitFigures& f) {
  std::string s = std::to_string(f.samples) + " samples, luminance RMS " + pct(f.luminance_rms) + ", shape RMS " + pct(f.shape_rms);
  if (f.dxy_median >= 0.0) s += ", |dxy| median " + format_number(f.dxy_median, 3);
  return s + ", zenith model/measured " + format_number(f.zenith_ratio, 3);
}

void check_out_folder(const std::string& file) {
  const std::filesystem::path p = file;
  if (!p.parent_path().empty() && !std::filesystem::is_directory(p.parent_path()))
    throw InputError(file + ": the folder does not exist");
}

}  // namespace

int run_fit_atmosphere(const FitAtmosphereOptions& o) {
  return run_command("fit-atmosphere", [&] {
    if (o.measured_files.empty()) throw InputError("expected one or more measured sky files (CSV)");
    check_option_range("--altitude-m", o.altitude_m, kMinAltitude_m, kMaxAltitude_m, "above the ground, below the top of the atmosphere");
    check_option_range("--sun-exclude-deg", o.sun_exclude_deg, 0.0, 180.0);
    check_out_folder(o.out_file);
    if (!o.report_file.empty()) check_out_folder(o.report_file);
    AtmosphereFitOptions fit;
    fit.free = parse_free_parameters(o.free);
    if (!o.atmosphere_file.empty()) fit.start = load_atmosphere_file(o.atmosphere_file);
    for (const std::string& f : o.measured_files) fit.skies.push_back(without_sun_neighbourhood(read_measured_sky(f), o.sun_exclude_deg));
    fit.altitude_m = o.altitude_m;
    fit.cache_dir = o.cache_dir.empty() ? default_cache_dir() : o.cache_dir;

    const AtmosphereFitResult r = fit_atmosphere(fit);

    std::string out = "# skyrender fit-atmosphere: the reference solver's atmosphere fitted to " + std::to_string(o.measured_files.size()) +
                      " measured sk" + (o.measured_files.size() == 1 ? "y" : "ies") + " (observer " + format_number(o.altitude_m) +
                      " m, directions within " + format_number(o.sun_exclude_deg) + " deg of the sun left out), free: " + o.free + "\n";
    for (std::size_t s = 0; s < fit.skies.size(); ++s)
      out += "#   " + std::filesystem::path(fit.skies[s].file).filename().string() + ": " + figures_text(r.per_sky[s]) + "\n";
    out += "#   all: " + figures_text(r.all) + "\n";
    out += "# search: " + std::to_string(r.search_evaluations) + " evaluations on tables at resolution " +
           format_number(fit.search_resolution_scale) + ", " + format_number(r.search_seconds, 3) + " s; full resolution: " +
           std::to_string(r.full_evaluations) + " evaluations, " + format_number(r.full_seconds, 3) +
           " s; search tables against full ones at the result: luminance RMS " + pct(r.search_vs_full_rms) + "\n";
    out += atmosphere_block_yaml(r.atmosphere);
    if (!o.report_file.empty()) {
      std::string csv = "file,line,view_zenith_deg,view_azimuth_deg,sun_distance_deg,Y_measured,Y_fitted,relative_error,x_measured,y_measured,x_fitted,y_fitted\n";
      for (const SampleResidual& s : r.residuals) {
        const MeasuredSample& m = *s.sample;
        csv += std::filesystem::path(fit.skies[s.sky].file).filename().string() + "," + std::to_string(m.line) + "," +
               format_number(m.view_zenith_deg, 9) + "," + format_number(m.view_azimuth_deg, 9) + "," + format_number(m.sun_distance_deg, 6) +
               "," + format_number(m.Y_cd_m2, 9) + "," + format_number(s.Y_model_cd_m2, 9) + "," +
               format_number(s.Y_model_cd_m2 / m.Y_cd_m2 - 1.0, 6) + "," + (m.xy ? format_number(m.xy->x, 6) : "") + "," +
               (m.xy ? format_number(m.xy->y, 6) : "") + "," + format_number(s.x_model, 6) + "," + format_number(s.y_model, 6) + "\n";
      }
      write_file_atomically(o.report_file, csv);
    }
    write_file_atomically(o.out_file, out);
    std::fprintf(stderr, "fit-atmosphere: %s; %d + %d evaluations in %.1f + %.1f s\n", figures_text(r.all).c_str(), r.search_evaluations,
                 r.full_evaluations, r.search_seconds, r.full_seconds);
    return 0;
  });
}

}  // namespace skyrender
