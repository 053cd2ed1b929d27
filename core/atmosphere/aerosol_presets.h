#pragma once
// Named aerosol types (a scene's atmosphere.preset): the optical properties at 550 nm of the
// aerosol types of OPAC, Hess, Koepke & Schult 1998, "Optical Properties of Aerosols and Clouds:
// The Software Package OPAC", Bull. Amer. Meteor. Soc. 79(5), 831-844, Table 4 (at 80 % relative
// humidity): single-scattering albedo, asymmetry parameter, Angstrom exponent over 500-800 nm and
// the type's typical vertical optical depth at 550 nm. Plus `reference`, the canonical atmosphere
// of docs/spec/reference-atmosphere.md.
//
// A preset sets angstrom_alpha, aerosol_single_scattering_albedo, aerosol_g and (unless the scene
// gives turbidity or aerosol_optical_depth_550) the amount; any of those keys in the same block
// overrides it. The aerosol scale height stays the reference's 1.2 km unless given (OPAC's
// vertical profiles are not a single exponential; docs/atmosphere.md).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skyrender {

struct AerosolPreset {
  std::string_view name;
  double angstrom_alpha;            // 500-800 nm
  double single_scattering_albedo;  // at 550 nm
  double asymmetry_parameter;       // <cos theta> of the type's Mie phase function, at 550 nm
  double optical_depth_550;         // typical vertical aerosol optical depth
  double aerosol_g;                 // the Cornette-Shanks g with that asymmetry parameter
  double turbidity = 0.0;           // > 0: the amount is this turbidity (the reference's T = 3) instead
};

const std::vector<AerosolPreset>& aerosol_presets();
const AerosolPreset* find_aerosol_preset(std::string_view name);
// "reference, continental_clean, ..." for messages.
std::string aerosol_preset_names();

// The asymmetry parameter <cos theta> = integral P(cos) cos dw of the Cornette-Shanks phase
// function with parameter g (closed form; tests/atmosphere checks it by quadrature):
//   <cos theta> = 3 g (4 + g^2) / (5 (2 + g^2)),
// which exceeds g for 0 < g < 1 (g = 0.8 gives 0.844): a Mie asymmetry parameter is not a
// Cornette-Shanks g, and the presets convert one into the other.
double cornette_shanks_asymmetry(double g);
// The inverse on [0, 1): the g whose asymmetry parameter is `asymmetry` (bisection to 1e-12).
double cornette_shanks_g_for_asymmetry(double asymmetry);

}  // namespace skyrender
