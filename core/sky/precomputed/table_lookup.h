#pragma once
// Reading the 4D tables (axes r, mu_s, phi = the view's azimuth from the sun's, mu) of precomputed_tables.h: the node grid of an axis set and the
// quadrilinear interpolation, in float, at Bruneton's coordinates (bruneton_mapping.h):
//   f(u) = sum over the 16 corners of the cell of prod_axes (1 - w_a or w_a) f(corner),
// with the view axis read inside the ray's own half (sky or ground), so that no value is ever
// interpolated across the geometric horizon.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/common/math_constants.h"
#include "core/sky/precomputed/bruneton_mapping.h"

namespace skyrender {

// Node counts of one 4D table, stored [r][mu_s][phi][mu] (mu fastest: both halves, ground first).
struct TableAxes {
  int r, mu_s, phi, mu;
  std::size_t count() const { return static_cast<std::size_t>(r) * mu_s * phi * mu; }
  void split(std::size_t idx, int& ir, int& is, int& iphi, int& imu) const {
    imu = static_cast<int>(idx % mu);
    idx /= mu;
    iphi = static_cast<int>(idx % phi);
    idx /= phi;
    is = static_cast<int>(idx % mu_s);
    ir = static_cast<int>(idx / mu_s);
  }
};

// The lower node and the weight of the upper one on an axis of n nodes over u in [0, 1].
inline void axis_cell(float u, int n, int& i0, float& w) {
  const float x = std::fmin(std::fmax(u, 0.0f), 1.0f) * static_cast<float>(n - 1);
  i0 = std::min(static_cast<int>(x), n - 2);
  w = x - static_cast<float>(i0);
}

// C floats per node (3: Rgb; 6: two Rgb values read together).
template <int C>
class TableReader {
 public:
  TableReader(const std::vector<float>& values, TableAxes axes, const BrunetonRadii& radii, double min_sun_cosine)
      : v_(values.data()), a_(axes), Rg_(radii.ground_m), Rt_(radii.top_m), H_(radii.horizon_top_m()), mu_s_min_(min_sun_cosine),
        theta_s_max_(std::acos(min_sun_cosine)) {}

  // The interpolated values at the ray (r, mu, mu_s, nu), read in the half of `meets_ground`.
  // The coordinates in double (r^2 - R_g^2 loses 2.4e6 m^2 in float at the ground, i.e. kilometres
  // of horizon distance), the values and weights in float. (The per-pixel path has its own float
  // form of this read: pixel_lanes.h.)
  void read(double r, double mu, double mu_s, double nu, bool meets_ground, float out[C]) const {
    int ir, is, inu, imu;
    float wr, ws, wnu, wmu;
    // The azimuth of the view from the sun's: cos phi = (nu - mu mu_s) / sqrt((1 - mu^2)(1 - mu_s^2)).
    const double sines = std::sqrt(std::max(0.0, (1.0 - mu * mu) * (1.0 - mu_s * mu_s)));
    const double cos_phi = sines > 1e-12 ? std::clamp((nu - mu * mu_s) / sines, -1.0, 1.0) : 1.0;
    axis_cell(static_cast<float>(unit_from_radius(r, Rg_, H_)), a_.r, ir, wr);
    axis_cell(static_cast<float>(unit_from_sun_angle(std::acos(std::clamp(mu_s, -1.0, 1.0)), theta_s_max_)), a_.mu_s, is, ws);
    axis_cell(static_cast<float>(std::acos(cos_phi) * (1.0 / kPi)), a_.phi, inu, wnu);
    const int half = a_.mu / 2;
    axis_cell(static_cast<float>(unit_from_view_cosine(r, mu, meets_ground, Rg_, Rt_, H_)), half, imu, wmu);
    if (!meets_ground) imu += half;
    float acc[C] = {};
    for (int c = 0; c < 8; ++c) {
      const int dr = c >> 2, ds = (c >> 1) & 1, dn = c & 1;
      const float w = (dr ? wr : 1.0f - wr) * (ds ? ws : 1.0f - ws) * (dn ? wnu : 1.0f - wnu);
      const std::size_t base =
          C * ((((static_cast<std::size_t>(ir + dr) * a_.mu_s + is + ds) * a_.phi + inu + dn) * a_.mu) + imu);
      const float* p = v_ + base;
      for (int k = 0; k < C; ++k) acc[k] += w * (p[k] * (1.0f - wmu) + p[k + C] * wmu);
    }
    for (int k = 0; k < C; ++k) out[k] = acc[k];
  }

 private:
  const float* v_;
  TableAxes a_;
  double Rg_, Rt_, H_, mu_s_min_, theta_s_max_;
};

}  // namespace skyrender
