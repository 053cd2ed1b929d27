#pragma once
// PrecomputedTables: the reference solver's answers for every view ray of the atmosphere, built once
// per atmosphere and read per pixel (the `precomputed` model, docs/precomputed-model.md).
//
// Two tables, in linear Rec.709 (spectrum_to_rgb of the solver's spectra: the in-scatter is
// linear in the spectrum, so collapsing after the spectral integral is exact for it):
//
//   * the in-scatter of the whole ray, S(r, mu, mu_s, nu) = integral_0^d T(0,t) J(t) dt to the top
//     or the ground (no ground radiance), minus its single Mie part P_M(nu) M(...), stored as
//     `rest` [r][mu_s][phi][mu] (the third axis is the view's azimuth from the sun's); and, for the rays that meet the ground, the ground's reflected
//     radiance T(x, ground) (albedo / pi) E_ground as `ground` on the same grid. Each node is one
//     ray of ReferenceSolver::integrate (all orders, ozone, Earth's shadow: the reference's own
//     physics, not a re-derivation of it), at Bruneton's coordinates (bruneton_mapping.h);
//   * the single Mie scattering without its phase function,
//       M(r, mu, mu_s, nu) = integral_0^d beta_a,sca(z) T(x, p) T_sun(p) E_sun dt,
//     computed on a coarser grid of the same coordinates and stored interpolated to the nodes of
//     rest, beside it (one read gives both), so that the forward peak is applied per pixel at
//     the pixel's exact nu (Bruneton's treatment of single Mie): rest + P_M(nu) M. What rest
//     subtracts at each node is P_M(nu_node) times M interpolated there, so the sum equals the
//     solver's ray exactly at every node of rest whatever M's own error.
// Transmittance is not tabulated here: the atmosphere's own table of optical columns to the top
// (core/atmosphere/optical_column_table.h) gives it exactly additively (precomputed_model.cpp).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/rgb.h"
#include "core/sky/precomputed/bruneton_mapping.h"

namespace skyrender {

class ReferenceSolver;

struct PrecomputedSizes {
  int r = 32, mu = 128, mu_s = 32, phi = 16;              // rest and ground; mu = both halves
  int mie_r = 16, mie_mu = 64, mie_mu_s = 16, mie_phi = 8;  // M
  double min_sun_cosine = -0.2079116908177593;           // cos 102 deg: the table's last sun
  bool operator==(const PrecomputedSizes&) const = default;
  std::string describe() const;
};

// What the tables are built from, spelt out (the disk cache's key and the model's identity).
struct PrecomputedTables {
  PrecomputedSizes sizes;
  BrunetonRadii radii;
  double aerosol_g = 0.8;
  std::vector<float> air;     // 6 floats per node, rest Rgb then M Rgb (interpolated from its grid), [r][mu_s][phi][mu]
  std::vector<float> ground;  // 3 floats per node, same grid

  std::size_t bytes() const { return (air.size() + ground.size()) * sizeof(float); }
  std::string serialize(const std::string& key) const;
  // The tables of a file written from serialize(), read straight into their vectors (75 MB: no
  // copy of the file's bytes on the way). Throws InputError (naming the file) when it is not
  // tables of this key, is truncated or has trailing bytes.
  static PrecomputedTables read(const std::filesystem::path& file, const std::string& key);
};

// Builds the tables from the solver (in parallel over nodes, each node independent: the same bits
// whatever the thread count).
PrecomputedTables build_precomputed_tables(const ReferenceSolver& solver, const PrecomputedSizes& sizes);

}  // namespace skyrender
