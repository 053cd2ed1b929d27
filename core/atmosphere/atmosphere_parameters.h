#pragma once
// The parameters of the atmosphere that every model is built from. The defaults are the
// canonical reference atmosphere of docs/spec/reference-atmosphere.md, bit for bit; a scene may change
// any of them (configs/scenes/reference.yaml documents each).
#include <compare>

namespace skyrender {

enum class MolecularProfile {
  kExponential,  // exp(-z / rayleigh_scale_height_m), the reference
  kUs1976,       // US Standard Atmosphere 1976 number density, normalised to the same sea-level value
};

struct AtmosphereParameters {
  // Geometry.
  double ground_radius_m = 6360e3;
  double top_radius_m = 6420e3;
  // Molecules: beta_R(lambda, z) = rayleigh_beta_1um_per_m * (lambda / 1 um)^-4 * density(z).
  double rayleigh_beta_1um_per_m = 1.24062e-6;
  double rayleigh_scale_height_m = 8000.0;
  MolecularProfile molecular_profile = MolecularProfile::kExponential;
  // Aerosols: tau_a(550) = (turbidity - 1) * tau_R(550); Angstrom exponent; exp(-z / H_a).
  double turbidity = 3.0;
  double angstrom_alpha = 1.3;
  double aerosol_scale_height_m = 1200.0;
  double aerosol_single_scattering_albedo = 0.9;
  double aerosol_g = 0.8;  // Cornette-Shanks asymmetry
  // Ozone: a tent 10-25-40 km holding this column.
  double ozone_column_du = 300.0;
  // Lambertian ground.
  double ground_albedo = 0.1;

  auto operator<=>(const AtmosphereParameters&) const = default;
};

}  // namespace skyrender
