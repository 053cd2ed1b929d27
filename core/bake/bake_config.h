#pragma once
// What a bake computes (configs/lut/default.yaml documents every key): the grid of cells, the
// direction set of each simulated sky map, the horizon mapping of the fit and the sky source.
#include <filesystem>
#include <string>
#include <string_view>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/sky/perez_lut/lut.h"

namespace skyrender {

enum class SkySourceKind {
  kReference,  // the spectral solver (core/radiative), the real source
  kSynthetic,  // synthetic_sky_model.h, for tests and before the solver exists
};

struct BakeConfig {
  LutGrid grid;
  DirectionSet directions = DirectionSet::kDense;
  HorizonMapping horizon_mapping = HorizonMapping::kRemappedZenith;
  SkySourceKind source = SkySourceKind::kReference;
  double synthetic_noise = 0.0;      // relative, synthetic source only
  AtmosphereParameters atmosphere;   // the canonical reference atmosphere (turbidity is an axis)
};

// Parses a bake config; throws InputError "<file>:<line>:<column>: <key path>: <what>".
BakeConfig parse_bake_config(const std::string& yaml_text, const std::string& file_name);
BakeConfig load_bake_config(const std::filesystem::path& path);

// configs/lut/default.yaml as it was at build time, and its name in error messages.
std::string_view default_bake_config_yaml();
inline constexpr const char* kDefaultBakeConfigName = "configs/lut/default.yaml (built in)";

}  // namespace skyrender
