#include "cli/commands/sky.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/common/atomic_file.h"
#include "cli/run_command.h"
#include "core/common/error.h"
#include "core/common/math_constants.h"
#include "core/common/text.h"
#include "core/config/atmosphere_block.h"
#include "core/scene/limits.h"
#include "core/sky/model_registry.h"
#include "core/sky/perez_lut/sky_directions.h"
#include "core/spectral/color.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {


std::string num(double v) { return format_number(v, 9); }

}  // namespace

std::vector<ViewDirection> thesis_271_directions() {
  std::vector<ViewDirection> d;
  for (const SkyDirectionDeg& s : thesis271_directions_deg()) d.push_back({s.zenith_deg, s.azimuth_deg});
  return d;
}

std::vector<ViewDirection> read_directions_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open the directions file");
  std::vector<ViewDirection> d;
  std::string line;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line.rfind("view_zenith_deg,view_azimuth_deg", 0) != 0)
        throw InputError(file + ":" + std::to_string(n) + ": expected the header view_zenith_deg,view_azimuth_deg");
      header = true;
      continue;
    }
    std::istringstream s(line);
    double z = 0, a = 0;
    char comma = 0;
    if (!(s >> z >> comma >> a) || comma != ',' || !std::isfinite(z) || !std::isfinite(a) || z < 0 || z > 180)
      throw InputError(file + ":" + std::to_string(n) + ": expected view_zenith_deg (0..180),view_azimuth_deg, found '" + line + "'");
    d.push_back({z, a});
  }
  if (d.empty()) throw InputError(file + ": no directions");
  return d;
}

int run_sky(const SkyCommandOptions& o) {
  return run_command("sky", [&] {
    // The scene keys' ranges (core/scene/limits.h): a case `sky` answers is one a render could
    // meet. The sun zenith here is at the observer, a scene's at the terrain centre; the two
    // differ by at most the arc of the terrain patch, so one range serves both.
    check_option_range("--altitude-m", o.altitude_m, kMinAltitude_m, kMaxAltitude_m, "above the ground, below the top of the atmosphere");
    check_option_range("--sun-zenith-deg", o.sun_zenith_deg, kMinSunZenith_deg, kMaxSunZenith_deg);
    if (o.turbidity && !o.atmosphere_file.empty())
      throw InputError("--turbidity and --atmosphere: give the atmosphere once (the file's turbidity or aerosol_optical_depth_550)");
    if (o.turbidity) check_option_range("--turbidity", *o.turbidity, kMinTurbidity, kMaxTurbidity);
    if (o.length_m) check_option_range("--length-m", *o.length_m, kMinSegmentLength_m, kMaxSegmentLength_m);
    const std::vector<ViewDirection> dirs = o.directions == "thesis271" ? thesis_271_directions() : read_directions_csv(o.directions);

    ModelBuildOptions build;
    if (!o.atmosphere_file.empty()) build.atmosphere = load_atmosphere_file(o.atmosphere_file);
    if (o.turbidity) build.atmosphere.turbidity = *o.turbidity;
    const AtmosphereParameters& atmosphere = build.atmosphere;
    const AtmosphereKeys honoured = find_model(o.model, "--model").honours;
    build.settings.name = o.model;
    build.settings.lut.file = o.lut_file;
    build.cache_dir = o.cache_dir.empty() ? default_cache_dir() : o.cache_dir;
    const auto model = make_model(o.model, build);
    SkyConditions c;
    c.observer_altitude_m = o.altitude_m;
    c.sun_zenith_rad = o.sun_zenith_deg * kDegToRad;
    if (const auto why = model->refuse(c)) throw InputError("model '" + o.model + "' cannot answer this case: " + *why);
    model->prepare(c);

    const bool spectral = model->sky_spectrum(glm::dvec3(0, 0, 1)).has_value();
    const bool aerial = o.length_m.has_value();
    const double length_m = o.length_m.value_or(0.0);
    std::string out = "# altitude_m=" + num(o.altitude_m) + " sun_zenith_deg=" + num(o.sun_zenith_deg) + " turbidity=" + num(atmosphere.turbidity) +
                      " model=" + o.model + (aerial ? " length_m=" + num(length_m) : "") + "\n";
    out += "# atmosphere_used=" + atmosphere_keys_text(atmosphere, honoured) + "\n";
    if (const std::string ignored = atmosphere_keys_text(atmosphere, ~honoured & kAllAtmosphereKeys); !ignored.empty())
      out += "# atmosphere_ignored=" + ignored + "\n";
    if (!model->identity().empty()) out += "# model_identity=" + model->identity() + "\n";
    if (aerial) out += "# X,Y,Z: in-scattered radiance of the segment only (cd/m^2); T: its transmittance\n";
    out += "view_zenith_deg,view_azimuth_deg,X,Y,Z";
    if (spectral) {
      for (std::size_t i = 0; i < kSpectrumSamples; ++i) out += ",L" + std::to_string(static_cast<int>(wavelength_nm(i)));
      if (aerial)
        for (std::size_t i = 0; i < kSpectrumSamples; ++i) out += ",T" + std::to_string(static_cast<int>(wavelength_nm(i)));
    } else if (aerial) {
      out += ",T_r,T_g,T_b";
    }
    out += "\n";
    for (const ViewDirection& d : dirs) {
      const double z = d.zenith_deg * kDegToRad, a = d.azimuth_deg * kDegToRad;
      const glm::dvec3 v(std::sin(z) * std::cos(a), std::sin(z) * std::sin(a), std::cos(z));
      std::string row = num(d.zenith_deg) + "," + num(d.azimuth_deg);
      Xyz xyz;
      std::string tail;
      if (spectral) {
        Spectrum L, T;
        if (aerial) {
          const SegmentSpectrum s = *model->segment_spectrum(v, length_m);
          L = s.inscatter, T = s.transmittance;
        } else {
          L = *model->sky_spectrum(v);
        }
        xyz = spectrum_to_xyz(L);
        for (std::size_t i = 0; i < kSpectrumSamples; ++i) tail += "," + num(L[i]);
        if (aerial)
          for (std::size_t i = 0; i < kSpectrumSamples; ++i) tail += "," + num(T[i]);
      } else if (aerial) {
        const SegmentLight s = model->segment(v, length_m);
        xyz = to_xyz(s.inscatter);
        tail = "," + num(s.transmittance.r) + "," + num(s.transmittance.g) + "," + num(s.transmittance.b);
      } else {
        xyz = to_xyz(model->sky_radiance(v));
      }
      out += row + "," + num(xyz.X) + "," + num(xyz.Y) + "," + num(xyz.Z) + tail + "\n";
    }
    write_file_atomically(o.out_file, out);
    return 0;
  });
}

}  // namespace skyrender
