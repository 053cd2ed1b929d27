#pragma once
// OpticalColumnTable: the columns (optical_columns.h) from radius r to the top of the atmosphere
// along every direction that does not meet the ground, tabulated in the parametrisation of
// Bruneton 2017 ("Precomputed atmospheric scattering", section 4.1), which is exact at the zenith
// and at the horizon and spreads the nodes where the columns vary fastest:
//   x_r  = rho / H,                    rho = sqrt(r^2 - R_g^2), H = sqrt(R_t^2 - R_g^2);
//   x_mu = (d - d_min) / (d_max - d_min), d the distance to the top, d_min = R_t - r, d_max = rho + H.
// Columns do not depend on wavelength or turbidity, so one table serves all of them.
#include <functional>
#include <vector>

#include "core/atmosphere/optical_columns.h"
#include "core/common/once_each.h"

namespace skyrender {

// A row of the table (one radius, every direction) is computed the first time a look-up needs
// it. Why: the whole table is 65 536 exact column integrals (~0.25 s of CPU), built for every
// Atmosphere, while most users read a few rows (a render's lighting reads the radii of its terrain,
// about a third); the reference solver reads all of them. Each node is a pure function of its
// radius and direction, so the values are the same bits whichever thread or order computes them.
class OpticalColumnTable {
 public:
  // exact(r, mu) -> the columns from r to the top along mu (called once per node, possibly from
  // several threads at once; it must own what it reads: the table may outlive its creator).
  OpticalColumnTable(double ground_radius_m, double top_radius_m, int mu_size, int r_size,
                     std::function<OpticalColumns(double r_m, double mu)> exact);

  // Bilinear in (x_mu, x_r). The caller checks that the ray does not hit the ground; a direction
  // below the horizon is clamped to the horizon. Thread-safe.
  OpticalColumns to_top(double r_m, double mu) const;

  int mu_size() const { return mu_size_; }
  int r_size() const { return r_size_; }

 private:
  double Rg_, Rt_, H_;
  int mu_size_, r_size_;
  std::function<OpticalColumns(double, double)> exact_;
  OnceEach rows_;  // which rows are computed
  mutable std::vector<OpticalColumns> nodes_;  // [r][mu]; molecular and aerosol as logarithms; a row once rows_ has it

  // The nodes of row ir, computed if they are not yet.
  const OpticalColumns* row(int ir) const;
  void fill_row(int ir) const;
};

}  // namespace skyrender
