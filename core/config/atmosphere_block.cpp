#include "core/config/atmosphere_block.h"

#include "core/atmosphere/aerosol_amount.h"
#include "core/atmosphere/aerosol_presets.h"
#include "core/common/error.h"
#include "core/common/atomic_file.h"
#include "core/common/text.h"
#include "core/scene/limits.h"

namespace skyrender {

double read_aerosol_amount(YamlMap& m, const AtmosphereParameters& a, double turbidity) {
  // Both known even when absent (for "did you mean" and the known keys of an unknown-key message).
  m.node("turbidity");
  m.node("aerosol_optical_depth_550");
  const bool has_t = m.has("turbidity"), has_tau = m.has("aerosol_optical_depth_550");
  if (has_t && has_tau)
    m.fail_at(m.node("aerosol_optical_depth_550"), "aerosol_optical_depth_550",
              "give the aerosol amount once: turbidity or aerosol_optical_depth_550, not both");
  if (has_t) return m.number("turbidity", turbidity, kMinTurbidity, kMaxTurbidity);
  if (has_tau) {
    // The range that maps onto the turbidities every command accepts.
    const double tau_r = molecular_optical_depth_550(a);
    const double tau = m.number("aerosol_optical_depth_550", 0.0, 0.0, (kMaxTurbidity - 1.0) * tau_r);
    return turbidity_for_aerosol_optical_depth_550(a, tau);
  }
  return turbidity;
}

void read_atmosphere_block(YamlMap m, AtmosphereParameters& a) {
  // The molecules first: the optical depth converts to a turbidity through tau_R(550).
  a.rayleigh_scale_height_m = m.number("rayleigh_scale_height_m", a.rayleigh_scale_height_m, 1000.0, 20000.0);
  const std::string profile = m.choice("molecular_profile", a.molecular_profile == MolecularProfile::kUs1976 ? "us1976" : "exponential",
                                       {"exponential", "us1976"});
  a.molecular_profile = profile == "us1976" ? MolecularProfile::kUs1976 : MolecularProfile::kExponential;

  // Known keys even when absent (for "did you mean" in the unknown-key message).
  const YAML::Node preset_node = m.node("preset");
  if (m.has("preset")) {
    const YAML::Node& node = preset_node;
    const std::string name = m.string("preset", "");
    const AerosolPreset* p = find_aerosol_preset(name);
    if (!p) m.fail_at(node, "preset", "unknown aerosol type '" + name + "'; expected one of " + aerosol_preset_names());
    a.angstrom_alpha = p->angstrom_alpha;
    a.aerosol_single_scattering_albedo = p->single_scattering_albedo;
    a.aerosol_g = p->aerosol_g;
    a.turbidity = p->turbidity > 0.0 ? p->turbidity : turbidity_for_aerosol_optical_depth_550(a, p->optical_depth_550);
  }

  a.turbidity = read_aerosol_amount(m, a, a.turbidity);
  a.angstrom_alpha = m.number("angstrom_alpha", a.angstrom_alpha, 0.0, 4.0);
  a.aerosol_scale_height_m = m.number("aerosol_scale_height_m", a.aerosol_scale_height_m, 100.0, 20000.0);
  a.aerosol_single_scattering_albedo = m.number("aerosol_single_scattering_albedo", a.aerosol_single_scattering_albedo, 0.0, 1.0);
  a.aerosol_g = m.number("aerosol_g", a.aerosol_g, -0.99, 0.99);
  a.ozone_column_du = m.number("ozone_column_du", a.ozone_column_du, 0.0, 1000.0);
  a.ground_albedo = m.number("ground_albedo", a.ground_albedo, 0.0, 1.0);
  m.finish();
}

AtmosphereParameters load_atmosphere_file(const std::string& file) {
  std::string text;
  try {
    text = read_file(file);
  } catch (const InputError&) {
    throw InputError(file + ": cannot read the atmosphere file (does it exist?)");
  }
  const YAML::Node root = load_one_document(text, file);
  if (!root || root.IsNull() || !root.IsMap())
    throw InputError(file + ": expected a mapping of atmosphere keys (turbidity, angstrom_alpha, ...; docs/atmosphere.md)");
  AtmosphereParameters a;
  try {
    if (root.size() == 1 && root["atmosphere"]) {
      YamlMap top(root, "", file);
      read_atmosphere_block(top.map("atmosphere"), a);
      top.finish();
    } else {
      read_atmosphere_block(YamlMap(root, "", file), a);
    }
  } catch (const YAML::Exception& e) {
    yaml_fail(file, e.mark, "(value)", e.msg);
  }
  return a;
}

std::string atmosphere_block_yaml(const AtmosphereParameters& a) {
  auto num = [](double v) { return format_number(v, 17); };
  std::string out = "atmosphere:\n";
  out += "  turbidity: " + num(a.turbidity) + "  # aerosol_optical_depth_550 " + format_number(aerosol_optical_depth_550(a), 6) + "\n";
  out += "  angstrom_alpha: " + num(a.angstrom_alpha) + "\n";
  out += "  aerosol_single_scattering_albedo: " + num(a.aerosol_single_scattering_albedo) + "\n";
  out += "  aerosol_g: " + num(a.aerosol_g) + "\n";
  out += "  aerosol_scale_height_m: " + num(a.aerosol_scale_height_m) + "\n";
  out += "  ozone_column_du: " + num(a.ozone_column_du) + "\n";
  out += "  ground_albedo: " + num(a.ground_albedo) + "\n";
  out += "  rayleigh_scale_height_m: " + num(a.rayleigh_scale_height_m) + "\n";
  out += std::string("  molecular_profile: ") + (a.molecular_profile == MolecularProfile::kUs1976 ? "us1976" : "exponential") + "\n";
  return out;
}

}  // namespace skyrender
