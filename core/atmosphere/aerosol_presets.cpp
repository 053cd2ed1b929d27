#include "core/atmosphere/aerosol_presets.h"

#include <algorithm>

namespace skyrender {

double cornette_shanks_asymmetry(double g) { return 3.0 * g * (4.0 + g * g) / (5.0 * (2.0 + g * g)); }

double cornette_shanks_g_for_asymmetry(double asymmetry) {
  // cornette_shanks_asymmetry rises monotonically from 0 at g = 0 to 1 at g = 1.
  double lo = 0.0, hi = 1.0;
  const double target = std::clamp(asymmetry, 0.0, 1.0);
  for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (cornette_shanks_asymmetry(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace {

// An OPAC type: its Cornette-Shanks g from its asymmetry parameter.
AerosolPreset opac(std::string_view name, double alpha, double albedo, double asymmetry, double optical_depth_550) {
  return {name, alpha, albedo, asymmetry, optical_depth_550, cornette_shanks_g_for_asymmetry(asymmetry)};
}

}  // namespace

const std::vector<AerosolPreset>& aerosol_presets() {
  // reference: docs/spec/reference-atmosphere.md (g 0.8 is its Cornette-Shanks g, whose asymmetry
  // parameter is 0.8436; T = 3 is tau_a(550) = 2 * 0.10846). The rest: OPAC Table 4, 80 % humidity.
  static const std::vector<AerosolPreset> presets = {
      {"reference", 1.3, 0.9, cornette_shanks_asymmetry(0.8), 2.0 * 0.10846, 0.8, 3.0},
      opac("continental_clean", 1.42, 0.972, 0.709, 0.064),
      opac("continental_average", 1.42, 0.925, 0.703, 0.151),
      opac("continental_polluted", 1.45, 0.892, 0.698, 0.327),
      opac("urban", 1.43, 0.817, 0.689, 0.643),
      opac("desert", 0.17, 0.888, 0.729, 0.286),
      opac("maritime_clean", 0.08, 0.997, 0.772, 0.096),
      opac("maritime_polluted", 0.35, 0.975, 0.756, 0.117),
      opac("maritime_tropical", 0.04, 0.998, 0.774, 0.056),
      opac("arctic", 0.89, 0.887, 0.721, 0.063),
      opac("antarctic", 0.54, 1.0, 0.784, 0.034),
  };
  return presets;
}

const AerosolPreset* find_aerosol_preset(std::string_view name) {
  for (const AerosolPreset& p : aerosol_presets())
    if (p.name == name) return &p;
  return nullptr;
}

std::string aerosol_preset_names() {
  std::string out;
  for (const AerosolPreset& p : aerosol_presets()) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

}  // namespace skyrender
