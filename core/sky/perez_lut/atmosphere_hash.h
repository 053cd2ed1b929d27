#pragma once
// A hash of the atmosphere a LUT was simulated for, so that a LUT baked for one atmosphere is not
// silently used for another. Turbidity is excluded: it is an axis of the table.
#include <cstdint>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/common/fnv1a.h"

namespace skyrender {

inline std::uint64_t atmosphere_hash(const AtmosphereParameters& a) {
  Fnv1a64 h;
  h.str("AtmosphereParameters/1");
  h.f64(a.ground_radius_m).f64(a.top_radius_m);
  h.f64(a.rayleigh_beta_1um_per_m).f64(a.rayleigh_scale_height_m).u64(static_cast<std::uint64_t>(a.molecular_profile));
  h.f64(a.angstrom_alpha).f64(a.aerosol_scale_height_m).f64(a.aerosol_single_scattering_albedo).f64(a.aerosol_g);
  h.f64(a.ozone_column_du).f64(a.ground_albedo);
  return h.value();
}

}  // namespace skyrender
