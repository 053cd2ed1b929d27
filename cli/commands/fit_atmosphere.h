#pragma once
// `skyrender fit-atmosphere MEASURED.csv... --altitude-m H --out ATMOSPHERE.yaml [--free LIST]
//  [--sun-exclude-deg 10] [--report FILE.csv]` (docs/spec/cli.md): one atmosphere of the reference
// solver fitted to the measured skies together (core/fit/atmosphere_fit.h); writes the fitted
// `atmosphere:` block with the fit's residuals as comments.
#include <string>
#include <vector>

namespace skyrender {

struct FitAtmosphereOptions {
  std::vector<std::string> measured_files;
  double altitude_m = 0.0;
  std::string out_file;
  std::string free = "aerosol_optical_depth_550,angstrom_alpha,aerosol_single_scattering_albedo,aerosol_g";
  double sun_exclude_deg = 10.0;
  std::string report_file;
  std::string atmosphere_file;  // the fixed keys and the first guess (default: the reference atmosphere)
  std::string cache_dir;
};

int run_fit_atmosphere(const FitAtmosphereOptions& options);

}  // namespace skyrender
