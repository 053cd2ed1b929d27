#pragma once
// The `atmosphere:` block, read the same way wherever an atmosphere is given: a scene's
// `atmosphere:`, a bench suite's, and `--atmosphere FILE.yaml` (a file holding exactly those keys,
// at its top or under one `atmosphere:` key, as fit-atmosphere writes it). configs/scenes/
// reference.yaml lists every key with its default; docs/atmosphere.md says what each means.
//
//   preset                           an aerosol type (aerosol_presets.h); sets alpha, albedo, g, amount
//   turbidity | aerosol_optical_depth_550   the aerosol amount: one of the two (aerosol_amount.h)
//   angstrom_alpha, aerosol_single_scattering_albedo, aerosol_g, aerosol_scale_height_m
//   ozone_column_du, ground_albedo, rayleigh_scale_height_m, molecular_profile
// Keys given beside a preset override it. Errors are InputErrors "FILE:LINE:COLUMN: key: what".
#include <string>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/config/yaml_reader.h"

namespace skyrender {

// Reads the block into `a` (whose values are the defaults of keys the block leaves out).
void read_atmosphere_block(YamlMap m, AtmosphereParameters& a);

// The aerosol amount of a block as a turbidity: `turbidity`, or `aerosol_optical_depth_550`
// converted through the molecules of `a` (aerosol_amount.h), not both; `turbidity` when neither is
// given. Shared with a bench suite's scenes, each of which may give its own amount.
double read_aerosol_amount(YamlMap& m, const AtmosphereParameters& a, double turbidity);

// `--atmosphere FILE.yaml`: the block alone; starts from the reference atmosphere.
AtmosphereParameters load_atmosphere_file(const std::string& file);

// The YAML block of `a` (every key, amount as turbidity and, in a comment, its optical depth), as
// `atmosphere:` with two-space indentation, each value printed to round-trip exactly.
std::string atmosphere_block_yaml(const AtmosphereParameters& a);

}  // namespace skyrender
