#include "core/atmosphere/atmosphere_keys.h"

#include "core/atmosphere/aerosol_amount.h"
#include "core/common/text.h"

namespace skyrender {

std::vector<AtmosphereKeyValue> atmosphere_key_values(const AtmosphereParameters& a, AtmosphereKeys keys) {
  auto num = [](double v) { return format_number(v, 9); };
  std::vector<AtmosphereKeyValue> out;
  auto add = [&](AtmosphereKey k, const char* key, std::string value) {
    if (keys & k) out.push_back({key, std::move(value)});
  };
  add(kAerosolAmount, "turbidity", num(a.turbidity));
  add(kAerosolAmount, "aerosol_optical_depth_550", num(aerosol_optical_depth_550(a)));
  add(kAngstromAlpha, "angstrom_alpha", num(a.angstrom_alpha));
  add(kAerosolSingleScatteringAlbedo, "aerosol_single_scattering_albedo", num(a.aerosol_single_scattering_albedo));
  add(kAerosolG, "aerosol_g", num(a.aerosol_g));
  add(kAerosolScaleHeight, "aerosol_scale_height_m", num(a.aerosol_scale_height_m));
  add(kOzoneColumn, "ozone_column_du", num(a.ozone_column_du));
  add(kGroundAlbedo, "ground_albedo", num(a.ground_albedo));
  add(kRayleighScaleHeight, "rayleigh_scale_height_m", num(a.rayleigh_scale_height_m));
  add(kMolecularProfile, "molecular_profile", a.molecular_profile == MolecularProfile::kUs1976 ? "us1976" : "exponential");
  return out;
}

std::string atmosphere_keys_text(const AtmosphereParameters& a, AtmosphereKeys keys) {
  std::string out;
  for (const AtmosphereKeyValue& kv : atmosphere_key_values(a, keys)) out += (out.empty() ? "" : " ") + kv.key + "=" + kv.value;
  return out;
}

}  // namespace skyrender
