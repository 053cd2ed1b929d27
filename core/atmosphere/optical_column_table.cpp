#include "core/atmosphere/optical_column_table.h"

#include <algorithm>
#include <cmath>

namespace skyrender {

OpticalColumnTable::OpticalColumnTable(double ground_radius_m, double top_radius_m, int mu_size, int r_size,
                                       std::function<OpticalColumns(double, double)> exact)
    : Rg_(ground_radius_m),
      Rt_(top_radius_m),
      H_(std::sqrt(top_radius_m * top_radius_m - ground_radius_m * ground_radius_m)),
      mu_size_(mu_size),
      r_size_(r_size),
      exact_(std::move(exact)),
      rows_(static_cast<std::size_t>(r_size)),
      nodes_(static_cast<std::size_t>(mu_size) * static_cast<std::size_t>(r_size)) {}

const OpticalColumns* OpticalColumnTable::row(int ir) const {
  rows_.ensure(static_cast<std::size_t>(ir), [&] { fill_row(ir); });
  return nodes_.data() + static_cast<std::size_t>(ir) * mu_size_;
}

void OpticalColumnTable::fill_row(int ir) const {
  const double rho = H_ * ir / (r_size_ - 1);
  const double r = std::sqrt(rho * rho + Rg_ * Rg_);
  const double d_min = Rt_ - r, d_max = rho + H_;
  for (int im = 0; im < mu_size_; ++im) {
    const double d = d_min + (d_max - d_min) * im / (mu_size_ - 1);
    // Law of cosines for the triangle (centre, start, exit): R_t^2 = r^2 + d^2 + 2 r d mu.
    const double mu = d <= 0.0 ? 1.0 : std::clamp((H_ * H_ - rho * rho - d * d) / (2.0 * r * d), -1.0, 1.0);
    // Molecular and aerosol columns fall off exponentially with the start altitude: store their
    // logarithms, which bilinear interpolation follows far better (the 1.2 km aerosol scale
    // height is only a few r-nodes tall near the ground).
    OpticalColumns c = exact_(r, mu);
    c.molecular_m = std::log(std::max(c.molecular_m, 1e-30));
    c.aerosol_m = std::log(std::max(c.aerosol_m, 1e-30));
    nodes_[static_cast<std::size_t>(ir) * mu_size_ + im] = c;
  }
}

OpticalColumns OpticalColumnTable::to_top(double r_m, double mu) const {
  const double r = std::clamp(r_m, Rg_, Rt_);
  const double rho = std::sqrt(std::max(0.0, r * r - Rg_ * Rg_));
  // Distance to the top (stable form), d_min and d_max as in the file comment.
  const double disc = std::max(0.0, r * r * (mu * mu - 1.0) + Rt_ * Rt_);
  const double d = std::max(0.0, -r * mu + std::sqrt(disc));
  const double d_min = Rt_ - r, d_max = rho + H_;
  const double x_mu = d_max > d_min ? std::clamp((d - d_min) / (d_max - d_min), 0.0, 1.0) : 0.0;
  const double x_r = std::clamp(rho / H_, 0.0, 1.0);

  const double u = x_mu * (mu_size_ - 1), v = x_r * (r_size_ - 1);
  const int i = std::min(static_cast<int>(u), mu_size_ - 2);
  const int j = std::min(static_cast<int>(v), r_size_ - 2);
  const double fu = u - i, fv = v - j;
  const OpticalColumns* lower = row(j);
  const OpticalColumns* upper = row(j + 1);
  OpticalColumns c = (1.0 - fv) * ((1.0 - fu) * lower[i] + fu * lower[i + 1]) + fv * ((1.0 - fu) * upper[i] + fu * upper[i + 1]);
  c.molecular_m = std::exp(c.molecular_m);
  c.aerosol_m = std::exp(c.aerosol_m);
  return c;
}

}  // namespace skyrender
