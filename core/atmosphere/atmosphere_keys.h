#pragma once
// The keys of an `atmosphere:` block (core/config/atmosphere_block.h) as a set, so that each model
// can state which of them it honours (its registry entry, core/sky/model_registry.h) and a render,
// `sky` and `info` can say what was used and what was ignored (run.json, EXR metadata, sample
// file comments). The aerosol amount is one key whichever way it was given (turbidity or
// aerosol_optical_depth_550); the preset is not a key of its own: it sets others.
#include <cstdint>
#include <string>
#include <vector>

#include "core/atmosphere/atmosphere_parameters.h"

namespace skyrender {

enum AtmosphereKey : std::uint32_t {
  kAerosolAmount = 1u << 0,  // turbidity / aerosol_optical_depth_550
  kAngstromAlpha = 1u << 1,
  kAerosolSingleScatteringAlbedo = 1u << 2,
  kAerosolG = 1u << 3,
  kAerosolScaleHeight = 1u << 4,
  kOzoneColumn = 1u << 5,
  kGroundAlbedo = 1u << 6,
  kRayleighScaleHeight = 1u << 7,
  kMolecularProfile = 1u << 8,
};
using AtmosphereKeys = std::uint32_t;
inline constexpr AtmosphereKeys kNoAtmosphereKeys = 0;
inline constexpr AtmosphereKeys kAllAtmosphereKeys = (1u << 9) - 1;

// One key's value as a block would spell it ("turbidity" gives turbidity and, for the reader, the
// optical depth: "3 (aerosol_optical_depth_550 0.21692)").
struct AtmosphereKeyValue {
  std::string key, value;
};

// The keys of `keys` with their values in `a`, in the block's order.
std::vector<AtmosphereKeyValue> atmosphere_key_values(const AtmosphereParameters& a, AtmosphereKeys keys);

// "key=value key=value ..." of `keys` ("" when none): how run.json, the EXR metadata and `sky`
// report the keys a model used (honoured) and ignored (~honoured).
std::string atmosphere_keys_text(const AtmosphereParameters& a, AtmosphereKeys keys);

}  // namespace skyrender
